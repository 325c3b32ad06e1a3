// Options of every transport, kept free of middleware headers so that callers (node mains, the
// CLI, the factory) do not need them. Every default keeps traffic on 127.0.0.1.
#pragma once

#include <chrono>
#include <memory>
#include <string>

namespace holdwatch::nodes::transport {

class InProcessBus;

struct RosOptions {
  std::string node_name = "holdwatch";  // ROS node name (one ROS node per process)
  // Master to use; empty: $ROS_MASTER_URI, else http://127.0.0.1:11311. The node always
  // advertises itself as 127.0.0.1 (__ip), so TCPROS traffic stays on loopback.
  std::string master_uri;
  std::chrono::milliseconds master_timeout{5000};  // refuse to start if no master by then
};

struct LcmOptions {
  // tcpq://127.0.0.1:<port> (the LCM TCP hub), memq:// (one process) or file://<abs path>?...
  // (logs). Anything else, the multicast default included, is refused.
  std::string url = "tcpq://127.0.0.1:7700";
};

// DDS Security (OMG DDS Security 1.1 with Fast DDS's builtin plugins): the directory that
// scripts/make_dds_security.sh fills (ca.cert.pem, governance.p7s, permissions.p7s and
// <identity>.cert.pem / .key.pem); empty: security off. `identity` picks the certificate and key
// (empty: the participant's name).
struct DdsSecurityOptions {
  std::string directory;
  std::string identity;
};

struct DdsOptions {
  int domain_id = 0;
  // true: shared memory + UDPv4 on 127.0.0.1 (data between processes of this host uses SHM);
  // false: UDPv4 unicast on 127.0.0.1 only. Discovery is always unicast to 127.0.0.1.
  bool shared_memory = true;
  // When set, this Fast DDS XML file (e.g. launch_configs/dds/holdwatch_loopback.xml) is loaded
  // and the participant is created from its default profile instead of the built-in QoS.
  std::string profile_file;
  std::string participant_name = "holdwatch";
  DdsSecurityOptions security;
};

struct TransportOptions {
  std::shared_ptr<InProcessBus> bus;  // inprocess: join this bus (null: a private one)
  RosOptions ros;
  LcmOptions lcm;
  DdsOptions dds;
};

}  // namespace holdwatch::nodes::transport
