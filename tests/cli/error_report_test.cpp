// The error-against-run-time report: a short ladder runs end to end; the Pareto marking keeps
// exactly the levels no other level beats on both axes.
#include "cli/error_report.hpp"

#include <gtest/gtest.h>

namespace holdwatch::cli {
namespace {

TEST(ErrorReport, ParetoFrontKeepsTheUndominatedLevels) {
  std::vector<FidelityResult> r(4);
  r[0].wall_seconds = 10, r[0].combined_error = 0.0;  // reference
  r[1].wall_seconds = 1, r[1].combined_error = 0.5;
  r[2].wall_seconds = 2, r[2].combined_error = 0.6;  // dominated by [1]
  r[3].wall_seconds = 0.1, r[3].combined_error = 2.0;
  mark_pareto(r);
  EXPECT_TRUE(r[0].pareto);
  EXPECT_TRUE(r[1].pareto);
  EXPECT_FALSE(r[2].pareto);
  EXPECT_TRUE(r[3].pareto);
}

TEST(ErrorReport, ShortLadderRunsAndTheReferenceHasNoError) {
  ErrorReportOptions o;
  o.scenes_dir = std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes";
  o.duration = 20;
  o.levels = {{"reference_64", 64, 0.0, 1, 1, false, {}}, {"reduced_16", 16, 0.7, 5, 1, true, {}}};
  const std::vector<FidelityResult> r = error_report(o);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].liquefied_rms_error, 0.0);
  EXPECT_EQ(r[0].combined_error, 0.0);
  EXPECT_TRUE(r[0].pareto);
  EXPECT_GT(r[1].real_time_factor, 0.0);
  EXPECT_GT(r[1].dt, r[0].dt) << "the coarse level takes a longer step";
  EXPECT_EQ(r[1].mean_liquefied.size(), 21u);
  for (double f : r[1].mean_liquefied) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
}

}  // namespace
}  // namespace holdwatch::cli
