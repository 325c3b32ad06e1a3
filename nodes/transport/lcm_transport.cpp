#include "nodes/transport/lcm_transport.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <vector>

#include "nodes/transport/lcm_converters.hpp"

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
};

template <class M, class Wire>
struct Handler final : HandlerBase {
  Handler(Callback<M> c, std::uint64_t* d, std::uint64_t* r)
      : cb(std::move(c)), delivered(d), rejected(r) {}
  void handle(const lcm::ReceiveBuffer*, const std::string&, const Wire* wire) {
    M m;
    try {
      m = LcmConverter::fromMessage(*wire);
    } catch (const std::invalid_argument&) {
      ++*rejected;
      return;
    }
    ++*delivered;
    cb(m);
  }
  Callback<M> cb;
  std::uint64_t* delivered;
  std::uint64_t* rejected;
};
}  // namespace

struct LcmTransport::Impl {
  explicit Impl(const std::string& url) : lcm(url) {}
  lcm::LCM lcm;
  std::vector<std::unique_ptr<HandlerBase>> handlers;
  TransportStats stats;
};

LcmTransport::LcmTransport(const LcmOptions& options) {
  validateLcmUrl(options.url);
  impl_ = std::make_unique<Impl>(options.url);
  if (!impl_->lcm.good()) throw std::runtime_error("LCM could not open '" + options.url + "'");
}

LcmTransport::~LcmTransport() = default;

template <class M>
void LcmTransport::advertiseT(const std::string&, Qos) {}

template <class M>
void LcmTransport::publishT(const std::string& topic, Qos, const M& m) {
  try {
    const auto wire = LcmConverter::toMessage(m);
    if (impl_->lcm.publish(topic, &wire) != 0) {
      ++impl_->stats.rejected;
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
  using Wire = decltype(LcmConverter::toMessage(std::declval<const M&>()));
  auto handler = std::make_unique<Handler<M, Wire>>(std::move(cb), &impl_->stats.delivered,
                                                    &impl_->stats.rejected);
  // The channel is a regular expression to LCM; validated topic names contain no metacharacters.
  lcm::Subscription* sub = impl_->lcm.subscribe(topic, &Handler<M, Wire>::handle, handler.get());
  if (!sub) throw std::runtime_error("LCM could not subscribe to '" + topic + "'");
  sub->setQueueCapacity(qos == Qos::kReliable ? 100000 : 10);
  impl_->handlers.push_back(std::move(handler));
}

#define HOLDWATCH_LCM_DEFINE(T) HOLDWATCH_TRANSPORT_DEFINE_OVERRIDE_FOR(LcmTransport, T)
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_LCM_DEFINE)
#undef HOLDWATCH_LCM_DEFINE

std::size_t LcmTransport::spinOnce() {
  const auto before = impl_->stats.delivered;
  while (impl_->lcm.handleTimeout(0) > 0) {
  }
  return static_cast<std::size_t>(impl_->stats.delivered - before);
}

std::size_t LcmTransport::spinFor(std::chrono::nanoseconds timeout) {
  const auto before = impl_->stats.delivered;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  if (impl_->lcm.handleTimeout(static_cast<int>(ms)) > 0) {
    while (impl_->lcm.handleTimeout(0) > 0) {
    }
  }
  return static_cast<std::size_t>(impl_->stats.delivered - before);
}

bool LcmTransport::waitForSubscribers(const std::string&, std::size_t, std::chrono::nanoseconds) {
  return true;
}

TransportStats LcmTransport::stats() const {
  return impl_->stats;
}

}  // namespace holdwatch::nodes::transport
