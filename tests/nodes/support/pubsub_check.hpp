// Test side of peer_protocol.hpp: runs transport_peer in a separate process and checks what
// crosses the real middleware. Each returns a gtest AssertionResult with the peer's log on
// failure; the peer is always stopped (by PID) before returning.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "nodes/transport/transport.hpp"

namespace holdwatch::test_support {

struct PeerLaunch {
  std::vector<std::string> transport_args;  // e.g. {"--transport", "lcm", "--lcm-url", url}
  std::map<std::string, std::string> env;   // e.g. RosCore::env()
  std::string log_dir;                      // where the peer's log goes
};

// A topic prefix unique to this process and call ("/t<pid>_<n>").
std::string uniquePrefix();

// Every message type crosses from the peer to `t` with its content intact.
::testing::AssertionResult allTypesCross(holdwatch::nodes::transport::Transport& t,
                                         const PeerLaunch& launch);

// `count` IMU messages on a reliable topic, published back to back by the peer: none lost,
// order kept. `seconds` receives the time from the first to the last arrival.
::testing::AssertionResult reliableImuStream(holdwatch::nodes::transport::Transport& t,
                                             const PeerLaunch& launch, int count, double* seconds);

}  // namespace holdwatch::test_support
