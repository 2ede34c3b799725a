// Stability stress tests (issue 6, item 4): numerically sensitive shaders must give
// bit-identical results across runs, worker-thread counts and warp widths (which change how
// workgroups are scheduled and how lanes are grouped), must round every operation as written
// (checked bit for bit against the same loop in host fp32 compiled with -ffp-contract=off),
// and must propagate NaN and Inf as IEEE 754 says on extreme inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "tests/support/shader_runner.h"

namespace vksim::accuracy {
namespace {

struct Config {
  uint32_t threads;
  uint32_t warp_width;
};
constexpr Config kConfigs[] = {{1, 32}, {2, 32}, {4, 32}, {1, 4}, {2, 8}, {4, 16}, {4, 64}, {3, 32}};

// Runs `shader` over `count` invocations (64 per group) and returns the first buffer.
template <typename Push>
std::vector<float> Run(const std::string& shader, uint32_t count, size_t floats_per_invocation, const Push& push,
                       const Config& config, std::vector<float>* input = nullptr) {
  testing::ShaderRun run;
  run.shader_dir = VKSIM_ACCURACY_SHADER_DIR;
  run.threads = config.threads;
  run.warp_width = config.warp_width;
  std::vector<float> out(count * floats_per_invocation, -1.0f);
  if (input != nullptr) run.Bind(*input);
  run.Bind(out);
  run.Push(push);
  run.groups = simt::Dim3{(count + 63) / 64, 1, 1};
  EXPECT_TRUE(run.Run(shader)) << run.build_error;
  EXPECT_FALSE(run.result.fault) << run.result.fault.Describe();
  // The watchdog's margin (issue 10, item 7): the Kahan summation here runs the longest
  // workgroups of the tests, samples and benchmarks (README, VKSIM_WORKGROUP_BUDGET). Each stays
  // 16x below the default budgets, counted in instructions, at every warp width.
  const simt::MachineConfig defaults;
  EXPECT_LE(run.result.stats.peak_workgroup_warp_instructions,
            defaults.workgroup_budget_per_warp * run.result.stats.warps_per_workgroup / 16)
      << shader << ": " << run.result.stats.peak_workgroup_warp_instructions << " warp instructions in one workgroup of "
      << run.result.stats.warps_per_workgroup << " warps";
  EXPECT_LE(run.result.stats.warp_instructions, defaults.instruction_budget / 16) << shader;
  return out;
}

bool BitIdentical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

template <typename Push>
std::vector<float> RunEverywhere(const std::string& shader, uint32_t count, size_t per, const Push& push,
                                 std::vector<float>* input = nullptr) {
  const std::vector<float> first = Run(shader, count, per, push, kConfigs[0], input);
  for (const Config& c : kConfigs) {
    EXPECT_TRUE(BitIdentical(first, Run(shader, count, per, push, c, input)))
        << shader << " differs with " << c.threads << " threads, warp width " << c.warp_width;
  }
  return first;
}

uint32_t Bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

TEST(Stability, CancellationKeepsWhatTheRewrittenFormKeeps) {
  struct { uint32_t count; } push{240};
  const std::vector<float> r = RunEverywhere("stability_cancellation.comp", 240, 4, push);
  for (uint32_t i = 0; i < 240; ++i) {
    const float k = static_cast<float>(i % 24 + 1);
    const float x = 1.0f + std::exp2(-k);
    const volatile float xx = x * x;  // the naive form, rounded as written
    EXPECT_EQ(Bits(r[i * 4 + 0]), Bits(xx - 1.0f)) << i;
    EXPECT_EQ(Bits(r[i * 4 + 1]), Bits((x - 1.0f) * (x + 1.0f))) << i;
    // (x - 1)(x + 1) rounds once; x * x - 1 has already dropped the 2^-2k term once 2k > 24.
    const double exact = (static_cast<double>(x) - 1) * (static_cast<double>(x) + 1);
    EXPECT_EQ(r[i * 4 + 1], static_cast<float>(exact)) << i;  // one rounding
    if (k >= 13 && k <= 22) {
      EXPECT_NE(r[i * 4 + 0], r[i * 4 + 1]) << "naive form kept the low bits at k = " << k;
    }
    // 2 sin^2(t/2) stays accurate where 1 - cos(t) keeps only the bits of cos(t) below 1.
    const double t = std::exp2(-k * 0.5);
    const double one_minus_cos = 2 * std::sin(t / 2) * std::sin(t / 2);
    EXPECT_NEAR(r[i * 4 + 3], one_minus_cos, one_minus_cos * 1e-6) << i;
    EXPECT_NEAR(r[i * 4 + 2], one_minus_cos, std::ldexp(1.0, -24)) << i;
  }
}

TEST(Stability, KahanSummationBeatsNaiveAndMatchesHostBitForBit) {
  struct { uint32_t count, terms; } push{128, 20000};
  const std::vector<float> r = RunEverywhere("stability_summation.comp", 128, 2, push);
  for (uint32_t i = 0; i < 128; ++i) {
    float naive = 0, sum = 0, compensation = 0;
    double exact = 0;
    for (uint32_t k = 1; k <= push.terms; ++k) {
      const float term = 1.0f / (static_cast<float>(k) * static_cast<float>(k) + static_cast<float>(i));
      naive += term;
      const float y = term - compensation;
      const float t = sum + y;
      compensation = (t - sum) - y;
      sum = t;
      exact += static_cast<double>(term);
    }
    EXPECT_EQ(Bits(r[i * 2]), Bits(naive)) << i;
    EXPECT_EQ(Bits(r[i * 2 + 1]), Bits(sum)) << i;
    const double kahan_error = std::fabs(r[i * 2 + 1] - exact), naive_error = std::fabs(r[i * 2] - exact);
    EXPECT_LE(kahan_error, std::ldexp(std::fabs(exact), -23)) << "Kahan sum off by more than 1 ULP at " << i;
    EXPECT_LE(kahan_error, naive_error) << i;
  }
}

TEST(Stability, LogisticMapIsBitIdenticalToHostFp32) {
  struct { uint32_t count, steps; } push{1000, 5000};
  const std::vector<float> r = RunEverywhere("stability_logistic.comp", 1000, 1, push);
  for (uint32_t i = 0; i < 1000; ++i) {
    const float rate = 3.9f + static_cast<float>(i) * 1e-6f;
    float x = 0.5f;
    for (uint32_t n = 0; n < push.steps; ++n) x = rate * x * (1.0f - x);
    ASSERT_EQ(Bits(r[i]), Bits(x)) << "invocation " << i;
  }
}

TEST(Stability, IllConditionedSolveIsDeterministicAndRoundedAsWritten) {
  constexpr int N = 6;
  struct { uint32_t count; } push{256};
  const std::vector<float> r = RunEverywhere("stability_solve.comp", 256, N, push);
  for (uint32_t i = 0; i < 256; ++i) {
    const float shift = static_cast<float>(i) * 1e-4f;
    float a[N][N + 1];
    for (int row = 0; row < N; ++row) {
      float row_sum = 0;
      for (int c = 0; c < N; ++c) {
        a[row][c] = 1.0f / static_cast<float>(row + c + 1) + (row == c ? shift : 0.0f);
        row_sum += a[row][c];
      }
      a[row][N] = row_sum;
    }
    for (int p = 0; p < N; ++p) {
      int best = p;
      for (int row = p + 1; row < N; ++row) if (std::fabs(a[row][p]) > std::fabs(a[best][p])) best = row;
      for (int c = 0; c <= N; ++c) std::swap(a[p][c], a[best][c]);
      for (int row = p + 1; row < N; ++row) {
        const float f = a[row][p] / a[p][p];
        for (int c = p; c <= N; ++c) a[row][c] -= f * a[p][c];
      }
    }
    float x[N];
    for (int row = N - 1; row >= 0; --row) {
      float s = a[row][N];
      for (int c = row + 1; c < N; ++c) s -= a[row][c] * x[c];
      x[row] = s / a[row][row];
    }
    for (int k = 0; k < N; ++k) ASSERT_EQ(Bits(r[i * N + k]), Bits(x[k])) << "invocation " << i << " x" << k;
    // Well-shifted systems recover the all-ones solution; the unshifted Hilbert one may not.
    if (shift >= 0.01f) {
      for (int k = 0; k < N; ++k) EXPECT_NEAR(r[i * N + k], 1.0f, 1e-2f) << i;
    }
  }
}

// The IEEE class of a value: NaN, +-Inf, +-0, subnormal or normal with its sign.
int ClassOf(float v) {
  const int sign = std::signbit(v) ? 1 : 0;
  switch (std::fpclassify(v)) {
    case FP_NAN: return 100;  // the sign of a NaN is not specified
    case FP_INFINITE: return 10 + sign;
    case FP_ZERO: return 20 + sign;
    case FP_SUBNORMAL: return 30 + sign;
    default: return 40 + sign;
  }
}

TEST(Stability, ExtremeInputsPropagateNanAndInfAsIeeeSays) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float values[] = {0.0f, -0.0f, 1.0f, -1.0f, inf, -inf, nan, 1e-45f, -1e-45f, 1.17549435e-38f,
                          3.4028235e38f, -3.4028235e38f, 1e30f, 100.0f, -100.0f, 0.5f};
  std::vector<float> xy;
  for (float x : values) {
    for (float y : values) xy.insert(xy.end(), {x, y});
  }
  const uint32_t count = static_cast<uint32_t>(xy.size() / 2);
  struct { uint32_t count; } push{count};
  const std::vector<float> r = RunEverywhere("stability_extremes.comp", count, 16, push, &xy);
  for (uint32_t i = 0; i < count; ++i) {
    const float x = xy[i * 2], y = xy[i * 2 + 1];
    const double dx = x, dy = y;
    // IEEE results, each computed exactly then rounded once (vksim's precise mode), except
    // dot and mix, which the interpreter evaluates in fp32 step by step.
    const float expected[16] = {
        x + y, x - y, x * y, x / y, static_cast<float>(std::sqrt(dx)), static_cast<float>(std::log(dx)),
        static_cast<float>(std::exp(dx)), static_cast<float>(std::pow(dx, dy)), static_cast<float>(std::fma(dx, dy, dx)),
        x * y + y * x, static_cast<float>(std::sqrt(dx * dx + dy * dy)), static_cast<float>(std::sin(dx)),
        static_cast<float>(std::atan2(dx, dy)), x * 0.5f + y * 0.5f, x * 0.0f, static_cast<float>(1.0 / std::sqrt(dx))};
    for (int k = 0; k < 16; ++k) {
      EXPECT_EQ(ClassOf(r[i * 16 + k]), ClassOf(expected[k]))
          << "operation " << k << " of (" << x << ", " << y << "): got " << r[i * 16 + k] << ", IEEE says " << expected[k];
    }
  }
}

}  // namespace
}  // namespace vksim::accuracy
