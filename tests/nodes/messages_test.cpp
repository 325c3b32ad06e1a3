#include "nodes/messages.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sample_messages.hpp"

namespace msg = holdwatch::nodes::msg;
using holdwatch::test_support::sample;

TEST(Messages, StampsAreExactNanosecondsAndConvertToSeconds) {
  EXPECT_DOUBLE_EQ(msg::toSeconds(1500000000), 1.5);
  EXPECT_EQ(msg::fromSeconds(1.5), 1500000000);
  EXPECT_EQ(msg::fromSeconds(0.1), 100000000);  // rounds, does not truncate 0.1*1e9
  EXPECT_EQ(msg::fromSeconds(msg::toSeconds(123456789)), 123456789);
}

TEST(Messages, EqualityComparesEveryField) {
  const auto a = sample<msg::CargoForecast>(2);
  auto b = a;
  EXPECT_EQ(a, b);
  b.heel_angle_rad_p90.back() += 1e-9;
  EXPECT_NE(a, b);
  auto w = sample<msg::StabilityWarning>(1);
  auto w2 = w;
  w2.header.frame_id += "x";
  EXPECT_NE(w, w2);
}

TEST(Messages, CargoStateEqualitySeesTheEnsembleFields) {
  const auto a = sample<msg::CargoState>(3);
  // Every ensemble field is distinct and non-trivial in the sample, so that a converter that
  // swaps or drops one fails the round trips.
  const std::vector<double> values = {a.liquefied_fraction_p10, a.liquefied_fraction_p50,
                                      a.liquefied_fraction_p90, a.cargo_moment_nm_p10,
                                      a.cargo_moment_nm_p50,    a.cargo_moment_nm_p90,
                                      a.saturation_spread,      a.liquefied_fraction,
                                      a.cargo_moment_nm,        a.mean_saturation};
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_NE(values[i], 0) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(values[i], values[j]) << i << " " << j;
  }
  EXPECT_GT(a.ensemble_members, 1);
  const std::vector<void (*)(msg::CargoState&)> changes = {
      [](msg::CargoState& m) { m.liquefied_fraction_p10 += 1e-9; },
      [](msg::CargoState& m) { m.liquefied_fraction_p50 += 1e-9; },
      [](msg::CargoState& m) { m.liquefied_fraction_p90 += 1e-9; },
      [](msg::CargoState& m) { m.cargo_moment_nm_p10 += 1e-3; },
      [](msg::CargoState& m) { m.cargo_moment_nm_p50 += 1e-3; },
      [](msg::CargoState& m) { m.cargo_moment_nm_p90 += 1e-3; },
      [](msg::CargoState& m) { m.saturation_spread += 1e-9; },
      [](msg::CargoState& m) { m.ensemble_members += 1; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    auto b = a;
    EXPECT_EQ(a, b);
    changes[i](b);
    EXPECT_NE(a, b) << "change " << i;
  }
}

TEST(Messages, SamplesDifferBetweenIndices) {
  EXPECT_NE(sample<msg::Imu>(1), sample<msg::Imu>(2));
  EXPECT_NE(sample<msg::Truth>(1), sample<msg::Truth>(2));
}
