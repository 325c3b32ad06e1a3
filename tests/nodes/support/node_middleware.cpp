#include "node_middleware.hpp"

#include <unistd.h>

#include "nodes/transport/transport_factory.hpp"

namespace holdwatch::test_support {

namespace tr = nodes::transport;

NodeMiddleware::NodeMiddleware(const std::string& transport, const std::string& observer_name) {
  tr::TransportOptions o;
  if (transport == "ros") {
    core = std::make_unique<RosCore>();
    core->exportToThisProcess();
    o.ros.node_name = observer_name;
    o.ros.master_uri = core->masterUri();
    args = {"--transport", "ros", "--ros-master", core->masterUri()};
    env = core->env();
  } else if (transport == "lcm") {
    hub = std::make_unique<LcmHub>();
    o.lcm.url = hub->url();
    args = {"--transport", "lcm", "--lcm-url", hub->url()};
  } else {
    o.dds.domain_id = 100 + static_cast<int>(getpid() % 100);
    o.dds.participant_name = observer_name;
    args = {"--transport", "dds", "--dds-domain", std::to_string(o.dds.domain_id)};
  }
  observer = tr::makeTransport(transport, o);
}

std::string diagnosticValue(const nodes::msg::DiagnosticArray& d, const std::string& key) {
  for (const nodes::msg::KeyValue& kv : d.status.at(0).values) {
    if (kv.key == key) return kv.value;
  }
  return "";
}

}  // namespace holdwatch::test_support
