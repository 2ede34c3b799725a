// CI gate of the accuracy suite: every operation, fewer random samples than
// `vksim-accuracy`, fails when any result leaves vksim's claimed bound or the spec's.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/accuracy/accuracy_suite.h"

namespace vksim::accuracy {
namespace {

TEST(Accuracy, EveryOperationWithinItsBounds) {
  SuiteOptions options;
  options.shader_dir = VKSIM_ACCURACY_SHADER_DIR;
  options.random_samples = 2048;
  const std::vector<Row> rows = RunSuite(options);
  ASSERT_GT(rows.size(), 150u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.operation + " " + row.type);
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
