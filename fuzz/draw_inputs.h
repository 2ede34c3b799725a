// Hostile draws (issue 13, item 12), wrapped as one "run this input" function that the libFuzzer
// target (fuzz/draw_fuzzer.cpp) and the robustness suite (tests/robustness/draw_fuzz_test.cpp)
// share. The input's bytes become a draw's parameters and data, read as they come (NaN and
// infinite floats, huge and negative values included): the viewport and depth range, the
// scissor and render area, topology, culling, front face, depth test and compare op, primitive
// restart, 16- or 32-bit indices with a vertex offset, a vertex-buffer binding (stride, offset,
// attribute format from the whole format table) read through graphics/vertex_input, and clip
// positions. The draw then runs through graphics/ (assembly, clipping, setup, tiles, a CPU
// fragment stage, depth test, blending) into a small color and depth attachment that sit inside
// guard bytes. It must return normally for every input, never write outside the attachments
// (the guards are checked; ASan watches the rest) and never hang.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vksim::fuzz {

struct DrawOutcome {
  uint64_t primitives = 0;           // assembled
  uint64_t fragments = 0;            // shaded
  bool guards_intact = true;         // no byte outside the attachments changed
};

DrawOutcome RunDrawInput(const uint8_t* data, size_t size);

}  // namespace vksim::fuzz
