// Topics and steps shared by a pub/sub test and its peer process (transport_peer).
//
//  test: subscribes to the data topics and <prefix>/peer/hello, starts the peer
//  peer: advertises everything, publishes hello every 50 ms until it receives start
//  test: answers every hello with <prefix>/peer/start
//  peer: waits until each data topic has a matched subscriber (ROS, DDS), then publishes
//        mode "all": one sample<T>(3) per message type; sensor-data types 20 times (best effort)
//        mode "imu": sample<Imu>(i), i = 0..count-1, on <prefix>/imu_reliable with Qos::kReliable
//  test: checks what arrived, then publishes <prefix>/peer/finish until the peer exits 0
#pragma once

#include <string>

#include "nodes/transport/transport.hpp"

namespace holdwatch::test_support {

namespace tr = holdwatch::nodes::transport;
namespace pm = holdwatch::nodes::msg;

constexpr int kAllTypesSampleIndex = 3;
constexpr int kSensorRepeats = 20;

struct PeerTopics {
  explicit PeerTopics(const std::string& p)
      : prefix(p),
        hello{p + "/peer/hello"},
        start{p + "/peer/start"},
        finish{p + "/peer/finish"},
        imu{p + "/imu"},
        pressure{p + "/hold/1/pore_pressure/2"},
        diagnostics{p + "/diagnostics"},
        clock{p + "/clock"},
        cargo_state{p + "/cargo/1/state"},
        forecast{p + "/cargo/forecast"},
        warning{p + "/stability/warning"},
        ack{p + "/stability/ack"},
        truth{p + "/truth/state"},
        imu_reliable{p + "/imu_reliable", tr::Qos::kReliable} {}
  std::string prefix;
  tr::Topic<pm::Clock> hello, start, finish;
  tr::Topic<pm::Imu> imu;
  tr::Topic<pm::FluidPressure> pressure;
  tr::Topic<pm::DiagnosticArray> diagnostics;
  tr::Topic<pm::Clock> clock;
  tr::Topic<pm::CargoState> cargo_state;
  tr::Topic<pm::CargoForecast> forecast;
  tr::Topic<pm::StabilityWarning> warning;
  tr::Topic<pm::StabilityAck> ack;
  tr::Topic<pm::Truth> truth;
  tr::Topic<pm::Imu> imu_reliable;
};

}  // namespace holdwatch::test_support
