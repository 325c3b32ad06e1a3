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
    const auto wire = through(Conv::toMessage(s));
    const T back = Conv::fromMessage(wire);
    EXPECT_TRUE(back == s) << typeid(T).name() << " sample " << i << " changed in a round trip";
  }
}

template <class Conv, class Through>
void expectAllRoundTrips(Through through) {
#define HOLDWATCH_ROUNDTRIP(T) expectRoundTrip<Conv, holdwatch::nodes::msg::T>(through);
  HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_ROUNDTRIP)
#undef HOLDWATCH_ROUNDTRIP
}

struct Identity {
  template <class W>
  W operator()(const W& w) const {
    return w;
  }
};

}  // namespace holdwatch::test_support
