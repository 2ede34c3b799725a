// Tests of the PTX executor's half-precision instructions (ptx_exec/handlers_f16.cpp), float
// atomics and null/device addresses, on one warp: every lane computes on its own inputs and the
// results are checked against the host's _Float16 arithmetic (which rounds once, to nearest even,
// as PTX's .rn does) or against hand-computed values.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ptx_exec/program.h"

namespace vksim::ptx_exec {
namespace {

// A kernel k(out, in): 32 lanes, lane l reads in[l] into %r1 and writes %r2 to out[l].
std::string Kernel(const std::string& body) {
  return ".version 8.0\n.target sm_90\n.address_size 64\n"
         ".visible .entry k(.param .u64 out, .param .u64 in)\n{\n"
         ".reg .pred %p<4>;\n.reg .b16 %h<8>;\n.reg .b32 %r<8>;\n.reg .f32 %f<8>;\n.reg .f64 %fd<4>;\n.reg .b64 %rd<8>;\n"
         "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd4, [in];\n  mov.u32 %r7, %tid.x;\n"
         "  mul.wide.u32 %rd2, %r7, 4;\n  add.s64 %rd3, %rd1, %rd2;\n  add.s64 %rd5, %rd4, %rd2;\n"
         "  ld.global.u32 %r1, [%rd5];\n" +
         body + "\n  st.global.u32 [%rd3], %r2;\n  ret;\n}\n";
}

// Runs the kernel; `in` (resized to 32 words) is the second buffer, as the kernel left it.
std::vector<uint32_t> RunWith(const std::string& body, std::vector<uint32_t>& in, std::string* error = nullptr) {
  PtxProgramOptions options;
  options.block_size = simt::Dim3{32, 1, 1};
  PtxBuildResult built = BuildPtxProgram(Kernel(body), "k", options);
  if (!built.program) {
    if (error != nullptr) *error = built.error;
    return {};
  }
  in.resize(32);
  std::vector<uint32_t> out(32, 0xdeadbeefu);
  PtxLaunch launch;
  launch.program = built.program.get();
  launch.arguments.push_back(PtxArgument::Buffer(out.data(), out.size() * 4));
  launch.arguments.push_back(PtxArgument::Buffer(in.data(), in.size() * 4));
  PtxLaunchResult result = RunPtxKernel(launch);
  EXPECT_TRUE(result.error.empty()) << result.error;
  EXPECT_FALSE(result.fault) << result.fault.Describe();
  return out;
}
std::vector<uint32_t> RunKernel(const std::string& body, std::vector<uint32_t> in, std::string* error = nullptr) {
  return RunWith(body, in, error);
}

uint16_t Bits(_Float16 h) { return std::bit_cast<uint16_t>(h); }
_Float16 Half(uint16_t bits) { return std::bit_cast<_Float16>(bits); }
uint32_t Pair(_Float16 low, _Float16 high) { return uint32_t{Bits(low)} | uint32_t{Bits(high)} << 16; }

// Inputs: two halves per lane (low: a, high: b), chosen so that sums and products round.
std::vector<uint32_t> HalfPairs() {
  std::vector<uint32_t> in;
  for (int l = 0; l < 32; ++l) {
    const _Float16 a = static_cast<_Float16>(1.0009765625 + l * 0.37);  // 1 + 2^-10 ...
    const _Float16 b = static_cast<_Float16>((l % 2 == 0 ? 1 : -1) * (3.001 + l * 11.25));
    in.push_back(Pair(a, b));
  }
  return in;
}

const char* kSplit = "  mov.b32 %r3, %r1;\n  cvt.u16.u32 %h1, %r3;\n  shr.u32 %r3, %r3, 16;\n  cvt.u16.u32 %h2, %r3;\n";

TEST(PtxHalf, ArithmeticRoundsOnceToNearestEven) {
  const std::vector<uint32_t> in = HalfPairs();
  struct Op {
    const char* ptx;
    _Float16 (*host)(_Float16, _Float16);
  };
  const Op ops[] = {
      {"add.rn.f16 %h3, %h1, %h2;", [](_Float16 a, _Float16 b) { return static_cast<_Float16>(double(a) + double(b)); }},
      {"sub.f16 %h3, %h1, %h2;", [](_Float16 a, _Float16 b) { return static_cast<_Float16>(double(a) - double(b)); }},
      {"mul.rn.f16 %h3, %h1, %h2;", [](_Float16 a, _Float16 b) { return static_cast<_Float16>(double(a) * double(b)); }},
      {"fma.rn.f16 %h3, %h1, %h2, %h1;",
       [](_Float16 a, _Float16 b) { return static_cast<_Float16>(std::fma(double(a), double(b), double(a))); }},
      {"min.f16 %h3, %h1, %h2;", [](_Float16 a, _Float16 b) { return b < a ? b : a; }},
      {"max.f16 %h3, %h1, %h2;", [](_Float16 a, _Float16 b) { return a < b ? b : a; }},
      {"neg.f16 %h3, %h2;", [](_Float16, _Float16 b) { return static_cast<_Float16>(-b); }},
      {"abs.f16 %h3, %h2;", [](_Float16, _Float16 b) { return static_cast<_Float16>(std::fabs(double(b))); }},
  };
  for (const Op& op : ops) {
    const std::vector<uint32_t> out = RunKernel(std::string(kSplit) + "  " + op.ptx + "\n  cvt.u32.u16 %r2, %h3;", in);
    ASSERT_EQ(out.size(), 32u) << op.ptx;
    for (int l = 0; l < 32; ++l) {
      const _Float16 a = Half(static_cast<uint16_t>(in[l])), b = Half(static_cast<uint16_t>(in[l] >> 16));
      EXPECT_EQ(out[l], Bits(op.host(a, b))) << op.ptx << " lane " << l << " a " << double(a) << " b " << double(b);
    }
  }
}

TEST(PtxHalf, PairsOperateOnBothHalves) {
  const std::vector<uint32_t> in = HalfPairs();
  const std::vector<uint32_t> out = RunKernel("  mul.rn.f16x2 %r2, %r1, %r1;\n  add.f16x2 %r2, %r2, %r1;", in);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) {
    auto f = [](uint16_t bits) {
      const double x = double(Half(bits));
      return static_cast<_Float16>(double(static_cast<_Float16>(x * x)) + x);
    };
    EXPECT_EQ(out[l], Pair(f(static_cast<uint16_t>(in[l])), f(static_cast<uint16_t>(in[l] >> 16)))) << "lane " << l;
  }
}

TEST(PtxHalf, ComparisonsSeeNanAsUnordered) {
  // Lane l compares a with b; odd lanes have a NaN a. Bits: lt, ltu, eq, nan.
  std::vector<uint32_t> in = HalfPairs();
  for (int l = 1; l < 32; l += 2) in[l] = (in[l] & 0xffff0000u) | 0x7e00u;
  const std::vector<uint32_t> out = RunKernel(std::string(kSplit) + R"(
  setp.lt.f16 %p1, %h1, %h2;
  selp.u32 %r2, 1, 0, %p1;
  setp.ltu.f16 %p1, %h1, %h2;
  selp.u32 %r4, 2, 0, %p1;
  or.b32 %r2, %r2, %r4;
  setp.eq.f16 %p1, %h1, %h1;
  selp.u32 %r4, 4, 0, %p1;
  or.b32 %r2, %r2, %r4;
  setp.nan.f16 %p1, %h1, %h2;
  selp.u32 %r4, 8, 0, %p1;
  or.b32 %r2, %r2, %r4;)", in);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) {
    const _Float16 a = Half(static_cast<uint16_t>(in[l])), b = Half(static_cast<uint16_t>(in[l] >> 16));
    const bool nan = l % 2 == 1;
    const uint32_t expected = (!nan && a < b ? 1u : 0u) | (nan || a < b ? 2u : 0u) | (nan ? 0u : 4u) | (nan ? 8u : 0u);
    EXPECT_EQ(out[l], expected) << "lane " << l;
  }
}

TEST(PtxHalf, ConversionsRoundAndSaturate) {
  // in: f32 bits. Low half of the result: cvt.rn.f16.f32; high half: cvt.rzi.s32.f16 of it, as
  // 16 bits; and cvt.f64.f16 -> cvt.rn.f32.f64 must give the half's exact value back.
  std::vector<uint32_t> in;
  const float values[] = {1.0f + 0x1p-11f, 1.0f + 3 * 0x1p-11f, 65519.0f, 65520.0f, -70000.0f, 0x1p-25f,
                          0x1.8p-25f, -2.5f, 1e-7f, std::numeric_limits<float>::quiet_NaN()};
  for (int l = 0; l < 32; ++l) in.push_back(std::bit_cast<uint32_t>(values[l % 10] * (l < 10 ? 1.0f : -1.0f)));
  const std::vector<uint32_t> out = RunKernel(R"(
  mov.b32 %f1, %r1;
  cvt.rn.f16.f32 %h1, %f1;
  cvt.rzi.s32.f16 %r3, %h1;
  cvt.f64.f16 %fd1, %h1;
  cvt.rn.f32.f64 %f2, %fd1;
  cvt.f32.f16 %f3, %h1;
  setp.eq.f32 %p1, %f2, %f3;
  setp.nan.f32 %p2, %f2, %f3;
  or.pred %p1, %p1, %p2;
  @!%p1 mov.u32 %r3, 0x7777;
  cvt.u32.u16 %r2, %h1;
  shl.b32 %r3, %r3, 16;
  or.b32 %r2, %r2, %r3;)", in);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) {
    const float x = std::bit_cast<float>(in[l]);
    const _Float16 h = static_cast<_Float16>(x);
    int32_t i = 0;
    const double d = double(h);
    if (!std::isnan(d)) i = d >= 2147483647.0 ? INT32_MAX : d <= -2147483648.0 ? INT32_MIN : static_cast<int32_t>(std::trunc(d));
    const uint32_t expected = uint32_t{Bits(h)} | static_cast<uint32_t>(i) << 16;
    EXPECT_EQ(out[l], expected) << "lane " << l << " x " << x;
  }
}

TEST(PtxHalf, IntegersBeyondTheRangeBecomeInfinity) {
  std::vector<uint32_t> in;
  for (int l = 0; l < 32; ++l) in.push_back(static_cast<uint32_t>((l - 16) * 4099));
  const std::vector<uint32_t> out = RunKernel("  cvt.rn.f16.s32 %h1, %r1;\n  cvt.u32.u16 %r2, %h1;", in);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) {
    EXPECT_EQ(out[l], Bits(static_cast<_Float16>(static_cast<double>((l - 16) * 4099)))) << "lane " << l;
  }
  EXPECT_EQ(out[0], 0xfc00u);  // -65584 -> -infinity
}

TEST(PtxHalf, UnmodelledModifiersAreRefusedByName) {
  std::string error;
  RunKernel("  add.ftz.f16 %h1, %h2, %h3;", {}, &error);
  EXPECT_NE(error.find("add.ftz.f16"), std::string::npos) << error;
  RunKernel("  cvt.rz.f16.f32 %h1, %f1;", {}, &error);
  EXPECT_NE(error.find("cvt.rz.f16.f32"), std::string::npos) << error;
}

TEST(PtxAtomics, FloatAddAccumulatesEveryLane) {
  // Every lane adds (lane + 0.5) to in[0] as f32 (getting the old value) and to in[2..3] as f64:
  // the sums are exact, 512, and the old values are 32 distinct partial sums.
  std::vector<uint32_t> memory(32, 0);
  const std::vector<uint32_t> out = RunWith(R"(
  cvt.rn.f32.u32 %f1, %r7;
  add.f32 %f1, %f1, 0f3F000000;
  atom.global.add.f32 %f2, [%rd4], %f1;
  cvt.f64.f32 %fd1, %f1;
  red.global.add.f64 [%rd4+8], %fd1;
  mov.b32 %r2, %f2;)", memory);
  ASSERT_EQ(out.size(), 32u);
  EXPECT_EQ(std::bit_cast<float>(memory[0]), 512.0f);
  double f64_sum = 0;
  std::memcpy(&f64_sum, &memory[2], 8);
  EXPECT_EQ(f64_sum, 512.0);
  std::vector<float> old;
  for (uint32_t bits : out) old.push_back(std::bit_cast<float>(bits));
  std::sort(old.begin(), old.end());
  EXPECT_EQ(std::adjacent_find(old.begin(), old.end()), old.end()) << "two lanes saw the same old value";
  EXPECT_EQ(old.front(), 0.0f);
}

TEST(PtxAddresses, NullGlobalPointersReadZeroAndDropStores) {
  // Address 0 (and 0 + offset) belongs to no buffer: a device address no allocation holds.
  std::vector<uint32_t> memory(32, 7);
  const std::vector<uint32_t> out = RunWith(R"(
  mov.u64 %rd6, 0;
  ld.global.u32 %r2, [%rd6+64];
  st.global.u32 [%rd6], %r7;
  atom.global.add.u32 %r3, [%rd6], 1;
  add.u32 %r2, %r2, %r3;)", memory);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) EXPECT_EQ(out[l], 0u) << "lane " << l;
  for (uint32_t word : memory) EXPECT_EQ(word, 7u);
}

}  // namespace
}  // namespace vksim::ptx_exec
