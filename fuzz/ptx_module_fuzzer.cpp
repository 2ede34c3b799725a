// libFuzzer target: PTX text through the PTX parser (ptx_exec/parser.h) and, when it parses,
// the decoder (ptx_exec/decode.h) and the executor's program builder (ptx_exec/program.h).
// Any input must end in a program or an error that says why, never a crash, hang or sanitizer
// report.
// Seeded with the committed CUDA kernels' PTX (shaders/cuda/ptx/, fuzz/run.sh).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ptx_exec/decode.h"
#include "ptx_exec/parser.h"
#include "ptx_exec/program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  vksim::ptx_exec::ParseResult result = vksim::ptx_exec::ParsePtx(text);
  if (!result.module && (result.error.where.line == 0 || result.error.message.empty())) {
    __builtin_trap();  // every failure must say where and why
  }
  if (result.module) {
    vksim::ptx_exec::DecodeResult decoded = vksim::ptx_exec::DecodeModule(*result.module);
    if (!decoded.module && decoded.error.message.empty()) __builtin_trap();
    // And the executor's program builder, for every kernel (one 32-thread CTA).
    for (const vksim::ptx_exec::Function& function : result.module->functions) {
      if (!function.is_entry || !function.has_body) continue;
      vksim::ptx_exec::PtxProgramOptions options;
      options.block_size = vksim::simt::Dim3{32, 1, 1};
      vksim::ptx_exec::PtxBuildResult built =
          vksim::ptx_exec::BuildPtxProgram(text, function.name, options);
      if (!built.program && built.error.empty()) __builtin_trap();
    }
  }
  return 0;
}
