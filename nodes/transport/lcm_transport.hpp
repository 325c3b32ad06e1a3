// LCM transport. Between processes: tcpq://127.0.0.1:<port> to the LCM TCP hub
// (java -cp /usr/share/java/lcm.jar lcm.lcm.TCPService <port>); in one process: memq://. The
// multicast providers (udpm, mpudpm) and the default URL are refused. LCM has no QoS: tcpq and
// memq deliver every message in order (the hub does not buffer for clients that connect late),
// and it cannot tell whether anyone listens, so waitForSubscribers() returns true at once.
// Callbacks run inside spinOnce()/spinFor() (lcm handleTimeout) on the calling thread.
// tcpq: TCP_NODELAY on the hub connection (latency); a lost hub is retried every 500 ms, with
// the subscriptions made again, publishes meanwhile dropped and counted; health() says so.
#pragma once

#include <memory>

#include "nodes/transport/transport.hpp"
#include "nodes/transport/transport_options.hpp"

namespace holdwatch::nodes::transport {

// Throws std::invalid_argument unless the URL is tcpq://127.0.0.1:<port>, memq:// or file://...
void validateLcmUrl(const std::string& url);

class LcmTransport final : public Transport {
 public:
  explicit LcmTransport(const LcmOptions& options = {});
  ~LcmTransport() override;

  std::string name() const override { return "lcm"; }
  std::size_t spinOnce() override;
  std::size_t spinFor(std::chrono::nanoseconds timeout) override;
  bool waitForSubscribers(const std::string& topic, std::size_t count,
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
