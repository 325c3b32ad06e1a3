#include "nodes/bag/rosbag_reader.hpp"

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>

#include "nodes/bag/rosbag_check.hpp"
#include "nodes/transport/ros_converters.hpp"
#include "nodes/transport/wire_check.hpp"

namespace holdwatch::nodes::bag {

namespace tr = transport;

namespace {

template <class Ros>
bool typeMatches(const rosbag::ConnectionInfo& c) {
  return c.datatype == ros::message_traits::datatype<Ros>() &&
         c.md5sum == ros::message_traits::md5sum<Ros>();
}
template <class Ros>
std::string expectedMd5() {
  return ros::message_traits::md5sum<Ros>();
}

// The ROS type of each kind and its conversion to the plain message.
template <MessageKind K>
struct RosOf;
template <>
struct RosOf<MessageKind::kImu> {
  using T = sensor_msgs::Imu;
};
template <>
struct RosOf<MessageKind::kFluidPressure> {
  using T = sensor_msgs::FluidPressure;
};
template <>
struct RosOf<MessageKind::kDiagnosticArray> {
  using T = diagnostic_msgs::DiagnosticArray;
};
template <>
struct RosOf<MessageKind::kClock> {
  using T = rosgraph_msgs::Clock;
};
template <>
struct RosOf<MessageKind::kCargoState> {
  using T = holdwatch_msgs::CargoState;
};
template <>
struct RosOf<MessageKind::kCargoForecast> {
  using T = holdwatch_msgs::CargoForecast;
};
template <>
struct RosOf<MessageKind::kStabilityWarning> {
  using T = holdwatch_msgs::StabilityWarning;
};
template <>
struct RosOf<MessageKind::kStabilityAck> {
  using T = holdwatch_msgs::StabilityAck;
};
template <>
struct RosOf<MessageKind::kTruth> {
  using T = holdwatch_msgs::Truth;
};
template <>
struct RosOf<MessageKind::kSceneText> {
  using T = std_msgs::String;
};

template <MessageKind K>
AnyMessage convertAs(const rosbag::MessageInstance& m) {
  using Ros = typename RosOf<K>::T;
  if (m.getDataType() != ros::message_traits::datatype<Ros>()) {
    throw BagError("the message is not a " + std::string(rosTypeName(K)));
  }
  // The bytes are bounds-checked by the definition before roscpp sizes its arrays from them
  // (wire_check.hpp): a damaged array length must not become a gigabyte allocation.
  std::vector<std::uint8_t> bytes(m.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(out);
  const std::string problem =
      tr::rosWireProblem(ros::message_traits::datatype<Ros>(),
                         ros::message_traits::definition<Ros>(), bytes.data(), bytes.size());
  if (!problem.empty())
    throw BagError("the " + std::string(rosTypeName(K)) + " is damaged: " + problem);
  Ros p;
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, p);
  if constexpr (K == MessageKind::kSceneText) {
    return AnyMessage(SceneText{p.data});
  } else {
    return AnyMessage(tr::RosConverter::from_message(p));
  }
}

AnyMessage convert(MessageKind kind, const rosbag::MessageInstance& m) {
  switch (kind) {
    case MessageKind::kImu:
      return convertAs<MessageKind::kImu>(m);
    case MessageKind::kFluidPressure:
      return convertAs<MessageKind::kFluidPressure>(m);
    case MessageKind::kDiagnosticArray:
      return convertAs<MessageKind::kDiagnosticArray>(m);
    case MessageKind::kClock:
      return convertAs<MessageKind::kClock>(m);
    case MessageKind::kCargoState:
      return convertAs<MessageKind::kCargoState>(m);
    case MessageKind::kCargoForecast:
      return convertAs<MessageKind::kCargoForecast>(m);
    case MessageKind::kStabilityWarning:
      return convertAs<MessageKind::kStabilityWarning>(m);
    case MessageKind::kStabilityAck:
      return convertAs<MessageKind::kStabilityAck>(m);
    case MessageKind::kTruth:
      return convertAs<MessageKind::kTruth>(m);
    case MessageKind::kSceneText:
      return convertAs<MessageKind::kSceneText>(m);
  }
  throw BagError("unknown message kind");
}

// Empty when the connection carries the type expected for `kind`, else why not.
std::string typeProblem(MessageKind kind, const rosbag::ConnectionInfo& c) {
  bool ok = false;
  std::string md5;
  switch (kind) {
#define HOLDWATCH_CHECK_KIND(K)                    \
  case MessageKind::K:                             \
    ok = typeMatches<RosOf<MessageKind::K>::T>(c); \
    md5 = expectedMd5<RosOf<MessageKind::K>::T>(); \
    break;
    HOLDWATCH_CHECK_KIND(kImu)
    HOLDWATCH_CHECK_KIND(kFluidPressure)
    HOLDWATCH_CHECK_KIND(kDiagnosticArray)
    HOLDWATCH_CHECK_KIND(kClock)
    HOLDWATCH_CHECK_KIND(kCargoState)
    HOLDWATCH_CHECK_KIND(kCargoForecast)
    HOLDWATCH_CHECK_KIND(kStabilityWarning)
    HOLDWATCH_CHECK_KIND(kStabilityAck)
    HOLDWATCH_CHECK_KIND(kTruth)
    HOLDWATCH_CHECK_KIND(kSceneText)
#undef HOLDWATCH_CHECK_KIND
  }
  if (ok) return {};
  if (c.datatype != rosTypeName(kind)) {
    return "carries " + c.datatype + ", expected " + rosTypeName(kind);
  }
  return "carries a " + c.datatype + " of another definition (md5sum " + c.md5sum + ", expected " +
         md5 + ")";
}

}  // namespace

struct RosBagReader::Impl {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  bool started = false;
  std::map<std::string, std::optional<MessageKind>> kinds;  // by recorded topic
  std::uint64_t index = 0;                                  // messages visited
};

RosBagReader::RosBagReader(const std::string& path, const ReaderOptions& options)
    : path_(path), impl_(std::make_unique<Impl>()), tracker_(options.topic_map) {
  const RosBagLayout layout = checkRosBag(path);
  if (layout.messages == 0) throw BagError(path + ": empty bag: it holds no messages");
  try {
    impl_->bag.open(path, rosbag::bagmode::Read);
    impl_->view = std::make_unique<rosbag::View>(impl_->bag);
  } catch (const rosbag::BagUnindexedException&) {
    throw BagError(path + ": unindexed: the bag was never closed; `rosbag reindex` may recover it");
  } catch (const std::exception& e) {
    throw BagError(path + ": corrupt or truncated bag: " + e.what());
  }
  if (impl_->view->size() == 0) throw BagError(path + ": empty bag: it holds no messages");
  std::map<std::string, TopicSummary> by_topic;
  for (const rosbag::ConnectionInfo* c : impl_->view->getConnections()) {
    const std::string mapped = tracker_.mapped(c->topic);
    const std::optional<MessageKind> kind = expectedKind(mapped);
    const std::string problem = kind ? typeProblem(*kind, *c) : std::string();
    if (!problem.empty()) {
      throw BagError(path + ": topic " + c->topic +
                     (mapped != c->topic ? " (mapped to " + mapped + ")" : std::string()) + " " +
                     problem);
    }
    auto& kinds = impl_->kinds;
    if (kinds.count(c->topic) && kinds[c->topic] != kind) {
      throw BagError(path + ": topic " + c->topic + " is recorded with two message types");
    }
    kinds[c->topic] = kind;
    TopicSummary& s = by_topic[c->topic];
    if (!s.type.empty() && s.type != c->datatype) {
      throw BagError(path + ": topic " + c->topic + " is recorded with two message types (" +
                     s.type + ", " + c->datatype + ")");
    }
    s.topic = c->topic;
    s.mapped = mapped;
    s.type = c->datatype;
    s.holdwatch = kind.has_value();
  }
  // Two recorded topics mapped onto one name would interleave two streams silently.
  std::map<std::string, std::string> mapped_from;
  for (const auto& [topic, s] : by_topic) {
    if (!s.holdwatch) continue;
    auto [it, fresh] = mapped_from.emplace(s.mapped, topic);
    if (!fresh) {
      throw BagError(path + ": topics " + it->second + " and " + topic + " both end up on " +
                     s.mapped);
    }
  }
  try {
    for (auto& [topic, s] : by_topic) {
      rosbag::View v(impl_->bag, rosbag::TopicQuery(topic));
      s.count = v.size();
      topics_.push_back(s);
      if (!s.holdwatch) stats_.skipped_topics[topic] = s.type;
    }
    begin_ns_ = tr::RosConverter::from_message(impl_->view->getBeginTime());
    end_ns_ = tr::RosConverter::from_message(impl_->view->getEndTime());
  } catch (const std::exception& e) {
    throw BagError(path + ": corrupt bag index: " + e.what());
  }
  // The scene text, if recorded, is read up front (it is small and the replay needs it first).
  for (const auto& s : topics_) {
    if (s.holdwatch && expectedKind(s.mapped) == MessageKind::kSceneText) {
      try {
        rosbag::View v(impl_->bag, rosbag::TopicQuery(s.topic));
        for (const rosbag::MessageInstance& m : v) {
          const AnyMessage any = convert(MessageKind::kSceneText, m);
          scene_ = std::get<SceneText>(any).text;
          break;
        }
      } catch (const std::exception& e) {
        throw BagError(path + ": corrupt scene record on " + s.topic + ": " + e.what());
      }
    }
  }
}

RosBagReader::~RosBagReader() = default;

bool RosBagReader::next(BagMessage& out) {
  Impl& d = *impl_;
  try {
    for (;;) {
      if (!d.started) {
        d.it = d.view->begin();
        d.started = true;
      } else {
        ++d.it;
      }
      if (d.it == d.view->end()) return false;
      ++d.index;
      const rosbag::MessageInstance& m = *d.it;
      const std::string& topic = m.getTopic();
      const auto k = d.kinds.find(topic);
      if (k == d.kinds.end() || !k->second) {
        ++stats_.skipped;
        continue;
      }
      BagMessage result;
      result.topic = tracker_.mapped(topic);
      result.time_ns = tr::RosConverter::from_message(m.getTime());
      try {
        result.message = convert(*k->second, m);
      } catch (const std::exception& e) {
        throw BagError(path_ + ": message " + std::to_string(d.index) + " on " + topic + " at " +
                       std::to_string(msg::toSeconds(result.time_ns)) +
                       " s does not decode: " + e.what());
      }
      tracker_.yielded(result, stats_);
      out = std::move(result);
      return true;
    }
  } catch (const BagError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagError(path_ + ": corrupt bag after " + std::to_string(d.index) +
                   " messages: " + e.what());
  }
}

}  // namespace holdwatch::nodes::bag
