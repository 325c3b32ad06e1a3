// The short soak: 10 min of the T1 voyage through the same code as `holdwatch bench soak`: flat
// resident memory, no drift of the bookkeeping, warnings still right at the end.
#include "cli/soak.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/sanitizer.hpp"

namespace holdwatch::cli {
namespace {

constexpr long kRssToleranceKb = test_support::rssBoundKb(4096);  // none under ASan

TEST(Soak, TenMinutesOfT1KeepMemoryFlatAndTheBookkeepingExact) {
  const scene::Scene s = scene::load_scene(std::string(HOLDWATCH_SOURCE_DIR) +
                                           "/launch_configs/scenes/t1_small_voyage.yaml");
  const SoakResult r = run_soak(s, 600.0, 60.0, kRssToleranceKb, false);
  for (const SoakCheck& c : r.checks) EXPECT_TRUE(c.ok) << c.name << ": " << c.detail;
  EXPECT_TRUE(r.all_ok());
  ASSERT_GE(r.samples.size(), 11u);
  // Samples every minute: the predictor keeps up with the simulator at every one of them.
  for (const SoakSample& x : r.samples) {
    EXPECT_EQ(x.imu_received, x.imu_published) << x.sim_time;
    EXPECT_EQ(x.pressure_received, x.pressure_published) << x.sim_time;
    EXPECT_LT(x.buffered, 200u) << x.sim_time;  // 1 s hold-back of 100 Hz IMU + 2 x 2 Hz pressure
  }
  // The sensor-1 dropout (5 s to 40 s) raised the lost-sensor caution, which has long cleared.
  for (const std::string& w : r.active_warnings)
    EXPECT_EQ(w.find("SENSOR LOST"), std::string::npos) << w;
  EXPECT_LE(r.rss_growth_kb, kRssToleranceKb);
}

}  // namespace
}  // namespace holdwatch::cli
