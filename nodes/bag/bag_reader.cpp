#include "nodes/bag/bag_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#ifdef HOLDWATCH_BAG_HAVE_LCM
#include "nodes/bag/lcm_log.hpp"
#endif
#include "nodes/bag/rosbag_reader.hpp"

namespace holdwatch::nodes::bag {

std::string TopicTracker::mapped(const std::string& recorded) const {
  const auto it = map_.find(recorded);
  return it == map_.end() ? recorded : it->second;
}

void TopicTracker::yielded(BagMessage& out, ReadStats& stats) {
  out.stamp_ns = stampOf(out.message);
  out.stamp_went_back = false;
  if (kindOf(out.message) != MessageKind::kSceneText) {
    auto [it, fresh] = last_stamp_.emplace(out.topic, out.stamp_ns);
    if (!fresh) {
      if (out.stamp_ns < it->second) {
        out.stamp_went_back = true;
        ++stats.stamps_went_back;
      } else {
        it->second = out.stamp_ns;
      }
    }
  }
  ++stats.messages;
  ++stats.per_topic[out.topic];
}

std::unique_ptr<BagReader> openRecording(const std::string& path, const ReaderOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BagError(path + ": cannot open: " + std::strerror(errno));
  char head[13] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 0) throw BagError(path + ": empty file (0 bytes), not a recording");
  if (got >= 4) {
    const auto* u = reinterpret_cast<const unsigned char*>(head);
    const std::uint32_t word = (static_cast<std::uint32_t>(u[0]) << 24) |
                               (static_cast<std::uint32_t>(u[1]) << 16) |
                               (static_cast<std::uint32_t>(u[2]) << 8) | u[3];
    if (word == 0xEDA1DA01u) {
#ifdef HOLDWATCH_BAG_HAVE_LCM
      return std::make_unique<LcmLogReader>(path, options);
#else
      throw BagError(path + ": an LCM log, but this build has no LCM support");
#endif
    }
  }
  if (got >= 8 && std::string(head, 8) == "#ROSBAG ") {
    return std::make_unique<RosBagReader>(path, options);  // checks the version itself
  }
  std::string shown;
  for (std::size_t i = 0; i < got && i < 8; ++i) {
    const unsigned char c = static_cast<unsigned char>(head[i]);
    char hex[4];
    std::snprintf(hex, sizeof hex, "%02x", c);
    shown += (i ? " " : "") + std::string(hex);
  }
  throw BagError(path + ": not a ROS bag or an LCM log (it starts with bytes " + shown + ")");
}

std::vector<BagMessage> readAll(BagReader& reader) {
  std::vector<BagMessage> out;
  BagMessage m;
  while (reader.next(m)) out.push_back(std::move(m));
  return out;
}

}  // namespace holdwatch::nodes::bag
