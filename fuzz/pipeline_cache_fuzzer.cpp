// libFuzzer target: initial data of vkCreatePipelineCache, parsed by the ICD's PipelineCache,
// then written back with vkGetPipelineCacheData (fuzz/fuzz_inputs.h). With VKSIM_FUZZ_SEED_DIR
// set, it first writes a valid cache blob of this build there (fuzz/run.sh seeds with it).
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("VKSIM_FUZZ_SEED_DIR")) {
    const std::vector<uint8_t> seed = vksim::fuzz::ValidPipelineCacheData();
    std::ofstream(std::string(dir) + "/valid_cache.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(seed.data()), static_cast<std::streamsize>(seed.size()));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vksim::fuzz::RunPipelineCacheInput(data, size);
  return 0;
}
