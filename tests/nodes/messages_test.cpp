#include "nodes/messages.hpp"

#include <gtest/gtest.h>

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

TEST(Messages, SamplesDifferBetweenIndices) {
  EXPECT_NE(sample<msg::Imu>(1), sample<msg::Imu>(2));
  EXPECT_NE(sample<msg::Truth>(1), sample<msg::Truth>(2));
}
