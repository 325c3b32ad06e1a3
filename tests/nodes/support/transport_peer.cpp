// The other end of the pub/sub tests: a separate process on the chosen transport that
// follows peer_protocol.hpp. Exit codes: 0 ok, 2 bad arguments, 3 no start, 4 no subscriber,
// 5 no finish, 6 exception.
//   transport_peer --transport ros|lcm|dds --prefix /tNNN --mode all|imu [--count N]
//                  [--ros-master URI] [--lcm-url URL] [--dds-domain N] [--dds-profile FILE]
//                  [--dds-udp-only]
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include "nodes/transport/transport_factory.hpp"
#include "peer_protocol.hpp"
#include "sample_messages.hpp"

using namespace holdwatch;
using namespace holdwatch::test_support;
using namespace std::chrono_literals;

namespace {
template <class T>
bool waitSub(tr::Transport& t, const tr::Topic<T>& topic) {
  t.advertise(topic);
  if (t.waitForSubscribers(topic.name, 1, 10s)) return true;
  std::fprintf(stderr, "peer: no subscriber on %s\n", topic.name.c_str());
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  std::string transport, prefix, mode = "all";
  int count = 1000;
  tr::TransportOptions options;
  options.ros.node_name = "holdwatch_transport_peer";
  options.dds.participant_name = "holdwatch_transport_peer";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--transport")
      transport = next();
    else if (a == "--prefix")
      prefix = next();
    else if (a == "--mode")
      mode = next();
    else if (a == "--count")
      count = std::stoi(next());
    else if (a == "--ros-master")
      options.ros.master_uri = next();
    else if (a == "--lcm-url")
      options.lcm.url = next();
    else if (a == "--dds-domain")
      options.dds.domain_id = std::stoi(next());
    else if (a == "--dds-profile")
      options.dds.profile_file = next();
    else if (a == "--dds-security")
      options.dds.security.directory = next();
    else if (a == "--dds-identity")
      options.dds.security.identity = next();
    else if (a == "--dds-udp-only")
      options.dds.shared_memory = false;
    else {
      std::fprintf(stderr, "peer: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (transport.empty() || prefix.empty()) return 2;
  try {
    auto t = tr::makeTransport(transport, options);
    const PeerTopics topics(prefix);
    bool started = false, finished = false;
    t->subscribe(topics.start, [&](const pm::Clock&) { started = true; });
    t->subscribe(topics.finish, [&](const pm::Clock&) { finished = true; });
    t->advertise(topics.hello);

    const auto start_deadline = std::chrono::steady_clock::now() + 20s;
    while (!started) {
      if (std::chrono::steady_clock::now() > start_deadline) return 3;
      t->publish(topics.hello, pm::Clock{0});
      t->spinFor(50ms);
    }

    if (mode == "imu") {
      if (!waitSub(*t, topics.imu_reliable)) return 4;
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < count; ++k) t->publish(topics.imu_reliable, sample<pm::Imu>(k));
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("peer: published %d IMU messages in %.4f s (%.0f msg/s)\n", count, dt,
                  count / dt);
    } else {
      const bool ok = waitSub(*t, topics.imu) && waitSub(*t, topics.pressure) &&
                      waitSub(*t, topics.diagnostics) && waitSub(*t, topics.clock) &&
                      waitSub(*t, topics.cargo_state) && waitSub(*t, topics.forecast) &&
                      waitSub(*t, topics.warning) && waitSub(*t, topics.ack) &&
                      waitSub(*t, topics.truth);
      if (!ok) return 4;
      const int i = kAllTypesSampleIndex;
      t->publish(topics.diagnostics, sample<pm::DiagnosticArray>(i));
      t->publish(topics.clock, sample<pm::Clock>(i));
      t->publish(topics.cargo_state, sample<pm::CargoState>(i));
      t->publish(topics.forecast, sample<pm::CargoForecast>(i));
      t->publish(topics.warning, sample<pm::StabilityWarning>(i));
      t->publish(topics.ack, sample<pm::StabilityAck>(i));
      t->publish(topics.truth, sample<pm::Truth>(i));
      for (int k = 0; k < kSensorRepeats; ++k) {
        t->publish(topics.imu, sample<pm::Imu>(i));
        t->publish(topics.pressure, sample<pm::FluidPressure>(i));
        std::this_thread::sleep_for(5ms);
      }
    }
    std::fflush(stdout);

    const auto finish_deadline = std::chrono::steady_clock::now() + 20s;
    while (!finished) {
      if (std::chrono::steady_clock::now() > finish_deadline) return 5;
      t->spinFor(50ms);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peer: %s\n", e.what());
    return 6;
  }
}
