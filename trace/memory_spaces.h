// The trace tool's view of the machine's memory spaces (simt/observer.h): a stable name for
// reports and JSON, and which cost model applies (statistics.h).
#pragma once

#include <cstddef>
#include <iterator>
#include <string_view>

#include "simt/observer.h"

namespace vksim::trace {

inline constexpr simt::MemorySpace kMemorySpaces[] = {
    simt::MemorySpace::kGlobal,    simt::MemorySpace::kConstant,   simt::MemorySpace::kParameter,
    simt::MemorySpace::kWorkgroup, simt::MemorySpace::kInvocation,
};
inline constexpr size_t kMemorySpaceCount = std::size(kMemorySpaces);

constexpr std::string_view SpaceName(simt::MemorySpace space) {
  switch (space) {
    case simt::MemorySpace::kGlobal: return "global";
    case simt::MemorySpace::kConstant: return "constant";
    case simt::MemorySpace::kParameter: return "parameter";
    case simt::MemorySpace::kWorkgroup: return "workgroup";
    case simt::MemorySpace::kInvocation: return "invocation";
  }
  return "?";
}

// Device memory, which moves in 32-byte sectors: storage buffers and device addresses
// (global), uniform buffers (constant).
constexpr bool IsSectored(simt::MemorySpace space) {
  switch (space) {
    case simt::MemorySpace::kGlobal:
    case simt::MemorySpace::kConstant:
      return true;
    case simt::MemorySpace::kParameter:
    case simt::MemorySpace::kWorkgroup:
    case simt::MemorySpace::kInvocation:
      return false;
  }
  return false;
}

}  // namespace vksim::trace
