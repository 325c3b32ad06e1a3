#include "nodes/transport/transport_factory.hpp"

#include <stdexcept>

#include "nodes/transport/inprocess_transport.hpp"
#if HOLDWATCH_HAVE_ROS
#include "nodes/transport/ros_transport.hpp"
#endif
#if HOLDWATCH_HAVE_LCM
#include "nodes/transport/lcm_transport.hpp"
#endif
#if HOLDWATCH_HAVE_DDS
#include "nodes/transport/dds_transport.hpp"
#endif

namespace holdwatch::nodes::transport {

std::vector<std::string> availableTransports() {
  std::vector<std::string> names{"inprocess"};
#if HOLDWATCH_HAVE_ROS
  names.emplace_back("ros");
#endif
#if HOLDWATCH_HAVE_LCM
  names.emplace_back("lcm");
#endif
#if HOLDWATCH_HAVE_DDS
  names.emplace_back("dds");
#endif
  return names;
}

std::unique_ptr<Transport> makeTransport(const std::string& name, const TransportOptions& options) {
  if (name == "inprocess") return std::make_unique<InProcessTransport>(options.bus);
#if HOLDWATCH_HAVE_ROS
  if (name == "ros") return std::make_unique<RosTransport>(options.ros);
#endif
#if HOLDWATCH_HAVE_LCM
  if (name == "lcm") return std::make_unique<LcmTransport>(options.lcm);
#endif
#if HOLDWATCH_HAVE_DDS
  if (name == "dds") return std::make_unique<DdsTransport>(options.dds);
#endif
  std::string known;
  for (const auto& n : availableTransports()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown transport '" + name + "' (this build has: " + known + ")");
}

}  // namespace holdwatch::nodes::transport
