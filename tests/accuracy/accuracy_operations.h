// The accuracy suite's table of operations: for each operation and float width, the shader row
// that runs it, how to draw its inputs, its MPFR reference, and its two bounds (the Vulkan
// spec's and vksim's precise-mode claim). accuracy_suite.cpp runs the rows.
#pragma once

#include <functional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "tests/accuracy/accuracy_reference.h"

namespace vksim::accuracy {

using Inputs = std::span<const double>;

// One compared output component of one invocation, as the bound predicates see it.
struct Sample {
  Inputs in;
  int component = 0;
  double got = 0;
  double exact = 0;  // the exact value rounded to double
  double ulps = 0;   // error in ULP of the exact value, or of the reference's scale
  double abs_error = 0;
};
using Predicate = std::function<bool(const Sample&)>;

// A bound: `holds` says whether a sample is within it; `covers` (null: all samples) says
// whether the bound speaks about that sample at all (the spec leaves NaN inputs, denormals and
// some domains undefined).
struct Bound {
  std::string text;
  Predicate holds;
  Predicate covers;
  std::string known_issue;  // a reported interpreter bug (tests/accuracy/FINDINGS.md) that the
                            // CI test tolerates until it is fixed
};

// The exact results of one invocation. scale[k] > 0 measures component k in ULP of that
// magnitude instead of the exact value's.
struct Exact {
  Real value[16];
  double scale[16] = {};
  int count = 1;
};

enum class Family { kUnary, kBinary, kTernary, kGeometry };

struct FloatOperation {
  std::string name;
  Family family = Family::kUnary;
  uint32_t index = 0;  // row number in the family's .def file
  const FloatFormat* format = &kSingle;
  int arity = 1;  // inputs per invocation (geometry: 24)
  std::vector<double> specials;  // special values; binary/ternary rows take their cross product
  std::function<void(std::mt19937_64&, std::span<double>)> random;  // one invocation's inputs
  std::function<void(Inputs, Exact&)> reference;
  Bound spec, claim;
  std::string unit = "ULP";
  bool exhaustive = false;  // fp16 unary: all 65536 inputs instead of specials + random
};

std::vector<FloatOperation> FloatOperations();

std::vector<double> SpecialValues(const FloatFormat& format);
double NextUp(const FloatFormat& format, double x);    // next value of the format toward +inf
double NextDown(const FloatFormat& format, double x);  // toward -inf

// Name of the shader (without .spv) that runs a family at a width.
std::string ShaderName(Family family, const FloatFormat& format);

}  // namespace vksim::accuracy
