// libFuzzer target: hostile draw parameters and vertex data through graphics/ (see
// fuzz/draw_inputs.h). A write outside the attachments aborts, as a crash would.
#include <cstdlib>

#include "fuzz/draw_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!vksim::fuzz::RunDrawInput(data, size).guards_intact) std::abort();
  return 0;
}
