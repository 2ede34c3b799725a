// Tests of simt/op_table.h read the way the tracer and the cross-checker will read it: every
// row expanded from the one table. Rows marked commutative must be (on sample operands of
// their domain), no elementwise row may have side effects or need converged lanes (the Apply*
// helpers compute inactive lanes too), and the table holds each operation once.
#include "simt/op_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace vksim::simt::ops {
namespace {

template <Domain kDomain>
auto Samples() {
  if constexpr (kDomain == Domain::kUint) return std::vector<uint32_t>{0u, 1u, 7u, 0x80000000u, 0xffffffffu};
  else if constexpr (kDomain == Domain::kSint) return std::vector<int32_t>{0, 1, -1, -7, INT32_MIN, INT32_MAX};
  else if constexpr (kDomain == Domain::kFloat) return std::vector<float>{0.0f, -0.0f, 1.5f, -3.25f, 1e30f};
  else return std::vector<uint8_t>{0, 1};
}

template <typename Op>
void CheckRow(const char* name, std::set<std::string>& names) {
  EXPECT_TRUE(names.insert(name).second) << name << " appears twice";
  EXPECT_FALSE(Op::kProperties.side_effects) << name;
  EXPECT_FALSE(Op::kProperties.needs_converged_lanes) << name;
  if constexpr (Op::kArity == 2) {
    if (!Op::kProperties.commutative) return;
    const auto samples = Samples<Op::kDomain>();
    for (auto a : samples) {
      for (auto b : samples) {
        const auto ab = Op::Eval(a, b), ba = Op::Eval(b, a);
        EXPECT_EQ(std::memcmp(&ab, &ba, sizeof(ab)), 0) << name << " is marked commutative";
      }
    }
  } else {
    EXPECT_FALSE(Op::kProperties.commutative) << name << ": a unary operation marked commutative";
  }
}

TEST(OpTable, PropertiesHoldForEveryRow) {
  std::set<std::string> names;
  int commutative = 0;
#define VKSIM_CHECK_ROW(name, domain, arity, is_bool, properties, expr) \
  CheckRow<name>(#name, names);                                        \
  commutative += name::kProperties.commutative ? 1 : 0;
  VKSIM_ELEMENTWISE_OPS(VKSIM_CHECK_ROW)
#undef VKSIM_CHECK_ROW
  EXPECT_EQ(commutative, 17);  // IAdd, IMul, the bitwise three, FAdd, FMul, the equalities, and/or
}

TEST(OpTable, RowsEvaluateTheirScalarSemantics) {
  EXPECT_EQ(UDiv::Eval<uint32_t>(7u, 0u), 0xffffffffu);      // simt/scalar_semantics.h
  EXPECT_EQ(IMul::Eval<uint16_t>(0xffff, 0xffff), 1u);       // wrapping, no signed overflow
  EXPECT_EQ(FMod::Eval<float>(-7.0f, 3.0f), 2.0f);
  EXPECT_EQ(BitReverse::Eval<uint8_t>(1, 1), 0x80u);
  EXPECT_EQ(FUnordNotEqual::Eval<float>(std::nanf(""), 1.0f), 1u);
  EXPECT_EQ(FOrdNotEqual::Eval<float>(std::nanf(""), 1.0f), 0u);
}

}  // namespace
}  // namespace vksim::simt::ops
