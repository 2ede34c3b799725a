// vksim-run: run one compute shader on vksim's SIMT machine without writing a Vulkan program,
// and see what it did. The command line (CLI11) is turned into RunOptions here; runner.cpp does
// the rest (docs/trace.md has the full description). Example:
//   vksim-run shaders/vecadd.comp --groups 4 --buffer binding=0,pattern=iota,count=1024
//     --buffer binding=1,pattern=fill,value=1,count=1024 --buffer binding=2,count=1024,print
//     --listing - --html report.html
#include <CLI/CLI.hpp>

#include <iostream>

#include "simt/machine_config.h"
#include "tools/run/runner.h"
#include "trace/instruction_trace.h"

int main(int argc, char** argv) {
  using namespace vksim;
  run::RunOptions options;
  std::string groups = "1", push;
  std::vector<std::string> buffers, specs, trace_warps;
  CLI::App app{"vksim-run: run one compute shader (SPIR-V, or GLSL compiled by glslang) on vksim's SIMT machine "
               "and report what every warp did"};
  app.add_option("shader", options.shader, "a .spv module, or a GLSL compute shader (any other name)")->required();
  app.add_option("--entry", options.entry_point, "entry point")->capture_default_str();
  app.add_option("--groups", groups, "workgroups to dispatch: X[,Y[,Z]]")->capture_default_str();
  app.add_option("--buffer", buffers,
                 "a buffer: binding=N[,set=S][,pattern=zero|iota|fill|random|file=PATH][,type=u32|i32|f32|...]"
                 "[,count=ELEMENTS][,value=V][,seed=N][,out=PATH][,uniform][,print]");
  app.add_option("--push", push, "push constants: TYPE:V1,V2,... (e.g. u32:256)");
  app.add_option("--spec", specs, "a specialization constant: ID=VALUE or ID=TYPE:VALUE");
  app.add_option("--warp-width", options.warp_width, "lanes per warp (4..64, a power of two)")->capture_default_str();
  app.add_option("--threads", options.threads, "host worker threads (0: all cores)");
  app.add_flag("!--no-optimize", options.optimize, "decode the module as given, without vksim's optimizer passes");
  app.add_option("--executor", options.executor,
                 "spirv: the SPIR-V executor; ptx: translated to PTX, statistics per PTX line; both: the two "
                 "paths' statistics side by side")
      ->capture_default_str();
  app.add_option("--listing", options.listing, "write the annotated listing here ('-': standard output; the default "
                                               "when no other output is asked for)");
  app.add_option("--listing-rows", options.listing_rows, "rows of the listing (0: every executed row)");
  app.add_option("--json", options.json, "write every statistic as JSON here");
  app.add_option("--html", options.html, "write the HTML heat-map report here");
  app.add_option("--timeline", options.timeline, "write the Chrome trace-event timeline (Perfetto) here");
  app.add_option("--trace", options.trace, "write the instruction trace of the chosen warps here");
  app.add_option("--trace-warp", trace_warps, "a warp to trace: X[,Y[,Z]]:WARP (default 0:0)");
  app.add_option("--trace-lanes", options.trace_lanes, "lane mask whose register values the trace shows");
  app.add_option("--trace-limit", options.trace_limit, "instructions kept per traced warp")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::string error;
  auto fail = [&](const std::string& message) {
    std::cerr << "vksim-run: " << message << "\n";
    return 1;
  };
  if (!simt::IsValidWarpWidth(options.warp_width)) {
    return fail("--warp-width " + std::to_string(options.warp_width) + " is not a power of two in 4..64");
  }
  const std::optional<simt::Dim3> dims = run::ParseDim3(groups, error);
  if (!dims) return fail("--groups " + error);
  options.groups = *dims;
  for (const std::string& b : buffers) {
    std::optional<run::BufferSpec> spec = run::ParseBufferSpec(b, error);
    if (!spec) return fail(error);
    options.buffers.push_back(*spec);
  }
  if (!push.empty()) {
    std::optional<std::vector<std::byte>> bytes = run::ParseTypedValues(push, error);
    if (!bytes) return fail("--push " + error);
    options.push_constants = *bytes;
  }
  for (const std::string& s : specs) {
    std::optional<run::SpecializationSpec> spec = run::ParseSpecialization(s, error);
    if (!spec) return fail(error);
    options.specialization.push_back(*spec);
  }
  for (const std::string& w : trace_warps) {
    trace::WarpKey key;
    if (!trace::ParseWarpKey(w, key)) return fail("--trace-warp '" + w + "' is not X[,Y[,Z]]:WARP");
    options.trace_warps.push_back(key);
  }
  return run::RunShader(options, std::cout, std::cerr);
}
