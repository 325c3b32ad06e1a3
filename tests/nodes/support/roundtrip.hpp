// Converter round trips for every topic message type: plain -> wire -> plain is exact.
#pragma once

#include <gtest/gtest.h>

#include <typeinfo>

#include "nodes/messages.hpp"
#include "sample_messages.hpp"

namespace holdwatch::test_support {

constexpr int kRoundTripSamples[] = {0, 1, 2, 3, 5, 6};

// `through` maps a wire message to a wire message (identity, or encode + decode bytes).
template <class Conv, class T, class Through>
void expectRoundTrip(Through through) {
  for (int i : kRoundTripSamples) {
    const T s = sample<T>(i);
    const auto wire = through(Conv::to_message(s));
    const T back = Conv::from_message(wire);
    EXPECT_TRUE(back == s) << typeid(T).name() << " sample " << i << " changed in a round trip";
  }
}

template <class Conv, class Through>
void expectAllRoundTrips(Through through) {
#define HOLDWATCH_ROUNDTRIP(T) expectRoundTrip<Conv, holdwatch::nodes::msg::T>(through);
  HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_ROUNDTRIP)
#undef HOLDWATCH_ROUNDTRIP
}

// The ensemble fields of a CargoState on a wire type that holds them as members (ROS, LCM): each
// lands in the field its name says (a round trip alone would not see two swapped both ways).
template <class Wire>
void expect_ensemble_fields_on_wire(const Wire& w, const holdwatch::nodes::msg::CargoState& s) {
  EXPECT_EQ(w.liquefied_fraction_p10, s.liquefied_fraction_p10);
  EXPECT_EQ(w.liquefied_fraction_p50, s.liquefied_fraction_p50);
  EXPECT_EQ(w.liquefied_fraction_p90, s.liquefied_fraction_p90);
  EXPECT_EQ(w.cargo_moment_p10, s.cargo_moment_nm_p10);
  EXPECT_EQ(w.cargo_moment_p50, s.cargo_moment_nm_p50);
  EXPECT_EQ(w.cargo_moment_p90, s.cargo_moment_nm_p90);
  EXPECT_EQ(w.saturation_spread, s.saturation_spread);
  EXPECT_EQ(w.ensemble_members, s.ensemble_members);
  EXPECT_EQ(w.cargo_moment, s.cargo_moment_nm);  // the mean is not one of the percentiles
}

struct Identity {
  template <class W>
  W operator()(const W& w) const {
    return w;
  }
};

}  // namespace holdwatch::test_support
