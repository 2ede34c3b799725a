// A three-component size or index (workgroup counts, workgroup sizes, ids).
#pragma once

#include <cstdint>

namespace vksim::simt {

struct Dim3 {
  uint32_t x = 1, y = 1, z = 1;
  constexpr uint64_t Volume() const { return uint64_t{x} * y * z; }
  friend constexpr bool operator==(const Dim3&, const Dim3&) = default;
};

}  // namespace vksim::simt
