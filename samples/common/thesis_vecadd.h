// The seed thesis's vector-add workload, shared by the GLSL (vecadd) and PTX (ptx_vecadd)
// samples so that both paths compute exactly the same thing: A[i] = A[i] + B[i] on 16384 ints.
#pragma once

#include <cstdint>
#include <vector>

namespace samples {

inline constexpr uint32_t kThesisVecaddElements = 16384;

// Inputs with negative values and carries, so a wrong sign or width would show; `expected`
// receives A + B.
inline void FillThesisVecaddInputs(int32_t* a, int32_t* b, std::vector<int32_t>& expected) {
  expected.resize(kThesisVecaddElements);
  for (uint32_t i = 0; i < kThesisVecaddElements; ++i) {
    a[i] = static_cast<int32_t>(i * 7u) - 50000;
    b[i] = static_cast<int32_t>(i * i % 65521u);
    expected[i] = a[i] + b[i];
  }
}

}  // namespace samples
