// vksim-run's work, apart from its command line (main.cpp): load or compile one compute
// shader, make its buffers, run one dispatch on the SPIR-V executor, the PTX path or both with
// the trace observers attached, and write what was asked for. Returns the process exit status: 0 on success, 1 when
// the inputs are wrong (a message on `err` says which), 2 when the shader faulted, 3 when
// --executor both found that the two paths left different bytes in a buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "simt/dim3.h"
#include "tools/run/run_spec.h"
#include "trace/statistics.h"

namespace vksim::run {

struct RunOptions {
  std::string shader;       // .spv (SPIR-V binary) or GLSL source (.comp, .glsl)
  std::string entry_point = "main";
  simt::Dim3 groups{1, 1, 1};
  std::vector<BufferSpec> buffers;
  std::vector<std::byte> push_constants;
  std::vector<SpecializationSpec> specialization;
  uint32_t warp_width = 32;
  uint32_t threads = 0;     // 0: the machine's default
  bool optimize = true;     // as the ICD does
  // "spirv": the SPIR-V executor; "ptx": translated to PTX (spirv_to_ptx) on the PTX executor,
  // with per-PTX-line statistics; "both": both from the same buffers, the statistics side by
  // side as the listing (the SPIR-V path's buffers are the ones printed and written).
  std::string executor = "spirv";
  // Outputs ("-" is standard output); empty: not written.
  std::string listing;
  size_t listing_rows = 0;  // 0: every executed row
  std::string json;
  std::string html;
  std::string timeline;
  std::string trace;
  std::vector<trace::WarpKey> trace_warps;  // empty: warp 0 of workgroup (0,0,0)
  uint64_t trace_lanes = ~uint64_t{0};
  size_t trace_limit = 2000;
};

int RunShader(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vksim::run
