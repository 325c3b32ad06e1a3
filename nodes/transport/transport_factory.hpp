// Selects a transport by name: "inprocess", "ros", "lcm" or "dds".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nodes/transport/transport.hpp"
#include "nodes/transport/transport_options.hpp"

namespace holdwatch::nodes::transport {

// Throws std::invalid_argument for an unknown name or one this build left out, and whatever the
// transport's constructor throws (e.g. no ROS master, LCM URL refused).
std::unique_ptr<Transport> makeTransport(const std::string& name,
                                         const TransportOptions& options = {});

// The names makeTransport() accepts in this build, "inprocess" first.
std::vector<std::string> availableTransports();

}  // namespace holdwatch::nodes::transport
