// libFuzzer target: PTX text through the PTX parser (ptx_exec/parser.h) and, when it parses,
// the decoder (ptx_exec/decode.h). Any input must end in a decoded module or an error with a
// line and column, never a crash, hang or sanitizer report.
// Seeded with the committed CUDA kernels' PTX (shaders/cuda/ptx/, fuzz/run.sh).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ptx_exec/decode.h"
#include "ptx_exec/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  vksim::ptx_exec::ParseResult result = vksim::ptx_exec::ParsePtx(text);
  if (!result.module && (result.error.where.line == 0 || result.error.message.empty())) {
    __builtin_trap();  // every failure must say where and why
  }
  if (result.module) {
    vksim::ptx_exec::DecodeResult decoded = vksim::ptx_exec::DecodeModule(*result.module);
    if (!decoded.module && decoded.error.message.empty()) __builtin_trap();
  }
  return 0;
}
