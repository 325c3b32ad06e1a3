#include "nodes/bag/rosbag_writer.hpp"

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <optional>

#include "nodes/transport/ros_converters.hpp"

namespace holdwatch::nodes::bag {

namespace tr = transport;

struct RosBagWriter::Impl {
  rosbag::Bag bag;
  std::string partial;
  std::optional<std::string> pending_scene;
  bool open = false;
};

namespace {
ros::Time recordTime(msg::TimeNs t_ns) {
  // rosbag refuses times below ros::TIME_MIN (1 ns); negative stamps are refused by the
  // converter anyway.
  return tr::RosConverter::to_message(std::max<msg::TimeNs>(t_ns, 1));
}
}  // namespace

RosBagWriter::RosBagWriter(const std::string& path, const RosBagWriterOptions& options)
    : path_(path), impl_(std::make_unique<Impl>()) {
  impl_->partial = partialPath(path);
  try {
    impl_->bag.open(impl_->partial, rosbag::bagmode::Write);
    switch (options.compression) {
      case Compression::kNone:
        impl_->bag.setCompression(rosbag::compression::Uncompressed);
        break;
      case Compression::kLz4:
        impl_->bag.setCompression(rosbag::compression::LZ4);
        break;
      case Compression::kBz2:
        impl_->bag.setCompression(rosbag::compression::BZ2);
        break;
    }
    impl_->bag.setChunkThreshold(options.chunk_threshold_bytes);
    impl_->open = true;
  } catch (const std::exception& e) {
    removeQuietly(impl_->partial);
    throw BagError(path + ": cannot open for writing: " + e.what());
  }
}

RosBagWriter::~RosBagWriter() {
  if (impl_->open) {
    try {
      impl_->bag.close();
    } catch (...) {
    }
    removeQuietly(impl_->partial);
  }
}

template <class M>
void RosBagWriter::writeT(const std::string& topic, const M& m) {
  if (!impl_->open) throw BagError(path_ + ": write after close");
  const msg::TimeNs stamp = stampOf(AnyMessage(m));
  try {
    const auto ros_msg = tr::RosConverter::to_message(m);
    const ros::Time t = recordTime(stamp);
    if (impl_->pending_scene) {
      std_msgs::String s;
      s.data = *impl_->pending_scene;
      impl_->pending_scene.reset();
      impl_->bag.write(kSceneTopic, t, s);
      ++count_;
    }
    impl_->bag.write(topic, t, ros_msg);
    ++count_;
  } catch (const std::exception& e) {
    throw BagError(path_ + ": cannot write a " + kindName(kindOf(AnyMessage(m))) + " on " + topic +
                   ": " + e.what());
  }
}

#define HOLDWATCH_ROSBAG_WRITE_DEF(T)                                   \
  void RosBagWriter::write(const std::string& topic, const msg::T& m) { \
    writeT(topic, m);                                                   \
  }
HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_ROSBAG_WRITE_DEF)
#undef HOLDWATCH_ROSBAG_WRITE_DEF

void RosBagWriter::writeScene(const std::string& scene_text) {
  if (!impl_->open) throw BagError(path_ + ": write after close");
  if (count_ > 0) {
    throw BagError(path_ + ": the scene text must be written before the first message");
  }
  impl_->pending_scene = scene_text;
}

void RosBagWriter::close() {
  if (!impl_->open) return;
  try {
    if (impl_->pending_scene) {
      std_msgs::String s;
      s.data = *impl_->pending_scene;
      impl_->pending_scene.reset();
      impl_->bag.write(kSceneTopic, recordTime(1), s);
      ++count_;
    }
    impl_->bag.close();
  } catch (const std::exception& e) {
    impl_->open = false;
    removeQuietly(impl_->partial);
    throw BagError(path_ + ": cannot finish the bag: " + e.what());
  }
  impl_->open = false;
  try {
    commitFile(impl_->partial, path_);
  } catch (...) {
    removeQuietly(impl_->partial);
    throw;
  }
}

}  // namespace holdwatch::nodes::bag
