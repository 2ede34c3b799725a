// CI gate of the accuracy suite: every operation in both precision modes, fewer random samples
// than `vksim-accuracy`, fails when any result leaves the spec's bound or, in precise mode,
// vksim's claimed bound (fast-mode rows carry a spec-only claim, so they pass it trivially).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/accuracy/accuracy_suite.h"

namespace vksim::accuracy {
namespace {

TEST(Accuracy, EveryOperationWithinItsBounds) {
  SuiteOptions options;
  options.shader_dir = VKSIM_ACCURACY_SHADER_DIR;
  options.random_samples = 2048;
  options.modes = {simt::Precision::kPrecise, simt::Precision::kFast};
  const std::vector<Row> rows = RunSuite(options);
  ASSERT_GT(rows.size(), 300u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.operation + " " + row.type + " " + row.mode);
    EXPECT_EQ(row.error, "");
    EXPECT_TRUE(row.WithinSpec()) << row.spec_violations << " of " << row.spec_checked << " samples outside "
                                  << row.spec_bound << "; max " << row.max_error << " at " << row.worst_input;
    if (!row.known_issue.empty()) {
      if (!row.WithinClaim()) std::printf("known issue (%s): %s\n", row.known_issue.c_str(), row.first_violation.c_str());
      continue;
    }
    EXPECT_TRUE(row.WithinClaim()) << row.claim_violations << " samples outside " << row.claim_bound << "; first: "
                                   << row.first_violation;
  }
}

}  // namespace
}  // namespace vksim::accuracy
