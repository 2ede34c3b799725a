// libFuzzer target: images, transfer regions, views and texel coordinates (fuzz/image_inputs.cpp).
// Starts from an empty corpus (every byte string is a valid input); fuzz/run.sh runs it.
#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vksim::fuzz::RunImageInput(data, size);
  return 0;
}
