// The accuracy suite (issue 6, item 1): every float operation of core SPIR-V and GLSL.std.450
// that GLSL can express, in fp16, fp32 and fp64, run through vksim's SPIR-V executor on special
// values plus random inputs over each operation's domain, and compared with an MPFR reference.
// Each operation has two bounds: the Vulkan specification's (appendix "Precision and Operation
// of SPIR-V Instructions"; "inherited" rows use a bound derived from the spec's formula, marked
// "derived") and vksim's own, tighter claim for its precise mode (correctly rounded basic
// operations and conversions, <= 1 ULP transcendentals).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "simt/machine_config.h"

namespace vksim::accuracy {

struct SuiteOptions {
  std::string shader_dir;       // where the accuracy shaders' .spv files are
  uint64_t random_samples = 4096;  // random inputs per operation, on top of the special values
  bool exhaustive_fp16 = true;  // all 65536 inputs of fp16 unary operations and conversions
  uint32_t threads = 2;         // executor worker threads and reference threads
  uint32_t warp_width = 32;
  uint64_t seed = 0x5eed;
  std::string only;             // run only operations whose name contains this ("" = all)
  // Every row runs once per mode. The precise mode is checked against the spec bound and
  // vksim's claim, the fast mode against the spec bound only (fast promises no more).
  std::vector<simt::Precision> modes = {simt::Precision::kPrecise};
  // Ternary rows take the cross product of every stride-th special value (1: all of them,
  // ~10^6 triples; the hardware run thins it to keep its files small).
  uint32_t ternary_special_stride = 1;
  // Hardware comparison (run_on_nvidia.sh). dump_dir: write every dispatch's shader, push
  // constants and input buffers there instead of running it (rows come back with error
  // "dumped"). replay_dir: take every dispatch's output buffers from the results a Vulkan
  // device wrote for such a dump; rows are labelled replay_label and checked against the spec
  // bound only. Both need the same options (samples, seed, only) as the dump.
  std::string dump_dir;
  std::string replay_dir;
  std::string replay_label = "device";
};

struct Row {
  std::string operation;
  std::string type;  // fp16, fp32, fp64 (conversions: "fp32->fp16" ...)
  std::string mode = "precise";
  uint64_t samples = 0;
  double max_error = 0;     // in `unit`
  double mean_error = 0;    // over samples with a finite error
  std::string unit;         // "ULP", "ULP of sum|terms|", "integer steps"...
  std::string worst_input;  // inputs of the largest error
  std::string spec_bound;
  uint64_t spec_checked = 0, spec_violations = 0;
  std::string claim_bound;
  uint64_t claim_violations = 0;
  std::string known_issue;  // claim violations are a reported bug (FINDINGS.md)
  std::string first_violation;       // inputs, expected and got of the first claim violation
  std::string first_spec_violation;  // the same for the spec bound
  uint64_t signed_zero_mismatches = 0;
  std::string error;  // the shader did not build or run

  bool WithinSpec() const { return error.empty() && spec_violations == 0; }
  bool WithinClaim() const { return error.empty() && claim_violations == 0; }
};

std::vector<Row> RunSuite(const SuiteOptions& options);

// Exhaustive fp32 sweep of one unary operation (all 2^32 inputs, or every stride-th).
Row RunExhaustiveFp32(const SuiteOptions& options, const std::string& operation, uint64_t stride);
std::vector<std::string> ExhaustiveFp32Operations();

std::string MarkdownTable(const std::vector<Row>& rows);

const char* ModeName(simt::Precision precision);

}  // namespace vksim::accuracy
