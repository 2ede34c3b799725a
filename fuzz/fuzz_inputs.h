// The parsers of outside input that vksim exposes, and its image code, wrapped as "run this input" functions so
// that the libFuzzer targets (fuzz/*_fuzzer.cpp) and the regression test over inputs they once
// crashed on (tests/robustness/fuzz_regression_test.cpp) execute exactly the same code.
//   RunSpirvInput          module bytes -> ValidateModule -> BuildComputeProgram -> the device
//                          limits the ICD checks -> a small RunCompute dispatch, tiny budget
//   RunPipelineCacheInput  bytes -> the ICD's pipeline cache (vkCreatePipelineCache's parser)
//                          -> vkGetPipelineCacheData round trip
//   RunImageInput          bytes -> images, a buffer, transfer regions, views and texel
//                          coordinates (fuzz/image_inputs.cpp): refused regions name their
//                          rule, accepted ones run, and no guard byte around any resource changes
// All return normally for every input; a crash, sanitizer report or abort (a broken rule traps)
// is the bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vksim::fuzz {

// What became of an input (for the regression test's expectations; the fuzzers ignore it).
enum class Outcome { kRejectedByValidator, kRejectedByBuilder, kRejectedByLimits, kDispatched };

Outcome RunSpirvInput(const uint8_t* data, size_t size);
void RunPipelineCacheInput(const uint8_t* data, size_t size);
// Returns how many of the input's operations passed their checks and ran.
size_t RunImageInput(const uint8_t* data, size_t size);
// Cache data this build accepts (header of this device, three keys): a seed.
std::vector<uint8_t> ValidPipelineCacheData();

}  // namespace vksim::fuzz
