#include "nodes/transport/ros_transport.hpp"

#include <ros/callback_queue.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "nodes/transport/parameters.hpp"
#include "nodes/transport/ros_converters.hpp"
#include "nodes/transport/wire_check.hpp"

namespace holdwatch::nodes::transport {

namespace {
constexpr std::uint32_t kReliableQueue = 10000;
constexpr std::uint32_t kSensorQueue = 10;

std::uint32_t queueSize(Qos qos) {
  return qos == Qos::kReliable ? kReliableQueue : kSensorQueue;
}

std::mutex g_init_mutex;
std::string g_master_uri;  // empty until ros::init

void initRosOnce(const RosOptions& options) {
  std::string uri = options.master_uri;
  if (uri.empty()) {
    const char* env = std::getenv("ROS_MASTER_URI");
    uri = env && *env ? env : "http://127.0.0.1:11311";
  }
  std::lock_guard<std::mutex> lock(g_init_mutex);
  if (!g_master_uri.empty()) {
    if (uri != g_master_uri) {
      throw std::runtime_error("ROS is already initialised with master " + g_master_uri +
                               "; cannot use " + uri + " in the same process");
    }
    return;
  }
  ros::M_string remappings{{"__master", uri}, {"__ip", "127.0.0.1"}};
  ros::init(remappings, options.node_name, ros::init_options::NoSigintHandler);
  g_master_uri = uri;
}

// roscpp's deserializer sizes each array from the count on the wire and allocates before it
// looks at the bytes that follow; a damaged count from a remote publisher would become a huge
// allocation in this node. The bytes are walked by the type's definition first
// (wire_check.hpp), and a refused message never reaches roscpp's deserializer or the callback
// (a null message is skipped by roscpp's subscription queue).
template <class Wire>
class CheckedCallbackHelper final
    : public ros::SubscriptionCallbackHelperT<const boost::shared_ptr<Wire const>&> {
 public:
  using Base = ros::SubscriptionCallbackHelperT<const boost::shared_ptr<Wire const>&>;
  CheckedCallbackHelper(const typename Base::Callback& callback, std::string topic,
                        std::function<void(std::string)> reject)
      : Base(callback), topic_(std::move(topic)), reject_(std::move(reject)) {}

  ros::VoidConstPtr deserialize(
      const ros::SubscriptionCallbackHelperDeserializeParams& params) override {
    std::string problem =
        rosWireProblem(ros::message_traits::datatype<Wire>(),
                       ros::message_traits::definition<Wire>(), params.buffer, params.length);
    if (problem.empty()) {
      try {
        return Base::deserialize(params);
      } catch (const std::exception& e) {
        problem = e.what();
      }
    }
    reject_(topic_ + ": " + problem);
    return ros::VoidConstPtr();
  }

 private:
  std::string topic_;
  std::function<void(std::string)> reject_;
};

// XmlRpcValue's accessors are not const: `v` is a copy.
ParamValue fromXmlRpc(XmlRpc::XmlRpcValue v) {
  ParamValue p;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      p.type = ParamValue::Type::kBool;
      p.boolean = static_cast<bool>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      p.type = ParamValue::Type::kInt;
      p.integer = static_cast<int>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      p.type = ParamValue::Type::kDouble;
      p.number = static_cast<double>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      p.type = ParamValue::Type::kString;
      p.text = static_cast<std::string>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeArray:
      p.type = ParamValue::Type::kList;
      for (int i = 0; i < v.size(); ++i) p.list.push_back(fromXmlRpc(v[i]));
      break;
    case XmlRpc::XmlRpcValue::TypeStruct:
      p.text = "a dictionary";
      break;
    default:
      p.text = "a value of XML-RPC type " + std::to_string(static_cast<int>(v.getType()));
      break;
  }
  return p;
}

// The master's parameter server. kept: the values of the node's parameters at start (none: the
// parameter was not set), what a restarted master gets back.
class RosParameterServer final : public ParameterServer {
 public:
  std::string resolve(const std::string& name) const override { return ros::names::resolve(name); }

  std::optional<ParamValue> get(const std::string& name) override {
    const std::optional<XmlRpc::XmlRpcValue> v = raw(resolve(name));
    if (!v) return std::nullopt;
    return fromXmlRpc(*v);
  }

  void keep(const std::vector<std::string>& names) override {
    for (const std::string& name : names) {
      const std::string full = resolve(name);
      std::optional<XmlRpc::XmlRpcValue> v = raw(full);
      std::lock_guard<std::mutex> lock(mutex_);
      kept_.emplace_back(full, std::move(v));
    }
  }

  // After a master restart: puts back what the new master lacks; returns what was done and each
  // parameter whose value is not the one the node started with ("" when nothing was kept).
  std::string restore() {
    std::vector<std::pair<std::string, std::optional<XmlRpc::XmlRpcValue>>> kept;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      kept = kept_;
    }
    int put_back = 0;
    std::string changed;
    for (const auto& [name, at_start] : kept) {
      XmlRpc::XmlRpcValue now;
      if (!ros::param::get(name, now)) {
        if (at_start) {
          ros::param::set(name, *at_start);
          ++put_back;
        }
        continue;
      }
      if (at_start && now == *at_start) continue;
      changed += "; " + name + " is " + fromXmlRpc(now).describe() + " on the new master, " +
                 (at_start ? fromXmlRpc(*at_start).describe() : std::string("unset")) +
                 " at start: applies at the next start";
    }
    if (kept.empty()) return "";
    return ", " + std::to_string(put_back) + " parameters put back" + changed;
  }

 private:
  static std::optional<XmlRpc::XmlRpcValue> raw(const std::string& full) {
    // ros::param::get is false both for a missing parameter and for no master: ask first.
    if (!ros::master::check()) {
      throw std::runtime_error("cannot read the parameter " + full + ": no ROS master at " +
                               ros::master::getURI());
    }
    XmlRpc::XmlRpcValue v;
    if (!ros::param::get(full, v)) return std::nullopt;
    return v;
  }

  std::mutex mutex_;
  std::vector<std::pair<std::string, std::optional<XmlRpc::XmlRpcValue>>> kept_;
};
}  // namespace

// The master is watched from a thread (ros::master::check() once a second). roscpp keeps the
// TCPROS links it has when the master goes, but registers with a master only once: a restarted
// master knows nothing of this node, so nodes started afterwards would never connect to it.
// When the master answers again, every publisher and subscriber of this transport is registered
// again (registerPublisher / registerSubscriber, the master API calls roscpp makes itself), and
// the publishers the master lists for a subscribed topic are handed to this node's own
// publisherUpdate (as the master would) so that it connects to them. Only a non-empty list is
// handed on: roscpp drops links to publishers missing from the list, and those that have not
// registered again yet would otherwise be cut until they do.
struct RosTransport::Impl {
  ros::CallbackQueue queue;  // declared first: outlives the subscribers that use it
  std::unique_ptr<ros::NodeHandle> nh;
  std::map<std::string, ros::Publisher> publishers;
  std::vector<ros::Subscriber> subscribers;
  std::multimap<std::string, std::size_t> subscriber_of;  // topic -> index in subscribers
  std::atomic<std::uint64_t> published{0}, delivered{0}, rejected{0};
  std::string last_rejection;  // guarded by mutex

  void reject(std::string why) {
    ++rejected;
    std::lock_guard<std::mutex> lock(mutex);
    last_rejection = std::move(why);
  }

  struct Registration {
    bool publisher;
    std::string topic, datatype;
  };
  std::mutex mutex;  // guards registrations, health, stop, last_rejection
  std::vector<Registration> registrations;
  TransportHealth health;
  bool stop = false;
  std::condition_variable wake;
  std::thread monitor;
  RosParameterServer parameters;

  void registered(bool publisher, const std::string& topic, const std::string& datatype) {
    std::lock_guard<std::mutex> lock(mutex);
    registrations.push_back({publisher, ros::names::resolve(topic), datatype});
  }

  void setHealth(bool connected, const std::string& event, bool outage, bool recovery) {
    std::lock_guard<std::mutex> lock(mutex);
    health.connected = connected;
    health.event = event;
    health.outages += outage ? 1 : 0;
    health.recoveries += recovery ? 1 : 0;
  }

  // Registers everything again with the master; returns how many registrations it took.
  int registerAgain() {
    std::vector<Registration> regs;
    {
      std::lock_guard<std::mutex> lock(mutex);
      regs = registrations;
    }
    const std::string api = ros::XMLRPCManager::instance()->getServerURI();
    int done = 0;
    for (const Registration& r : regs) {
      XmlRpc::XmlRpcValue args, result, payload;
      args[0] = ros::this_node::getName();
      args[1] = r.topic;
      args[2] = r.datatype;
      args[3] = api;
      if (!ros::master::execute(r.publisher ? "registerPublisher" : "registerSubscriber", args,
                                result, payload, false)) {
        continue;
      }
      ++done;
      if (r.publisher || payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() == 0)
        continue;
      std::string host;
      std::uint32_t port = 0;
      if (!ros::network::splitURI(api, host, port)) continue;
      XmlRpc::XmlRpcClient self(host.c_str(), static_cast<int>(port), "/");
      XmlRpc::XmlRpcValue update, ignored;
      update[0] = std::string("/master");
      update[1] = r.topic;
      update[2] = payload;
      self.execute("publisherUpdate", update, ignored);
    }
    return done;
  }

  void watch() {
    bool up = true;
    auto lost_at = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop) {
      wake.wait_for(lock, std::chrono::seconds(1));
      if (stop) break;
      lock.unlock();
      const bool now_up = ros::master::check();
      if (up && !now_up) {
        lost_at = std::chrono::steady_clock::now();
        setHealth(false,
                  "lost the ROS master at " + ros::master::getURI() +
                      "; links to connected nodes go on, new nodes cannot find this one",
                  true, false);
        std::fprintf(stderr, "holdwatch ros: lost the master at %s\n",
                     ros::master::getURI().c_str());
      } else if (!up && now_up) {
        const int n = registerAgain();
        char buf[200];
        std::snprintf(
            buf, sizeof buf,
            "the ROS master at %s is back after %.1f s: %d topics registered again",
            ros::master::getURI().c_str(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - lost_at).count(), n);
        const std::string event = buf + parameters.restore();
        setHealth(true, event, false, true);
        std::fprintf(stderr, "holdwatch ros: %s\n", event.c_str());
      }
      up = now_up;
      lock.lock();
    }
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    wake.notify_all();
    if (monitor.joinable()) monitor.join();
    for (auto& s : subscribers) s.shutdown();
    for (auto& [name, p] : publishers) p.shutdown();
    queue.disable();
    queue.clear();
  }
};

RosTransport::RosTransport(const RosOptions& options) : impl_(std::make_unique<Impl>()) {
  initRosOnce(options);
  const auto deadline = std::chrono::steady_clock::now() + options.master_timeout;
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("no ROS master at " + ros::master::getURI() + " after " +
                               std::to_string(options.master_timeout.count()) + " ms");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  impl_->nh = std::make_unique<ros::NodeHandle>();
  impl_->nh->setCallbackQueue(&impl_->queue);
  impl_->monitor = std::thread([impl = impl_.get()] { impl->watch(); });
}

RosTransport::~RosTransport() = default;

template <class M>
void RosTransport::advertiseT(const std::string& topic, Qos qos) {
  using Wire = decltype(RosConverter::to_message(std::declval<const M&>()));
  if (impl_->publishers.count(topic)) return;
  impl_->publishers.emplace(topic, impl_->nh->advertise<Wire>(topic, queueSize(qos)));
  impl_->registered(true, topic, ros::message_traits::DataType<Wire>::value());
}

template <class M>
void RosTransport::publishT(const std::string& topic, Qos qos, const M& m) {
  advertiseT<M>(topic, qos);
  try {
    const auto wire = RosConverter::to_message(m);
    impl_->publishers.at(topic).publish(wire);
    ++impl_->published;
  } catch (const std::invalid_argument&) {
    ++impl_->rejected;
    throw;
  }
}

template <class M>
void RosTransport::subscribeT(const std::string& topic, Qos qos, Callback<M> cb) {
  using Wire = decltype(RosConverter::to_message(std::declval<const M&>()));
  Impl* impl = impl_.get();
  boost::function<void(const typename Wire::ConstPtr&)> f =
      [impl, topic, cb = std::move(cb)](const typename Wire::ConstPtr& wire) {
        M m;
        try {
          m = RosConverter::from_message(*wire);
        } catch (const std::invalid_argument& e) {
          impl->reject(topic + ": " + e.what());
          return;
        }
        ++impl->delivered;
        cb(m);
      };
  ros::SubscribeOptions ops;
  ops.template init<Wire>(topic, queueSize(qos), f);
  ops.helper = boost::make_shared<CheckedCallbackHelper<Wire>>(
      f, topic, [impl](std::string why) { impl->reject(std::move(why)); });
  ops.callback_queue = &impl_->queue;
  ops.transport_hints = ros::TransportHints().tcpNoDelay();
  impl_->subscriber_of.emplace(topic, impl_->subscribers.size());
  impl_->subscribers.push_back(impl_->nh->subscribe(ops));
  impl_->registered(false, topic, ros::message_traits::DataType<Wire>::value());
}

#define HOLDWATCH_ROS_DEFINE(T) HOLDWATCH_TRANSPORT_DEFINE_OVERRIDE_FOR(RosTransport, T)
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_ROS_DEFINE)
#undef HOLDWATCH_ROS_DEFINE

std::size_t RosTransport::spinOnce() {
  const auto before = impl_->delivered.load();
  impl_->queue.callAvailable(ros::WallDuration(0));
  return static_cast<std::size_t>(impl_->delivered.load() - before);
}

std::size_t RosTransport::spinFor(std::chrono::nanoseconds timeout) {
  const auto before = impl_->delivered.load();
  ros::WallDuration wait;
  wait.fromNSec(timeout.count());
  impl_->queue.callAvailable(wait);
  return static_cast<std::size_t>(impl_->delivered.load() - before);
}

bool RosTransport::waitForSubscribers(const std::string& topic, std::size_t count,
                                      std::chrono::nanoseconds timeout) {
  auto it = impl_->publishers.find(topic);
  if (it == impl_->publishers.end()) {
    throw std::logic_error("waitForSubscribers: advertise '" + topic + "' first");
  }
  const ros::Publisher& publisher = it->second;
  return detail::pollUntil(timeout,
                           [&publisher, count] { return publisher.getNumSubscribers() >= count; });
}

bool RosTransport::waitForPublishers(const std::string& topic, std::size_t count,
                                     std::chrono::nanoseconds timeout) {
  const auto range = impl_->subscriber_of.equal_range(topic);
  if (range.first == range.second) {
    throw std::logic_error("waitForPublishers: subscribe to '" + topic + "' first");
  }
  return detail::pollUntil(timeout, [this, range, count] {
    for (auto it = range.first; it != range.second; ++it) {
      if (impl_->subscribers[it->second].getNumPublishers() < count) return false;
    }
    return true;
  });
}

ParameterServer* RosTransport::parameters() {
  return &impl_->parameters;
}

TransportHealth RosTransport::health() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->health;
}

TransportStats RosTransport::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return {impl_->published.load(), impl_->delivered.load(), impl_->rejected.load(),
          impl_->last_rejection};
}

}  // namespace holdwatch::nodes::transport
