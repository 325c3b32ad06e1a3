#include "nodes/bag/lcm_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <limits>
#include <map>

#include "nodes/transport/convert_common.hpp"
#include "nodes/transport/lcm_converters.hpp"
#include "nodes/transport/wire_check.hpp"

namespace holdwatch::nodes::bag {

namespace tr = transport;

// ---------------------------------------------------------------- writer

struct LcmLogWriter::Impl {
  std::string partial;
  std::unique_ptr<lcm::LogFile> log;
  std::optional<std::string> pending_scene;
};

LcmLogWriter::LcmLogWriter(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  impl_->partial = partialPath(path);
  impl_->log = std::make_unique<lcm::LogFile>(impl_->partial, "w");
  if (!impl_->log->good()) {
    const int err = errno;
    impl_->log.reset();
    removeQuietly(impl_->partial);
    throw BagError(path + ": cannot open for writing: " + std::strerror(err));
  }
}

LcmLogWriter::~LcmLogWriter() {
  if (impl_->log) {
    impl_->log.reset();
    removeQuietly(impl_->partial);
  }
}

void LcmLogWriter::writeEvent(const std::string& channel, msg::TimeNs stamp_ns, const void* data,
                              std::size_t size) {
  lcm::LogEvent e;
  e.eventnum = static_cast<std::int64_t>(count_);
  e.timestamp = std::max<msg::TimeNs>(stamp_ns, 0) / 1000;
  e.channel = channel;
  e.datalen = tr::convert::wire_length(size);
  e.data = const_cast<void*>(data);  // LogEvent's field is not const; writeEvent only reads it
  if (impl_->log->writeEvent(&e) != 0) {
    const int err = errno;
    throw BagError(path_ + ": cannot write an event on " + channel + ": " + std::strerror(err));
  }
  ++count_;
}

template <class M>
void LcmLogWriter::writeT(const std::string& topic, const M& m) {
  if (!impl_->log) throw BagError(path_ + ": write after close");
  const msg::TimeNs stamp = stampOf(AnyMessage(m));
  std::vector<std::uint8_t> buf;
  try {
    auto l = tr::LcmConverter::to_message(m);
    const int n = l.getEncodedSize();
    buf.resize(static_cast<std::size_t>(n));
    if (l.encode(buf.data(), 0, n) != n) throw BagError("encoding failed");
  } catch (const std::exception& e) {
    throw BagError(path_ + ": cannot write a " + kindName(kindOf(AnyMessage(m))) + " on " + topic +
                   ": " + e.what());
  }
  if (impl_->pending_scene) {
    const std::string text = std::move(*impl_->pending_scene);
    impl_->pending_scene.reset();
    writeEvent(kSceneTopic, stamp, text.data(), text.size());
  }
  writeEvent(topic, stamp, buf.data(), buf.size());
}

#define HOLDWATCH_LCMLOG_WRITE_DEF(T)                                   \
  void LcmLogWriter::write(const std::string& topic, const msg::T& m) { \
    writeT(topic, m);                                                   \
  }
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_LCMLOG_WRITE_DEF)
#undef HOLDWATCH_LCMLOG_WRITE_DEF

void LcmLogWriter::writeScene(const std::string& scene_text) {
  if (!impl_->log) throw BagError(path_ + ": write after close");
  if (count_ > 0)
    throw BagError(path_ + ": the scene text must be written before the first message");
  impl_->pending_scene = scene_text;
}

void LcmLogWriter::close() {
  if (!impl_->log) return;
  if (impl_->pending_scene) {
    const std::string text = std::move(*impl_->pending_scene);
    impl_->pending_scene.reset();
    writeEvent(kSceneTopic, 0, text.data(), text.size());
  }
  FILE* f = impl_->log->getFilePtr();
  const bool flushed = f && std::fflush(f) == 0 && !std::ferror(f);
  const int err = errno;
  impl_->log.reset();
  if (!flushed) {
    removeQuietly(impl_->partial);
    throw BagError(path_ + ": cannot finish the log: " + std::strerror(err));
  }
  try {
    commitFile(impl_->partial, path_);
  } catch (...) {
    removeQuietly(impl_->partial);
    throw;
  }
}

// ---------------------------------------------------------------- reader

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}
std::uint64_t be64(const std::uint8_t* p) {
  return (static_cast<std::uint64_t>(be32(p)) << 32) | be32(p + 4);
}

template <MessageKind K>
struct LcmOf;
template <>
struct LcmOf<MessageKind::kImu> {
  using T = holdwatch_lcm::Imu;
};
template <>
struct LcmOf<MessageKind::kFluidPressure> {
  using T = holdwatch_lcm::FluidPressure;
};
template <>
struct LcmOf<MessageKind::kDiagnosticArray> {
  using T = holdwatch_lcm::DiagnosticArray;
};
template <>
struct LcmOf<MessageKind::kClock> {
  using T = holdwatch_lcm::Clock;
};
template <>
struct LcmOf<MessageKind::kCargoState> {
  using T = holdwatch_lcm::CargoState;
};
template <>
struct LcmOf<MessageKind::kCargoForecast> {
  using T = holdwatch_lcm::CargoForecast;
};
template <>
struct LcmOf<MessageKind::kStabilityWarning> {
  using T = holdwatch_lcm::StabilityWarning;
};
template <>
struct LcmOf<MessageKind::kStabilityAck> {
  using T = holdwatch_lcm::StabilityAck;
};
template <>
struct LcmOf<MessageKind::kTruth> {
  using T = holdwatch_lcm::Truth;
};

template <MessageKind K>
AnyMessage decodeAs(const std::vector<std::uint8_t>& data) {
  using L = typename LcmOf<K>::T;
  // lcm-gen's decoder sizes arrays from counts on the wire before it checks the bytes left.
  const std::string problem = tr::lcmWireProblem(L::getTypeName(), data.data(), data.size());
  if (!problem.empty()) {
    throw BagError(std::string("the holdwatch_lcm::") + L::getTypeName() +
                   " is damaged: " + problem);
  }
  L l;
  const int n = static_cast<int>(data.size());
  if (l.decode(data.data(), 0, n) != n) {
    throw BagError(std::string("the data is not a whole holdwatch_lcm::") + L::getTypeName());
  }
  return AnyMessage(tr::LcmConverter::from_message(l));
}

AnyMessage decode(MessageKind kind, const std::vector<std::uint8_t>& data) {
  switch (kind) {
    case MessageKind::kImu:
      return decodeAs<MessageKind::kImu>(data);
    case MessageKind::kFluidPressure:
      return decodeAs<MessageKind::kFluidPressure>(data);
    case MessageKind::kDiagnosticArray:
      return decodeAs<MessageKind::kDiagnosticArray>(data);
    case MessageKind::kClock:
      return decodeAs<MessageKind::kClock>(data);
    case MessageKind::kCargoState:
      return decodeAs<MessageKind::kCargoState>(data);
    case MessageKind::kCargoForecast:
      return decodeAs<MessageKind::kCargoForecast>(data);
    case MessageKind::kStabilityWarning:
      return decodeAs<MessageKind::kStabilityWarning>(data);
    case MessageKind::kStabilityAck:
      return decodeAs<MessageKind::kStabilityAck>(data);
    case MessageKind::kTruth:
      return decodeAs<MessageKind::kTruth>(data);
    case MessageKind::kSceneText:
      return AnyMessage(SceneText{std::string(data.begin(), data.end())});
  }
  throw BagError("unknown message kind");
}

// The LCM type name and fingerprint expected for a kind (SceneText: raw bytes, none).
std::pair<std::string, std::int64_t> lcmType(MessageKind kind) {
  switch (kind) {
#define HOLDWATCH_LCM_TYPE(K)                                                        \
  case MessageKind::K:                                                               \
    return {std::string("holdwatch_lcm/") + LcmOf<MessageKind::K>::T::getTypeName(), \
            LcmOf<MessageKind::K>::T::getHash()};
    HOLDWATCH_LCM_TYPE(kImu)
    HOLDWATCH_LCM_TYPE(kFluidPressure)
    HOLDWATCH_LCM_TYPE(kDiagnosticArray)
    HOLDWATCH_LCM_TYPE(kClock)
    HOLDWATCH_LCM_TYPE(kCargoState)
    HOLDWATCH_LCM_TYPE(kCargoForecast)
    HOLDWATCH_LCM_TYPE(kStabilityWarning)
    HOLDWATCH_LCM_TYPE(kStabilityAck)
    HOLDWATCH_LCM_TYPE(kTruth)
#undef HOLDWATCH_LCM_TYPE
    case MessageKind::kSceneText:
      return {"raw UTF-8 text", 0};
  }
  return {"?", 0};
}

}  // namespace

bool LcmLogReader::readEvent(std::ifstream& in, Event& e) {
  if (offset_ == size_) return false;
  const std::uint64_t start = offset_;
  auto cut = [&](const char* where) {
    return BagError(path_ + ": truncated: the log ends inside event " + std::to_string(events_) +
                    " (" + where + ", event starts at byte " + std::to_string(start) + " of " +
                    std::to_string(size_) + ")");
  };
  std::uint8_t head[28];
  if (size_ - offset_ < sizeof head) throw cut("its header");
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) throw cut("its header");
  offset_ += sizeof head;
  if (be32(head) != kLcmLogSyncWord) {
    throw BagError(path_ + ": corrupt: no sync word at byte " + std::to_string(start) + " (event " +
                   std::to_string(events_) + ")");
  }
  e.number = static_cast<std::int64_t>(be64(head + 4));
  e.timestamp_us = static_cast<std::int64_t>(be64(head + 12));
  const std::uint32_t channel_len = be32(head + 20), data_len = be32(head + 24);
  // A timestamp must fit msg::TimeNs once in nanoseconds.
  constexpr std::int64_t kMaxTimestampUs = std::numeric_limits<std::int64_t>::max() / 1000;
  if (channel_len == 0 || channel_len > 255 || e.timestamp_us < 0 ||
      e.timestamp_us > kMaxTimestampUs || data_len > (1u << 30)) {
    throw BagError(path_ + ": corrupt: event " + std::to_string(events_) + " at byte " +
                   std::to_string(start) + " has an impossible header (channel length " +
                   std::to_string(channel_len) + ", data length " + std::to_string(data_len) +
                   ", timestamp " + std::to_string(e.timestamp_us) + " us)");
  }
  if (size_ - offset_ < static_cast<std::uint64_t>(channel_len) + data_len) {
    throw cut("its channel name or data");
  }
  e.channel.resize(channel_len);
  e.data.resize(data_len);
  in.read(&e.channel[0], channel_len);
  if (data_len > 0) in.read(reinterpret_cast<char*>(e.data.data()), data_len);
  if (!in) throw cut("its data");
  offset_ += channel_len + data_len;
  for (char c : e.channel) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) {
      throw BagError(path_ + ": corrupt: event " + std::to_string(events_) + " at byte " +
                     std::to_string(start) + " has a channel name that is not text");
    }
  }
  ++events_;
  return true;
}

LcmLogReader::LcmLogReader(const std::string& path, const ReaderOptions& options)
    : path_(path), tracker_(options.topic_map) {
  in_.open(path, std::ios::binary | std::ios::ate);
  if (!in_) throw BagError(path + ": cannot open: " + std::strerror(errno));
  size_ = static_cast<std::uint64_t>(in_.tellg());
  if (size_ == 0) throw BagError(path + ": empty file (0 bytes), not an LCM log");
  in_.seekg(0);
  // Scan: structure, fingerprints, counts and the scene.
  std::map<std::string, TopicSummary> by_topic;
  std::map<std::string, std::string> mapped_from;
  Event e;
  bool first = true;
  while (readEvent(in_, e)) {
    const msg::TimeNs t = e.timestamp_us * 1000;
    begin_ns_ = first ? t : std::min(begin_ns_, t);
    end_ns_ = first ? t : std::max(end_ns_, t);
    first = false;
    auto k = kinds_.find(e.channel);
    if (k == kinds_.end()) {
      const std::string mapped = tracker_.mapped(e.channel);
      k = kinds_.emplace(e.channel, expectedKind(mapped)).first;
      TopicSummary& s = by_topic[e.channel];
      s.topic = e.channel;
      s.mapped = mapped;
      s.holdwatch = k->second.has_value();
      s.type = k->second ? lcmType(*k->second).first : "unknown";
      if (s.holdwatch) {
        auto [it, fresh] = mapped_from.emplace(mapped, e.channel);
        if (!fresh) {
          throw BagError(path + ": channels " + it->second + " and " + e.channel +
                         " both end up on " + mapped);
        }
      }
    }
    ++by_topic[e.channel].count;
    if (!k->second) continue;
    const auto [type_name, hash] = lcmType(*k->second);
    if (*k->second == MessageKind::kSceneText) {
      if (!scene_) scene_ = std::string(e.data.begin(), e.data.end());
      continue;
    }
    if (e.data.size() < 8 || static_cast<std::int64_t>(be64(e.data.data())) != hash) {
      const std::string mapped = tracker_.mapped(e.channel);
      throw BagError(path + ": channel " + e.channel +
                     (mapped != e.channel ? " (mapped to " + mapped + ")" : std::string()) +
                     " carries data that is not a " + type_name + " (event " +
                     std::to_string(events_ - 1) + ", type fingerprint differs)");
    }
  }
  if (events_ == 0) throw BagError(path + ": empty log: it holds no events");
  for (auto& [topic, s] : by_topic) {
    topics_.push_back(s);
    if (!s.holdwatch) stats_.skipped_topics[topic] = s.type;
  }
  in_.clear();
  in_.seekg(0);
  offset_ = 0;
  events_ = 0;
}

LcmLogReader::~LcmLogReader() = default;

bool LcmLogReader::next(BagMessage& out) {
  Event e;
  while (readEvent(in_, e)) {
    const auto k = kinds_.find(e.channel);
    if (k == kinds_.end() || !k->second) {
      ++stats_.skipped;
      continue;
    }
    BagMessage result;
    result.topic = tracker_.mapped(e.channel);
    result.time_ns = e.timestamp_us * 1000;
    try {
      result.message = decode(*k->second, e.data);
    } catch (const std::exception& ex) {
      throw BagError(path_ + ": event " + std::to_string(events_ - 1) + " on " + e.channel +
                     " does not decode: " + ex.what());
    }
    tracker_.yielded(result, stats_);
    out = std::move(result);
    return true;
  }
  return false;
}

}  // namespace holdwatch::nodes::bag
