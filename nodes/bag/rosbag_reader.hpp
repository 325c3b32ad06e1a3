// A BagReader over a ROS 1 bag (format 2.0, any compression) through the rosbag C++ API (no
// master). Before rosbag sees the file, checkRosBag() (rosbag_check.hpp) walks its whole
// structure: rosbag itself crashes on some damaged bags, and a cut-short file is reported as
// truncated (with the sizes) rather than as whatever rosbag trips over.
// Every connection on a holdwatch topic must carry the expected ROS type with the md5sum this
// build knows; foreign connection headers (callerid, latching, ...) are fine.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nodes/bag/bag_reader.hpp"

namespace holdwatch::nodes::bag {

class RosBagReader final : public BagReader {
 public:
  explicit RosBagReader(const std::string& path, const ReaderOptions& options = {});
  ~RosBagReader() override;

  bool next(BagMessage& out) override;
  const std::optional<std::string>& sceneText() const override { return scene_; }
  std::vector<TopicSummary> topics() const override { return topics_; }
  const ReadStats& stats() const override { return stats_; }
  const std::string& path() const override { return path_; }
  std::string format() const override { return "rosbag"; }

  msg::TimeNs beginTime() const override { return begin_ns_; }  // from the index
  msg::TimeNs endTime() const override { return end_ns_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
  TopicTracker tracker_;
  std::optional<std::string> scene_;
  std::vector<TopicSummary> topics_;
  ReadStats stats_;
  msg::TimeNs begin_ns_ = 0, end_ns_ = 0;
};

}  // namespace holdwatch::nodes::bag
