// libFuzzer target: SPIR-V module bytes through validation, program building and a small
// dispatch (fuzz/fuzz_inputs.h). Seeded with the repository's compiled shaders (fuzz/run.sh).
#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vksim::fuzz::RunSpirvInput(data, size);
  return 0;
}
