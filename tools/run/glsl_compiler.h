// GLSL compute shaders compiled to SPIR-V by glslang's library, with the debug information a
// trace wants (the equivalent of `glslangValidator -gVS`: NonSemantic.Shader.DebugInfo.100
// lines and the source text embedded), for Vulkan 1.3 (SPIR-V 1.6).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vksim::run {

struct CompiledGlsl {
  std::vector<uint32_t> words;  // empty on failure
  std::string error;            // glslang's log when it failed
};

// `file_name` names the source in the debug information and in error messages.
CompiledGlsl CompileComputeGlsl(const std::string& source, const std::string& file_name);

}  // namespace vksim::run
