#include "nodes/transport/lcm_transport.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "nodes/transport/lcm_converters.hpp"
#include "nodes/transport/wire_check.hpp"

namespace holdwatch::nodes::transport {

void validateLcmUrl(const std::string& url) {
  auto starts = [&](const char* p) { return url.rfind(p, 0) == 0; };
  const std::string tcpq = "tcpq://127.0.0.1:";
  if (starts(tcpq.c_str())) {
    const std::string port = url.substr(tcpq.size());
    if (!port.empty() && port.find_first_not_of("0123456789") == std::string::npos) return;
    throw std::invalid_argument("LCM URL '" + url + "': port must be a number");
  }
  if (url == "memq://" || starts("file:///")) return;
  throw std::invalid_argument("LCM URL '" + url +
                              "' refused: use tcpq://127.0.0.1:<port>, memq:// or file:///... "
                              "(no multicast, no other hosts)");
}

namespace {
struct HandlerBase {
  virtual ~HandlerBase() = default;
  // Subscribes on `lcm` (again after a reconnection: a new context knows no subscriptions).
  virtual bool subscribeOn(lcm::LCM& lcm) = 0;
};

// Subscribed raw, not through lcm-gen's typed handler: lcm-gen's decode sizes each array from
// the count on the wire before it looks at the bytes that follow, so the bytes are walked by
// the .lcm definition first (wire_check.hpp). The typed handler would also drop a message of
// another type (wrong fingerprint) with only a line on stderr; here it is counted.
template <class M, class Wire>
struct Handler final : HandlerBase {
  Handler(std::string t, Qos q, Callback<M> c, std::uint64_t* d, std::function<void(std::string)> r)
      : topic(std::move(t)), qos(q), cb(std::move(c)), delivered(d), reject(std::move(r)) {}
  bool subscribeOn(lcm::LCM& lcm) override {
    // The channel is a regular expression to LCM; validated topic names have no metacharacters.
    lcm::Subscription* sub = lcm.subscribe(topic, &Handler::handle, this);
    if (!sub) return false;
    sub->setQueueCapacity(qos == Qos::kReliable ? 100000 : 10);
    return true;
  }
  void handle(const lcm::ReceiveBuffer* buffer, const std::string&) {
    const auto* data = static_cast<const std::uint8_t*>(buffer->data);
    const std::size_t size = buffer->data_size;
    std::string problem = lcmWireProblem(Wire::getTypeName(), data, size);
    Wire wire;
    if (problem.empty() && wire.decode(buffer->data, 0, static_cast<int>(size)) < 0) {
      problem = std::string("not a ") + Wire::getTypeName() + " (fingerprint or length)";
    }
    M m;
    if (problem.empty()) {
      try {
        m = LcmConverter::from_message(wire);
      } catch (const std::invalid_argument& e) {
        problem = e.what();
      }
    }
    if (!problem.empty()) {
      reject(topic + ": " + problem);
      return;
    }
    ++*delivered;
    cb(m);
  }
  std::string topic;
  Qos qos;
  Callback<M> cb;
  std::uint64_t* delivered;
  std::function<void(std::string)> reject;
};

using SteadyClock = std::chrono::steady_clock;
constexpr auto kRetryPeriod = std::chrono::milliseconds(500);

std::string seconds(SteadyClock::duration d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", std::chrono::duration<double>(d).count());
  return buf;
}
}  // namespace

// tcpq: the connection to the hub is watched. When lcm drops it (a failed send or receive:
// the hub stopped), publishing drops messages (counted) instead of letting lcm retry a
// connection on every publish, and a fresh lcm context is tried every 500 ms from spin and
// publish; it re-subscribes every handler. memq:// and file:// have no connection to lose.
struct LcmTransport::Impl {
  explicit Impl(std::string u) : url(std::move(u)), tcp(url.rfind("tcpq://", 0) == 0) {
    lcm = std::make_unique<lcm::LCM>(url);
  }
  std::string url;
  bool tcp;
  std::unique_ptr<lcm::LCM> lcm;
  std::vector<std::unique_ptr<HandlerBase>> handlers;
  TransportStats stats;
  int tuned_fd = -1;
  bool online = true;
  SteadyClock::time_point lost_at, next_try;
  mutable std::mutex health_mutex;  // health may be read from another thread
  TransportHealth health;

  void setEvent(const std::string& e) {
    std::lock_guard<std::mutex> lock(health_mutex);
    health.event = e;
    health.connected = online;
  }

  // True while connected. Notices a lost connection and retries one when due.
  bool check() {
    if (!tcp) return true;
    if (online) {
      const int fd = lcm->getFileno();
      if (fd >= 0) {
        // lcm's tcpq provider writes each message in five small pieces; without TCP_NODELAY,
        // Nagle's algorithm holds all but the first until the hub's ACK, which the hub delays
        // (40 ms and more) on a connection carrying data both ways.
        if (fd != tuned_fd) {
          const int one = 1;
          setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
          tuned_fd = fd;
        }
        return true;
      }
      online = false;
      lost_at = SteadyClock::now();
      next_try = lost_at + kRetryPeriod;
      {
        std::lock_guard<std::mutex> lock(health_mutex);
        ++health.outages;
      }
      setEvent("lost the LCM hub at " + url + "; reconnecting every 0.5 s");
      std::fprintf(stderr, "holdwatch lcm: lost the hub at %s; reconnecting\n", url.c_str());
      return false;
    }
    const auto now = SteadyClock::now();
    if (now < next_try) return false;
    next_try = now + kRetryPeriod;
    auto fresh = std::make_unique<lcm::LCM>(url);
    if (!fresh->good() || fresh->getFileno() < 0) return false;
    for (auto& h : handlers) {
      if (!h->subscribeOn(*fresh)) return false;
    }
    lcm = std::move(fresh);  // the old context (and its subscriptions) goes
    tuned_fd = -1;
    online = true;
    {
      std::lock_guard<std::mutex> lock(health_mutex);
      ++health.recoveries;
    }
    setEvent("reconnected to the LCM hub at " + url + " after " + seconds(now - lost_at) +
             " offline (" + std::to_string(health.dropped_offline) +
             " messages dropped meanwhile)");
    std::fprintf(stderr, "holdwatch lcm: reconnected to %s\n", url.c_str());
    return check();
  }

  // Dispatches what has arrived (waiting up to timeout_ms for the first message).
  void handle(int timeout_ms) {
    if (!check()) {
      // Offline: wait out the timeout as a spin would, without a socket to wait on.
      if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return;
    }
    // Never with a closed socket: lcm would select() on descriptor -1.
    int r = lcm->handleTimeout(timeout_ms);
    while (r > 0 && lcm->getFileno() >= 0) r = lcm->handleTimeout(0);
    if (r < 0) check();  // an error: the connection is gone (noticed now, retried later)
  }
};

LcmTransport::LcmTransport(const LcmOptions& options) {
  validateLcmUrl(options.url);
  impl_ = std::make_unique<Impl>(options.url);
  if (!impl_->lcm->good()) throw std::runtime_error("LCM could not open '" + options.url + "'");
  // No hub yet: start offline and connect when it comes (health() says so meanwhile).
  impl_->check();
}

LcmTransport::~LcmTransport() = default;

template <class M>
void LcmTransport::advertiseT(const std::string&, Qos) {}

template <class M>
void LcmTransport::publishT(const std::string& topic, Qos, const M& m) {
  try {
    const auto wire = LcmConverter::to_message(m);
    if (!impl_->check()) {
      std::lock_guard<std::mutex> lock(impl_->health_mutex);
      ++impl_->health.dropped_offline;
      ++impl_->stats.rejected;
      return;
    }
    if (impl_->lcm->publish(topic, &wire) != 0) {
      ++impl_->stats.rejected;
      impl_->check();
      return;
    }
    ++impl_->stats.published;
  } catch (const std::invalid_argument&) {
    ++impl_->stats.rejected;
    throw;
  }
}

template <class M>
void LcmTransport::subscribeT(const std::string& topic, Qos qos, Callback<M> cb) {
  using Wire = decltype(LcmConverter::to_message(std::declval<const M&>()));
  Impl* impl = impl_.get();
  auto handler = std::make_unique<Handler<M, Wire>>(
      topic, qos, std::move(cb), &impl_->stats.delivered, [impl](std::string why) {
        std::lock_guard<std::mutex> lock(impl->health_mutex);
        ++impl->stats.rejected;
        impl->stats.last_rejection = std::move(why);
      });
  // Offline, the subscription is made with the next connection.
  if (impl_->check() && !handler->subscribeOn(*impl_->lcm)) {
    throw std::runtime_error("LCM could not subscribe to '" + topic + "'");
  }
  impl_->handlers.push_back(std::move(handler));
}

#define HOLDWATCH_LCM_DEFINE(T) HOLDWATCH_TRANSPORT_DEFINE_OVERRIDE_FOR(LcmTransport, T)
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_LCM_DEFINE)
#undef HOLDWATCH_LCM_DEFINE

std::size_t LcmTransport::spinOnce() {
  const auto before = impl_->stats.delivered;
  impl_->handle(0);
  return static_cast<std::size_t>(impl_->stats.delivered - before);
}

std::size_t LcmTransport::spinFor(std::chrono::nanoseconds timeout) {
  const auto before = impl_->stats.delivered;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  impl_->handle(static_cast<int>(ms));
  return static_cast<std::size_t>(impl_->stats.delivered - before);
}

bool LcmTransport::waitForSubscribers(const std::string&, std::size_t, std::chrono::nanoseconds) {
  return true;
}

TransportHealth LcmTransport::health() const {
  std::lock_guard<std::mutex> lock(impl_->health_mutex);
  return impl_->health;
}

TransportStats LcmTransport::stats() const {
  std::lock_guard<std::mutex> lock(impl_->health_mutex);
  return impl_->stats;
}

}  // namespace holdwatch::nodes::transport
