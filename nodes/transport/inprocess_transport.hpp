// In-process transport: typed publish/subscribe inside one process, no middleware.
//
// An InProcessBus connects any number of InProcessTransport endpoints (one per node). publish()
// copies the message once into a shared immutable buffer and appends one (message,
// subscription) entry to the queue of every endpoint that subscribes to the topic. An
// endpoint's spinOnce() runs the entries that were queued when it was called, in FIFO order:
// publish order first, subscription order second. Messages published by those callbacks wait for
// the next spinOnce(), so one spin does bounded work and a single-threaded run is
// deterministic (same order every time). publish() and spin*() are thread-safe (one mutex per
// bus); callbacks run only on the spinning thread. No loss: queues are unbounded.
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <vector>

#include "nodes/transport/transport.hpp"

namespace holdwatch::nodes::transport {

class InProcessTransport;

class InProcessBus {
 public:
  InProcessBus() = default;
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // Internal: a type-erased subscription callback.
  struct SubscriptionBase {
    virtual ~SubscriptionBase() = default;
    virtual void invoke(const void* message) const = 0;
  };

 private:
  friend class InProcessTransport;

  struct Pending {
    std::shared_ptr<const void> message;
    const SubscriptionBase* subscription;
  };
  struct Receiver {
    InProcessTransport* endpoint;
    const SubscriptionBase* subscription;
  };
  struct TopicEntry {
    std::type_index type;
    std::vector<Receiver> receivers;
  };

  void checkType(const std::string& topic, std::type_index type);  // requires mutex_
  void detach(InProcessTransport* endpoint);

  std::mutex mutex_;
  std::map<std::string, TopicEntry> topics_;
};

class InProcessTransport final : public Transport {
 public:
  // Joins `bus`; a null bus makes a private one.
  explicit InProcessTransport(std::shared_ptr<InProcessBus> bus = nullptr);
  ~InProcessTransport() override;

  std::string name() const override { return "inprocess"; }
  std::size_t spinOnce() override;
  std::size_t spinFor(std::chrono::nanoseconds timeout) override;
  bool waitForSubscribers(const std::string& topic, std::size_t count,
                          std::chrono::nanoseconds timeout) override;
  TransportStats stats() const override;
  const std::shared_ptr<InProcessBus>& bus() const { return bus_; }

 private:
  HOLDWATCH_TRANSPORT_DECLARE_OVERRIDES()
  template <class M>
  void advertiseT(const std::string& topic, Qos qos);
  template <class M>
  void publishT(const std::string& topic, Qos qos, const M& m);
  template <class M>
  void subscribeT(const std::string& topic, Qos qos, Callback<M> cb);

  std::shared_ptr<InProcessBus> bus_;
  // Guarded by bus_->mutex_.
  std::deque<InProcessBus::Pending> queue_;
  std::condition_variable arrived_;
  std::vector<std::unique_ptr<InProcessBus::SubscriptionBase>> subscriptions_;
  TransportStats stats_;
};

}  // namespace holdwatch::nodes::transport
