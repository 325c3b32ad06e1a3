// Fast DDS transport restricted to this host: builtin transports off; shared memory and/or UDPv4
// with interfaceWhiteList 127.0.0.1; discovery by unicast to 127.0.0.1 (metatraffic unicast
// locator and initial peer), no multicast locator anywhere. The same participant settings exist
// as an XML profile, launch_configs/dds/holdwatch_loopback.xml (DdsOptions::profile_file).
//
// QoS per topic (Qos in transport.hpp), set in code for writers and readers:
//  kReliable:   RELIABLE, KEEP_ALL bounded at 10000 samples, asynchronous publish (large
//               forecasts fragment); write() blocks at most 100 ms when full. VOLATILE, except
//               the sensor types (Imu, FluidPressure) under kReliable: TRANSIENT_LOCAL, so a
//               reader matched after the first samples still gets them (both ends must agree).
//               Heartbeat period 100 ms; the destructor waits up to 2 s for every writer's
//               samples to be acknowledged.
//  kSensorData: BEST_EFFORT, KEEP_LAST 10, VOLATILE.
// Peers: participant lease 3 s (announced every 1 s), so a killed peer is dropped within
// seconds; every lost and regained match is counted in health() (a DDS peer is no server:
// connected stays true).
// Samples are taken and converted in Fast DDS's listener thread and queued; callbacks run only
// inside spinOnce()/spinFor() on the caller's thread, in arrival order.
#pragma once

#include <memory>

#include "nodes/transport/transport.hpp"
#include "nodes/transport/transport_options.hpp"

namespace holdwatch::nodes::transport {

class DdsTransport final : public Transport {
 public:
  explicit DdsTransport(const DdsOptions& options = {});
  ~DdsTransport() override;

  std::string name() const override { return "dds"; }
  std::size_t spinOnce() override;
  std::size_t spinFor(std::chrono::nanoseconds timeout) override;
  bool waitForSubscribers(const std::string& topic, std::size_t count,
                          std::chrono::nanoseconds timeout) override;
  bool waitForPublishers(const std::string& topic, std::size_t count,
                         std::chrono::nanoseconds timeout) override;
  TransportStats stats() const override;
  TransportHealth health() const override;

 private:
  HOLDWATCH_TRANSPORT_DECLARE_OVERRIDES()
  template <class M>
  void advertiseT(const std::string& topic, Qos qos);
  template <class M>
  void publishT(const std::string& topic, Qos qos, const M& m);
  template <class M>
  void subscribeT(const std::string& topic, Qos qos, Callback<M> cb);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace holdwatch::nodes::transport
