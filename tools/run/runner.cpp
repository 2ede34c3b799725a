// vksim-run's dispatch (runner.h): every input is checked against what the shader declares
// before anything runs, so a missing buffer or a short push-constant block is an error that
// names the binding, never a silent read of zeros.
#include "tools/run/runner.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include "spirv_exec/compute_runner.h"
#include "spirv_exec/introspection.h"
#include "spirv_exec/module_validation.h"
#include "tools/run/glsl_compiler.h"
#include "tools/run/ptx_path.h"
#include "trace/instruction_trace.h"
#include "trace/observer_list.h"
#include "trace/report.h"
#include "trace/timeline.h"
#include "trace/write_log.h"

namespace vksim::run {
namespace {

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool ReadFile(const std::string& path, std::vector<char>& bytes, std::string& error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    error = "cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  return true;
}

// The shader as SPIR-V words: a binary module as is, anything else compiled as GLSL.
bool LoadShader(const std::string& path, std::vector<uint32_t>& words, std::string& error) {
  std::vector<char> bytes;
  if (!ReadFile(path, bytes, error)) return false;
  const bool binary = EndsWith(path, ".spv") ||
                      (bytes.size() >= 4 && static_cast<uint8_t>(bytes[0]) == 0x03 && static_cast<uint8_t>(bytes[1]) == 0x02 &&
                       static_cast<uint8_t>(bytes[2]) == 0x23 && static_cast<uint8_t>(bytes[3]) == 0x07);
  if (binary) {
    if (bytes.size() % 4 != 0 || bytes.size() < 20) {
      error = "'" + path + "' is not a SPIR-V module: " + std::to_string(bytes.size()) +
              " bytes (a module is a whole number of 4-byte words, at least a 5-word header)";
      return false;
    }
    words.resize(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u) {
      error = "'" + path + "' is not a SPIR-V module: its first word is not the magic number 0x07230203";
      return false;
    }
    return true;
  }
  const CompiledGlsl compiled = CompileComputeGlsl(std::string(bytes.begin(), bytes.end()), path);
  if (compiled.words.empty()) {
    error = "glslang could not compile '" + path + "' as a GLSL compute shader:\n" + compiled.error;
    return false;
  }
  words = compiled.words;
  return true;
}

// Writes `text` to `path` ("-": `out`).
bool WriteOutput(const std::string& path, const std::string& text, std::ostream& out, std::string& error) {
  if (path == "-") {
    out << text;
    return true;
  }
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

std::string Dims(const simt::Dim3& d) {
  return std::to_string(d.x) + "," + std::to_string(d.y) + "," + std::to_string(d.z);
}

}  // namespace

int RunShader(const RunOptions& options, std::ostream& out, std::ostream& err) {
  std::string error;
  auto fail = [&](const std::string& message) {
    err << "vksim-run: " << message << "\n";
    return 1;
  };
  std::vector<uint32_t> words;
  if (!LoadShader(options.shader, words, error)) return fail(error);
  const spirv_exec::ValidatedModule validated = spirv_exec::ValidateForExecution(words);
  if (!validated.error.empty()) return fail("'" + options.shader + "' is not a valid Vulkan 1.3 module:\n" + validated.error);
  if (!validated.note.empty()) err << "vksim-run: note: " << validated.note << "\n";

  std::vector<spirv_exec::SpecializationConstant> specialization;
  for (const SpecializationSpec& s : options.specialization) specialization.push_back({s.id, s.bytes});
  spirv_exec::ProgramOptions program_options;
  program_options.warp_width = options.warp_width;
  program_options.optimize = options.optimize;
  program_options.name = options.shader;
  const spirv_exec::BuildResult built =
      spirv_exec::BuildComputeProgram(validated.words, options.entry_point, specialization, program_options);
  if (!built.program) return fail("'" + options.shader + "' cannot run: " + built.error);
  const spirv_exec::Program& program = *built.program;
  const spirv_exec::ProgramInfo& info = spirv_exec::GetProgramInfo(program);

  // Buffers: exactly one per binding the shader uses, of the kind it declares.
  std::map<std::pair<uint32_t, uint32_t>, const BufferSpec*> given;
  for (const BufferSpec& b : options.buffers) {
    if (!given.emplace(std::make_pair(b.set, b.binding), &b).second) {
      return fail("set " + std::to_string(b.set) + " binding " + std::to_string(b.binding) + " is given twice");
    }
  }
  for (const spirv_exec::ResourceUse& use : info.resources) {
    const std::string name = "set " + std::to_string(use.set) + " binding " + std::to_string(use.binding);
    auto it = given.find({use.set, use.binding});
    if (it == given.end()) return fail(name + " is used by the shader but no --buffer gives it");
    if (use.array_size != 1) return fail(name + " is a descriptor array, which vksim-run does not bind (one buffer per binding)");
    const bool uniform = it->second->kind == BufferKind::kUniform;
    if (use.kind == spirv_exec::DescriptorKind::kUniformBuffer && !uniform) {
      return fail(name + " is a uniform buffer in the shader: add 'uniform' to its --buffer");
    }
    if (use.kind == spirv_exec::DescriptorKind::kStorageBuffer && uniform) {
      return fail(name + " is a storage buffer in the shader, but its --buffer says 'uniform'");
    }
  }
  for (const auto& [key, spec] : given) {
    bool used = false;
    for (const spirv_exec::ResourceUse& use : info.resources) used = used || (use.set == key.first && use.binding == key.second);
    if (!used) err << "vksim-run: note: set " << key.first << " binding " << key.second << " is not used by the shader\n";
  }
  if (options.push_constants.size() < info.push_constant_bytes) {
    return fail("the shader reads " + std::to_string(info.push_constant_bytes) + " bytes of push constants, but --push gives " +
                std::to_string(options.push_constants.size()));
  }
  std::vector<std::vector<std::byte>> contents(options.buffers.size());
  std::vector<spirv_exec::DescriptorSetContents> sets(spirv_exec::kMaxBoundDescriptorSets);
  for (size_t i = 0; i < options.buffers.size(); ++i) {
    const BufferSpec& b = options.buffers[i];
    std::optional<std::vector<std::byte>> bytes = MakeBufferContents(b, error);
    if (!bytes) return fail(error);
    contents[i] = std::move(*bytes);
    auto& bindings = sets[b.set].bindings;
    if (bindings.size() <= b.binding) bindings.resize(b.binding + 1);
    const spirv_exec::DescriptorKind kind =
        b.kind == BufferKind::kUniform ? spirv_exec::DescriptorKind::kUniformBuffer : spirv_exec::DescriptorKind::kStorageBuffer;
    bindings[b.binding] = {spirv_exec::Descriptor{kind, {contents[i].data(), contents[i].size()}}};
  }

  const bool on_ptx = options.executor == "ptx", on_both = options.executor == "both";
  if (!on_ptx && !on_both && options.executor != "spirv") {
    return fail("--executor " + options.executor + " is not one of spirv, ptx, both");
  }
  if (on_both && (!options.json.empty() || !options.html.empty() || !options.timeline.empty() || !options.trace.empty())) {
    return fail("--executor both writes the two paths' statistics side by side (--listing) only");
  }
  PtxKernel ptx;
  if (on_ptx || on_both) {
    ptx = BuildPtxKernel(validated.words, options);
    if (!ptx.program) return fail("'" + options.shader + "' cannot run on the PTX path: " + ptx.error);
  }
  const std::vector<std::vector<std::byte>> initial_contents = contents;

  // Observers: statistics always; a timeline and an instruction trace when asked.
  const trace::ProgramListing listing =
      on_ptx ? trace::ListPtxProgram(*ptx.program, ptx.translation.ptx) : trace::ListProgram(program);
  const uint32_t instruction_count = on_ptx ? static_cast<uint32_t>(ptx_exec::DescribePtxInstructions(*ptx.program).size())
                                            : spirv_exec::InstructionCount(program);
  trace::StatisticsCollector statistics(instruction_count, info.warp_width);
  trace::TimelineRecorder timeline;
  trace::TraceSelection selection;
  selection.warps = options.trace_warps.empty() ? std::vector<trace::WarpKey>{trace::WarpKey{}} : options.trace_warps;
  selection.lanes = options.trace_lanes;
  selection.max_records = options.trace_limit;
  trace::InstructionTrace instruction_trace(listing, info.warp_width, selection);
  trace::ObserverList observers;
  observers.Add(&statistics);
  // --executor both: each path's writes, to name the first one where they differ.
  trace::WriteLog spirv_writes([&listing](uint32_t root) -> std::optional<trace::BindingName> {
    if (root >= listing.roots.size() || !listing.roots[root].is_binding) return std::nullopt;
    return trace::BindingName{listing.roots[root].set, listing.roots[root].binding};
  });
  if (on_both) observers.Add(&spirv_writes);
  if (!options.timeline.empty()) observers.Add(&timeline);
  if (!options.trace.empty()) observers.Add(&instruction_trace);

  simt::MachineConfig machine = simt::DefaultMachineConfig();
  machine.warp_width = options.warp_width;
  if (options.threads != 0) machine.worker_threads = options.threads;
  spirv_exec::DispatchRequest request;
  request.program = &program;
  for (uint32_t s = 0; s < spirv_exec::kMaxBoundDescriptorSets; ++s) {
    if (!sets[s].bindings.empty()) request.resources.sets[s] = &sets[s];
  }
  request.resources.push_constants = options.push_constants;
  request.group_count = options.groups;
  request.observer = &observers;
  request.machine = &machine;
  request.label = "vksim-run dispatch";
  int status = 0;
  if (on_ptx) {
    const std::string problem = RunPtxKernelOn(ptx, options, contents, &observers);
    if (!problem.empty()) {
      err << "vksim-run: on the PTX path: " << problem << "\n";
      status = 2;
    }
  } else {
    const spirv_exec::DispatchResult result = spirv_exec::RunCompute(request);
    if (result.fault) {
      err << "vksim-run: the shader faulted: " << result.fault.Describe() << "\n";
      status = 2;
    }
  }
  std::string comparison;
  if (on_both) {
    std::vector<std::vector<std::byte>> ptx_contents = initial_contents;
    trace::StatisticsCollector ptx_statistics(static_cast<uint32_t>(ptx_exec::DescribePtxInstructions(*ptx.program).size()),
                                              info.warp_width);
    trace::WriteLog ptx_writes([&ptx](uint32_t root) -> std::optional<trace::BindingName> {
      const std::optional<uint32_t> parameter = ptx_exec::BufferParameterOfRoot(*ptx.program, root);
      if (!parameter || *parameter >= ptx.translation.parameters.size()) return std::nullopt;
      const spirv_to_ptx::KernelParameter& p = ptx.translation.parameters[*parameter];
      return trace::BindingName{p.set, p.binding};
    });
    trace::ObserverList ptx_observers;
    ptx_observers.Add(&ptx_statistics);
    ptx_observers.Add(&ptx_writes);
    const std::string problem = RunPtxKernelOn(ptx, options, ptx_contents, &ptx_observers);
    if (!problem.empty()) {
      err << "vksim-run: on the PTX path: " << problem << "\n";
      status = 2;
    }
    std::vector<std::string> agreement;
    for (size_t i = 0; i < options.buffers.size(); ++i) {
      const BufferSpec& b = options.buffers[i];
      std::string line = "set " + std::to_string(b.set) + " binding " + std::to_string(b.binding) + ": ";
      size_t first = 0;
      while (first < contents[i].size() && contents[i][first] == ptx_contents[i][first]) ++first;
      if (first == contents[i].size()) {
        line += "both paths left the same " + std::to_string(first) + " bytes";
      } else {
        line += "the paths differ from byte " + std::to_string(first);
        status = std::max(status, 3);
      }
      agreement.push_back(line);
    }
    if (const std::optional<trace::WriteDifference> d = trace::FirstWriteDifference(spirv_writes, ptx_writes)) {
      agreement.push_back(trace::FormatWriteDifference(*d, listing, "SPIR-V", trace::ListPtxProgram(*ptx.program, ptx.translation.ptx), "PTX"));
    } else {
      agreement.push_back("every lane wrote the same words in the same order on both paths (" +
                          std::to_string(spirv_writes.words()) + " words" +
                          (spirv_writes.truncated() || ptx_writes.truncated() ? ", the logs were cut short" : "") + ")");
    }
    comparison = FormatPathComparison(statistics.Result(), ptx_statistics.Result(), agreement);
  }

  for (size_t i = 0; i < options.buffers.size(); ++i) {
    const BufferSpec& b = options.buffers[i];
    if (b.print) {
      out << "set " << b.set << " binding " << b.binding << " (" << ElementTypeName(b.type) << "):\n"
          << FormatElements(contents[i], b.type);
    }
    if (!b.out.empty() &&
        !WriteOutput(b.out, std::string(reinterpret_cast<const char*>(contents[i].data()), contents[i].size()), out, error)) {
      return fail(error);
    }
  }
  const trace::DispatchStatistics stats = statistics.Result();
  trace::DispatchDescription dispatch;
  dispatch.label = "vksim-run " + options.shader + " --groups " + Dims(options.groups);
  dispatch.group_count = options.groups;
  dispatch.workgroup_size = info.workgroup_size;
  dispatch.warp_width = info.warp_width;
  const bool any_output = !options.listing.empty() || !options.json.empty() || !options.html.empty() ||
                          !options.timeline.empty() || !options.trace.empty();
  const std::string listing_path = options.listing.empty() && !any_output ? "-" : options.listing;
  const std::string listing_text = on_both ? comparison : trace::FormatListing(listing, dispatch, stats, options.listing_rows);
  if (!listing_path.empty() && !WriteOutput(listing_path, listing_text, out, error)) {
    return fail(error);
  }
  if (!options.json.empty() &&
      !WriteOutput(options.json, trace::StatisticsJson(listing, dispatch, stats).dump(1) + "\n", out, error)) {
    return fail(error);
  }
  if (!options.html.empty() && !WriteOutput(options.html, trace::FormatHtml(listing, dispatch, stats), out, error)) {
    return fail(error);
  }
  if (!options.timeline.empty() && !WriteOutput(options.timeline, timeline.ChromeTrace().dump() + "\n", out, error)) {
    return fail(error);
  }
  if (!options.trace.empty() && !WriteOutput(options.trace, instruction_trace.Format(), out, error)) {
    return fail(error);
  }
  return status;
}

}  // namespace vksim::run
