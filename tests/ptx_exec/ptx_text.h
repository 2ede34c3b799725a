// The PTX tests read whole PTX files (the committed nvcc and clang output) as text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vksim::ptx_exec {

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace vksim::ptx_exec
