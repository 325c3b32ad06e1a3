#include "nodes/transport/inprocess_transport.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace holdwatch::nodes::transport {

namespace {
template <class M>
struct TypedSubscription final : InProcessBus::SubscriptionBase {
  explicit TypedSubscription(Callback<M> cb) : callback(std::move(cb)) {}
  void invoke(const void* message) const override { callback(*static_cast<const M*>(message)); }
  Callback<M> callback;
};
}  // namespace

void InProcessBus::checkType(const std::string& topic, std::type_index type) {
  auto it = topics_.find(topic);
  if (it == topics_.end()) {
    topics_.emplace(topic, TopicEntry{type, {}});
  } else if (it->second.type != type) {
    throw std::invalid_argument("in-process topic '" + topic +
                                "' is already used with another message type");
  }
}

void InProcessBus::detach(InProcessTransport* endpoint) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [name, entry] : topics_) {
    auto& r = entry.receivers;
    r.erase(std::remove_if(r.begin(), r.end(),
                           [&](const Receiver& x) { return x.endpoint == endpoint; }),
            r.end());
  }
}

InProcessTransport::InProcessTransport(std::shared_ptr<InProcessBus> bus)
    : bus_(bus ? std::move(bus) : std::make_shared<InProcessBus>()) {}

InProcessTransport::~InProcessTransport() {
  bus_->detach(this);
}

template <class M>
void InProcessTransport::advertiseT(const std::string& topic, Qos) {
  std::lock_guard<std::mutex> lock(bus_->mutex_);
  bus_->checkType(topic, std::type_index(typeid(M)));
}

template <class M>
void InProcessTransport::publishT(const std::string& topic, Qos, const M& m) {
  std::shared_ptr<const void> copy = std::make_shared<const M>(m);
  std::lock_guard<std::mutex> lock(bus_->mutex_);
  bus_->checkType(topic, std::type_index(typeid(M)));
  ++stats_.published;
  for (const auto& r : bus_->topics_.at(topic).receivers) {
    r.endpoint->queue_.push_back({copy, r.subscription});
    r.endpoint->arrived_.notify_all();
  }
}

template <class M>
void InProcessTransport::subscribeT(const std::string& topic, Qos, Callback<M> cb) {
  auto sub = std::make_unique<TypedSubscription<M>>(std::move(cb));
  std::lock_guard<std::mutex> lock(bus_->mutex_);
  bus_->checkType(topic, std::type_index(typeid(M)));
  bus_->topics_.at(topic).receivers.push_back({this, sub.get()});
  subscriptions_.push_back(std::move(sub));
}

#define HOLDWATCH_INPROCESS_DEFINE(T) HOLDWATCH_TRANSPORT_DEFINE_OVERRIDE_FOR(InProcessTransport, T)
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_INPROCESS_DEFINE)
#undef HOLDWATCH_INPROCESS_DEFINE

std::size_t InProcessTransport::spinOnce() {
  std::deque<InProcessBus::Pending> batch;
  {
    std::lock_guard<std::mutex> lock(bus_->mutex_);
    batch.swap(queue_);
  }
  for (const auto& p : batch) p.subscription->invoke(p.message.get());
  std::lock_guard<std::mutex> lock(bus_->mutex_);
  stats_.delivered += batch.size();
  return batch.size();
}

std::size_t InProcessTransport::spinFor(std::chrono::nanoseconds timeout) {
  {
    std::unique_lock<std::mutex> lock(bus_->mutex_);
    arrived_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
  }
  return spinOnce();
}

bool InProcessTransport::waitForSubscribers(const std::string& topic, std::size_t count,
                                            std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(bus_->mutex_);
      auto it = bus_->topics_.find(topic);
      if (it != bus_->topics_.end() && it->second.receivers.size() >= count) return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

TransportStats InProcessTransport::stats() const {
  std::lock_guard<std::mutex> lock(bus_->mutex_);
  return stats_;
}

}  // namespace holdwatch::nodes::transport
