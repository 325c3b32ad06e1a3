#include "nodes/transport/dds_transport.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <holdwatchPubSubTypes.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

#include "nodes/transport/dds_converters.hpp"
#include "nodes/transport/dds_safe_pubsub.hpp"

namespace holdwatch::nodes::transport {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {
constexpr std::int32_t kReliableDepth = 10000;
constexpr std::int32_t kSensorDepth = 10;

// Wire type -> its generated TopicDataType.
template <class W>
struct PubSubTypeOf;
#define HOLDWATCH_DDS_PUBSUB(NS, T)            \
  template <>                                  \
  struct PubSubTypeOf<dds_types::NS::T> {      \
    using type = dds_types::NS::T##PubSubType; \
  };
HOLDWATCH_DDS_PUBSUB(sensor_msgs, Imu)
HOLDWATCH_DDS_PUBSUB(sensor_msgs, FluidPressure)
HOLDWATCH_DDS_PUBSUB(diagnostic_msgs, DiagnosticArray)
HOLDWATCH_DDS_PUBSUB(rosgraph_msgs, Clock)
HOLDWATCH_DDS_PUBSUB(holdwatch_msgs, CargoState)
HOLDWATCH_DDS_PUBSUB(holdwatch_msgs, CargoForecast)
HOLDWATCH_DDS_PUBSUB(holdwatch_msgs, StabilityWarning)
HOLDWATCH_DDS_PUBSUB(holdwatch_msgs, StabilityAck)
HOLDWATCH_DDS_PUBSUB(holdwatch_msgs, Truth)
#undef HOLDWATCH_DDS_PUBSUB

eprosima::fastrtps::rtps::Locator_t loopbackUdp() {
  eprosima::fastrtps::rtps::Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, 127, 0, 0, 1);
  return loc;  // port 0: Fast DDS fills in the well-known ports of the domain
}

// DDS Security: authentication (PKI-DH), access control (the CA-signed governance and
// permissions) and encryption (AES-GCM-GMAC) as participant properties. Every document is
// checked to be readable first, so that a missing one is named rather than left to Fast DDS's
// log; Fast DDS then verifies the certificates and signatures when the participant is created.
void applySecurity(const DdsOptions& o, fdds::DomainParticipantQos* pqos) {
  const DdsSecurityOptions& s = o.security;
  if (s.directory.empty()) return;
  const std::string identity = s.identity.empty() ? o.participant_name : s.identity;
  const std::filesystem::path dir = std::filesystem::absolute(s.directory);
  const auto document = [&dir](const std::string& file) {
    const std::filesystem::path path = dir / file;
    if (!std::ifstream(path)) {
      throw std::invalid_argument("DDS security: " + path.string() + ": cannot be read (" +
                                  std::strerror(errno) +
                                  "); scripts/make_dds_security.sh makes the documents");
    }
    return "file://" + path.string();
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  auto& properties = pqos->properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back(auth + "identity_ca", document("ca.cert.pem"));
  properties.emplace_back(auth + "identity_certificate", document(identity + ".cert.pem"));
  properties.emplace_back(auth + "private_key", document(identity + ".key.pem"));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back(access + "permissions_ca", document("ca.cert.pem"));
  properties.emplace_back(access + "governance", document("governance.p7s"));
  properties.emplace_back(access + "permissions", document("permissions.p7s"));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

fdds::DomainParticipantQos loopbackParticipantQos(const DdsOptions& o) {
  fdds::DomainParticipantQos pqos;
  pqos.name(o.participant_name);
  pqos.transport().use_builtin_transports = false;
  if (o.shared_memory) {
    pqos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  pqos.transport().user_transports.push_back(udp);
  pqos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopbackUdp());
  pqos.wire_protocol().builtin.initialPeersList.push_back(loopbackUdp());
  // A peer that dies without saying goodbye (killed) is dropped after 3 s, not the default 20 s,
  // so that its topics are reported lost promptly (announcements every 1 s keep live peers).
  pqos.wire_protocol().builtin.discovery_config.leaseDuration =
      eprosima::fastrtps::Duration_t(3, 0);
  pqos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(1, 0);
  if (!o.shared_memory) pqos.wire_protocol().default_unicast_locator_list.push_back(loopbackUdp());
  applySecurity(o, &pqos);
  return pqos;
}

// Reliable sensor topics (--reliable-sensors: tests, recording) are TRANSIENT_LOCAL: discovery
// is not symmetric (a writer can match a reader before the reader matches the writer, and a
// volatile reader then ignores what was written in between), so a reader matched a moment
// after the first samples would miss them. The writer keeps its KEEP_ALL history (acknowledged
// samples are removed when it is full) for such a late reader. Sensor samples are small; the
// large outputs (forecasts) stay VOLATILE so that no writer holds 10000 of them.
template <class M>
constexpr bool durableSensor(Qos qos) {
  return qos == Qos::kReliable &&
         (std::is_same_v<M, msg::Imu> || std::is_same_v<M, msg::FluidPressure>);
}

fdds::DataWriterQos writerQos(Qos qos, bool durable) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  q.durability().kind =
      durable ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  if (qos == Qos::kReliable) {
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 100000000u);
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = kReliableDepth;
    q.resource_limits().max_instances = 1;
    q.resource_limits().max_samples_per_instance = kReliableDepth;
    q.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    // Heartbeats every 100 ms (default 3 s): a lost sample is repaired within a fraction of a
    // second, not seconds later.
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000u);
  } else {
    q.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = kSensorDepth;
  }
  return q;
}

fdds::DataReaderQos readerQos(Qos qos, bool durable) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.durability().kind =
      durable ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  if (qos == Qos::kReliable) {
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = kReliableDepth;
    q.resource_limits().max_instances = 1;
    q.resource_limits().max_samples_per_instance = kReliableDepth;
  } else {
    q.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = kSensorDepth;
  }
  return q;
}
}  // namespace

struct DdsTransport::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  bool secured = false;  ///< DDS Security on: a refused writer or reader may be a missing grant
  std::map<std::string, fdds::Topic*> topics;
  std::map<std::string, fdds::DataWriter*> writers;
  std::multimap<std::string, fdds::DataReader*> readers;
  std::vector<std::unique_ptr<fdds::DataReaderListener>> listeners;

  std::mutex mutex;  // guards queue
  std::condition_variable arrived;
  std::deque<std::function<void()>> queue;
  std::atomic<std::uint64_t> published{0}, delivered{0}, rejected{0};
  mutable std::mutex health_mutex;  // also guards last_rejection
  TransportHealth health;
  std::string last_rejection;

  void reject(std::string why) {
    ++rejected;
    std::lock_guard<std::mutex> lock(health_mutex);
    last_rejection = std::move(why);
  }

  // A peer's endpoint on `topic` left (its participant's lease ran out: killed, or closed) or
  // came (again). Fast DDS listener threads call this.
  void matched(const std::string& topic, const char* peer, int change, int count) {
    std::lock_guard<std::mutex> lock(health_mutex);
    if (change < 0) {
      ++health.outages;
      health.event =
          std::string("lost a ") + peer + " of " + topic + " (" + std::to_string(count) + " left)";
    } else if (change > 0 && health.outages > health.recoveries) {
      ++health.recoveries;
      health.event = std::string("a ") + peer + " of " + topic + " matched again (" +
                     std::to_string(count) + " now)";
    }
  }

  class WriterListener final : public fdds::DataWriterListener {
   public:
    WriterListener(Impl* impl, std::string topic) : impl_(impl), topic_(std::move(topic)) {}
    void on_publication_matched(fdds::DataWriter*,
                                const fdds::PublicationMatchedStatus& s) override {
      impl_->matched(topic_, "subscriber", s.current_count_change, s.current_count);
    }

   private:
    Impl* impl_;
    std::string topic_;
  };
  std::vector<std::unique_ptr<fdds::DataWriterListener>> writer_listeners;

  void enqueue(std::function<void()> f) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      queue.push_back(std::move(f));
    }
    arrived.notify_all();
  }

  template <class W>
  fdds::Topic* topicFor(const std::string& name) {
    auto it = topics.find(name);
    if (it != topics.end()) return it->second;
    fdds::TypeSupport type(new SafePubSubType<typename PubSubTypeOf<W>::type>());
    if (!participant->find_type(type.get_type_name())) {
      if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("DDS: cannot register type " + type.get_type_name());
      }
    }
    fdds::Topic* t = participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) throw std::runtime_error("DDS: cannot create topic '" + name + "'");
    topics.emplace(name, t);
    return t;
  }

  template <class M, class W>
  class ReaderListener final : public fdds::DataReaderListener {
   public:
    ReaderListener(Impl* impl, std::string topic, Callback<M> cb)
        : impl_(impl),
          topic_(std::move(topic)),
          cb_(std::make_shared<Callback<M>>(std::move(cb))) {}

    void on_subscription_matched(fdds::DataReader*,
                                 const fdds::SubscriptionMatchedStatus& s) override {
      impl_->matched(topic_, "publisher", s.current_count_change, s.current_count);
    }

    void on_data_available(fdds::DataReader* reader) override {
      W sample;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        std::shared_ptr<const M> m;
        try {
          m = std::make_shared<const M>(DdsConverter::from_message(sample));
        } catch (const std::invalid_argument& e) {
          impl_->reject(topic_ + ": " + e.what());
          continue;
        }
        auto cb = cb_;
        impl_->enqueue([cb, m] { (*cb)(*m); });
      }
    }

   private:
    Impl* impl_;
    std::string topic_;
    std::shared_ptr<Callback<M>> cb_;
  };

  ~Impl() {
    if (!participant) return;
    // What was written still reaches the matched readers: a repair after a lost send would
    // otherwise die with the writer (at exit, the last states and diagnostics).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    for (auto& [name, w] : writers) {
      const auto left =
          std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) break;
      w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left));
    }
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
};

DdsTransport::DdsTransport(const DdsOptions& options) : impl_(std::make_unique<Impl>()) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const auto domain = static_cast<fdds::DomainId_t>(options.domain_id);
  if (!options.profile_file.empty() && !options.security.directory.empty()) {
    throw std::invalid_argument(
        "DDS: --dds-security and --dds-profile cannot be combined: put the security "
        "properties into the profile instead");
  }
  if (!options.profile_file.empty()) {
    if (factory->load_XML_profiles_file(options.profile_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("DDS: cannot load XML profiles '" + options.profile_file + "'");
    }
    // PARTICIPANT_QOS_DEFAULT itself: a copy would lose the XML default profile (multicast!).
    impl_->participant = factory->create_participant(domain, fdds::PARTICIPANT_QOS_DEFAULT);
  } else {
    impl_->participant = factory->create_participant(domain, loopbackParticipantQos(options));
  }
  if (!impl_->participant && !options.security.directory.empty()) {
    throw std::runtime_error(
        "DDS: cannot create the participant: the security documents in " +
        options.security.directory +
        " were refused (a certificate or key not of the CA, an expired one, or a governance "
        "or permissions document whose signature does not hold; Fast DDS's log says which)");
  }
  if (!impl_->participant) throw std::runtime_error("DDS: cannot create the participant");
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  impl_->secured = !options.security.directory.empty();
  if (!impl_->publisher || !impl_->subscriber) {
    throw std::runtime_error("DDS: cannot create publisher/subscriber");
  }
}

DdsTransport::~DdsTransport() = default;

template <class M>
void DdsTransport::advertiseT(const std::string& topic, Qos qos) {
  using Wire = decltype(DdsConverter::to_message(std::declval<const M&>()));
  if (impl_->writers.count(topic)) return;
  fdds::Topic* t = impl_->topicFor<Wire>(topic);
  auto listener = std::make_unique<Impl::WriterListener>(impl_.get(), topic);
  fdds::DataWriter* w =
      impl_->publisher->create_datawriter(t, writerQos(qos, durableSensor<M>(qos)), listener.get());
  impl_->writer_listeners.push_back(std::move(listener));
  if (!w) {
    throw std::runtime_error("DDS: cannot create a writer for '" + topic + "'" +
                             (impl_->secured ? " (is this identity granted to publish it?)" : ""));
  }
  impl_->writers.emplace(topic, w);
}

template <class M>
void DdsTransport::publishT(const std::string& topic, Qos qos, const M& m) {
  advertiseT<M>(topic, qos);
  try {
    auto wire = DdsConverter::to_message(m);
    if (!impl_->writers.at(topic)->write(&wire)) {
      ++impl_->rejected;
      return;
    }
    ++impl_->published;
  } catch (const std::invalid_argument&) {
    ++impl_->rejected;
    throw;
  }
}

template <class M>
void DdsTransport::subscribeT(const std::string& topic, Qos qos, Callback<M> cb) {
  using Wire = decltype(DdsConverter::to_message(std::declval<const M&>()));
  fdds::Topic* t = impl_->topicFor<Wire>(topic);
  auto listener =
      std::make_unique<Impl::ReaderListener<M, Wire>>(impl_.get(), topic, std::move(cb));
  fdds::DataReader* r = impl_->subscriber->create_datareader(
      t, readerQos(qos, durableSensor<M>(qos)), listener.get());
  if (!r) {
    throw std::runtime_error(
        "DDS: cannot create a reader for '" + topic + "'" +
        (impl_->secured ? " (is this identity granted to subscribe to it?)" : ""));
  }
  impl_->readers.emplace(topic, r);
  impl_->listeners.push_back(std::move(listener));
}

#define HOLDWATCH_DDS_DEFINE(T) HOLDWATCH_TRANSPORT_DEFINE_OVERRIDE_FOR(DdsTransport, T)
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_DDS_DEFINE)
#undef HOLDWATCH_DDS_DEFINE

std::size_t DdsTransport::spinOnce() {
  std::deque<std::function<void()>> batch;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    batch.swap(impl_->queue);
  }
  for (auto& f : batch) f();
  impl_->delivered += batch.size();
  return batch.size();
}

std::size_t DdsTransport::spinFor(std::chrono::nanoseconds timeout) {
  {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    impl_->arrived.wait_for(lock, timeout, [&] { return !impl_->queue.empty(); });
  }
  return spinOnce();
}

bool DdsTransport::waitForSubscribers(const std::string& topic, std::size_t count,
                                      std::chrono::nanoseconds timeout) {
  auto it = impl_->writers.find(topic);
  if (it == impl_->writers.end()) {
    throw std::logic_error("waitForSubscribers: advertise '" + topic + "' first");
  }
  fdds::DataWriter* writer = it->second;
  return detail::pollUntil(timeout, [writer, count] {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    return status.current_count >= 0 && static_cast<std::size_t>(status.current_count) >= count;
  });
}

bool DdsTransport::waitForPublishers(const std::string& topic, std::size_t count,
                                     std::chrono::nanoseconds timeout) {
  const auto range = impl_->readers.equal_range(topic);
  if (range.first == range.second) {
    throw std::logic_error("waitForPublishers: subscribe to '" + topic + "' first");
  }
  return detail::pollUntil(timeout, [range, count] {
    for (auto it = range.first; it != range.second; ++it) {
      fdds::SubscriptionMatchedStatus status;
      it->second->get_subscription_matched_status(status);
      if (status.current_count < 0 || static_cast<std::size_t>(status.current_count) < count)
        return false;
    }
    return true;
  });
}

TransportHealth DdsTransport::health() const {
  std::lock_guard<std::mutex> lock(impl_->health_mutex);
  return impl_->health;
}

TransportStats DdsTransport::stats() const {
  std::lock_guard<std::mutex> lock(impl_->health_mutex);
  return {impl_->published.load(), impl_->delivered.load(), impl_->rejected.load(),
          impl_->last_rejection};
}

}  // namespace holdwatch::nodes::transport
