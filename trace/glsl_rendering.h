// The whole module as GLSL, by SPIRV-Cross (for reports on modules without source lines).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace vksim::trace {

// On failure, returns false and `error` says why.
bool RenderGlsl(std::span<const uint32_t> words, std::string& glsl, std::string& error);

}  // namespace vksim::trace
