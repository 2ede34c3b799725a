// The draw fuzz target's runner (fuzz/draw_inputs.h) in the ordinary suite: hostile geometry
// (NaN and infinite positions, coordinates far outside the guard band, degenerate and sliver
// triangles, zero-area and inverted viewports, random indices, strides and formats) never
// crashes, hangs or writes outside the attachments. Inputs come from a fixed pseudo-random
// stream, some of them biased toward special floats, so the test is the same on every run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz/draw_inputs.h"

namespace vksim::fuzz {
namespace {

std::vector<uint8_t> Input(uint32_t seed, size_t size) {
  std::vector<uint8_t> bytes(size);
  uint64_t state = 0x9e3779b97f4a7c15ull * (seed + 1);
  for (size_t i = 0; i < size; i += 4) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    uint32_t word = static_cast<uint32_t>(state);
    // Every fourth word a float worth trying: NaN, infinities, huge, tiny, +-1, 0.
    static const float kSpecial[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                     -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 1e-30f, 1.0f, -1.0f,
                                     0.0f, 3e6f, 0.5f, 48.0f};
    if ((state >> 40) % 4 == 0) std::memcpy(&word, &kSpecial[(state >> 44) % 12], 4);
    std::memcpy(bytes.data() + i, &word, std::min<size_t>(4, size - i));
  }
  return bytes;
}

TEST(DrawFuzz, HostileDrawsStayInsideTheirAttachments) {
  uint64_t primitives = 0;
  for (uint32_t seed = 0; seed < 400; ++seed) {
    const std::vector<uint8_t> bytes = Input(seed, 64 + (seed * 37) % 2048);
    const DrawOutcome outcome = RunDrawInput(bytes.data(), bytes.size());
    ASSERT_TRUE(outcome.guards_intact) << "input " << seed << " wrote outside its attachments";
    primitives += outcome.primitives;
  }
  EXPECT_GT(primitives, 1000u);  // the inputs do reach the rasterizer
}

TEST(DrawFuzz, EmptyAndTinyInputsAreHarmless) {
  for (size_t size = 0; size < 80; ++size) {
    const std::vector<uint8_t> bytes(size, 0xff);
    EXPECT_TRUE(RunDrawInput(bytes.data(), bytes.size()).guards_intact) << size;
  }
}

}  // namespace
}  // namespace vksim::fuzz
