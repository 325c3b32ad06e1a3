// The bounds checks run before roscpp / lcm-gen decode a recorded message (wire_check.hpp):
// every well-formed message passes, every cut-short one is refused, and a damaged array count
// is refused by name instead of becoming a huge allocation, also through the bag readers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <cstring>

#ifdef HOLDWATCH_BAG_HAVE_LCM
#include <lcm/lcm-cpp.hpp>

#include "nodes/transport/lcm_converters.hpp"
#endif
#include "bag_test_util.hpp"
#include "nodes/bag/bag_reader.hpp"
#include "nodes/bag/rosbag_writer.hpp"
#include "nodes/transport/ros_converters.hpp"
#include "nodes/transport/wire_check.hpp"
#include "process.hpp"

namespace holdwatch::bag_test {
namespace {

using ::testing::HasSubstr;
namespace tr = holdwatch::nodes::transport;

template <class Ros>
std::vector<std::uint8_t> rosBytes(const Ros& m) {
  std::vector<std::uint8_t> out(ros::serialization::serializationLength(m));
  ros::serialization::OStream s(out.data(), static_cast<std::uint32_t>(out.size()));
  ros::serialization::serialize(s, m);
  return out;
}

template <class Ros>
std::string rosProblem(const std::vector<std::uint8_t>& bytes, std::size_t size) {
  return tr::rosWireProblem(ros::message_traits::datatype<Ros>(),
                            ros::message_traits::definition<Ros>(), bytes.data(), size);
}

template <class Plain>
void expectRosWholeAndCut(int i) {
  using Ros = decltype(tr::RosConverter::to_message(std::declval<Plain>()));
  const auto bytes = rosBytes(tr::RosConverter::to_message(ts::sample<Plain>(i)));
  EXPECT_EQ(rosProblem<Ros>(bytes, bytes.size()), "")
      << ros::message_traits::datatype<Ros>() << " " << i;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_NE(rosProblem<Ros>(bytes, n), "")
        << ros::message_traits::datatype<Ros>() << " cut to " << n;
  }
}

TEST(WireCheck, RosMessagesPassWholeAndFailCutShort) {
  for (int i : {0, 1, 3}) {
    expectRosWholeAndCut<m::Imu>(i);
    expectRosWholeAndCut<m::FluidPressure>(i);
    expectRosWholeAndCut<m::DiagnosticArray>(i);
    expectRosWholeAndCut<m::Clock>(i);
    expectRosWholeAndCut<m::CargoState>(i);
    expectRosWholeAndCut<m::CargoForecast>(i);
    expectRosWholeAndCut<m::StabilityWarning>(i);
    expectRosWholeAndCut<m::StabilityAck>(i);
    expectRosWholeAndCut<m::Truth>(i);
  }
}

// Offset of the first variable-length array count of a CargoForecast: after the header and the
// horizon.
std::size_t forecastTimesCountAt(const holdwatch_msgs::CargoForecast& f) {
  return ros::serialization::serializationLength(f.header) + 8;
}

TEST(WireCheck, RosHugeArrayCountIsRefusedByName) {
  const auto f = tr::RosConverter::to_message(ts::sample<m::CargoForecast>(2));
  auto bytes = rosBytes(f);
  const std::size_t at = forecastTimesCountAt(f);
  const std::uint32_t huge = 0x7fffffffu;
  std::memcpy(&bytes[at], &huge, 4);  // little-endian host, as ROS
  const std::string p = rosProblem<holdwatch_msgs::CargoForecast>(bytes, bytes.size());
  EXPECT_THAT(p, HasSubstr("times: 2147483647 elements of float64"));
  // Nested: the values of a diagnostic status.
  const auto d = tr::RosConverter::to_message(ts::sample<m::DiagnosticArray>(2));
  ASSERT_FALSE(d.status.empty());
  auto dbytes = rosBytes(d);
  diagnostic_msgs::DiagnosticStatus s0 = d.status[0];
  const std::size_t values_at = ros::serialization::serializationLength(d.header) + 4 +
                                ros::serialization::serializationLength(s0) -
                                ros::serialization::serializationLength(s0.values);
  std::memcpy(&dbytes[values_at], &huge, 4);
  EXPECT_THAT(rosProblem<diagnostic_msgs::DiagnosticArray>(dbytes, dbytes.size()),
              HasSubstr("status[0].values: 2147483647 elements of diagnostic_msgs/KeyValue"));
}

TEST(WireCheck, AnArrayCountDamagedInAnUncompressedBagIsAClearError) {
  test_support::TempDir dir;
  const std::string path = dir.path() + "/forecast.bag";
  const m::CargoForecast plain = stamped<m::CargoForecast>(2, 2000000000);
  {
    b::RosBagWriter w(path, {b::Compression::kNone, 16 * 1024});
    w.write("/cargo/forecast", plain);
    w.close();
  }
  const auto f = tr::RosConverter::to_message(plain);
  const auto msg = rosBytes(f);
  std::string file = fileBytes(path);
  const std::size_t found = file.find(std::string(msg.begin(), msg.end()));
  ASSERT_NE(found, std::string::npos);
  const std::uint32_t huge = 0xfffffff0u;
  std::memcpy(&file[found + forecastTimesCountAt(f)], &huge, 4);
  writeBytes(path, file);
  try {
    auto r = b::openRecording(path);
    readAll(*r);
    FAIL() << "read a damaged forecast";
  } catch (const b::BagError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("does not decode: the holdwatch_msgs/CargoForecast is damaged: times: "
                          "4294967280 elements of float64"));
  }
}

#ifdef HOLDWATCH_BAG_HAVE_LCM
template <class Plain>
void expectLcmWholeAndCut(int i) {
  auto l = tr::LcmConverter::to_message(ts::sample<Plain>(i));
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(l.getEncodedSize()));
  ASSERT_EQ(l.encode(bytes.data(), 0, l.getEncodedSize()), l.getEncodedSize());
  EXPECT_EQ(tr::lcmWireProblem(l.getTypeName(), bytes.data(), bytes.size()), "")
      << l.getTypeName() << " " << i;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_NE(tr::lcmWireProblem(l.getTypeName(), bytes.data(), n), "")
        << l.getTypeName() << " cut to " << n;
  }
}

TEST(WireCheck, LcmMessagesPassWholeAndFailCutShort) {
  for (int i : {0, 1, 3}) {
    expectLcmWholeAndCut<m::Imu>(i);
    expectLcmWholeAndCut<m::FluidPressure>(i);
    expectLcmWholeAndCut<m::DiagnosticArray>(i);
    expectLcmWholeAndCut<m::Clock>(i);
    expectLcmWholeAndCut<m::CargoState>(i);
    expectLcmWholeAndCut<m::CargoForecast>(i);
    expectLcmWholeAndCut<m::StabilityWarning>(i);
    expectLcmWholeAndCut<m::StabilityAck>(i);
    expectLcmWholeAndCut<m::Truth>(i);
  }
}

TEST(WireCheck, AnArrayCountDamagedInAnLcmLogIsAClearError) {
  test_support::TempDir dir;
  const std::string path = dir.path() + "/forecast.lcmlog";
  auto l = tr::LcmConverter::to_message(stamped<m::CargoForecast>(2, 2000000000));
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(l.getEncodedSize()));
  l.encode(buf.data(), 0, l.getEncodedSize());
  // n_times follows the fingerprint, the header (seq, stamp, frame_id) and the horizon.
  const std::size_t at = 8 + 4 + 8 + 4 + l.header.frame_id.size() + 1 + 8;
  for (const auto& [value, expected] :
       {std::pair<std::uint32_t, std::string>{0x7fffffffu,
                                              "is damaged: times: 2147483647 elements of double"},
        std::pair<std::uint32_t, std::string>{
            0x80000000u, "is damaged: times: size field n_times is negative"}}) {
    std::vector<std::uint8_t> bad = buf;
    for (int k = 0; k < 4; ++k)
      bad[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(value >> (24 - 8 * k));
    {
      lcm::LogFile log(path, "w");
      lcm::LogEvent e;
      e.eventnum = 0;
      e.timestamp = 2000000;
      e.channel = "/cargo/forecast";
      e.datalen = static_cast<std::int32_t>(bad.size());
      e.data = bad.data();
      log.writeEvent(&e);
    }
    try {
      auto r = b::openRecording(path);
      readAll(*r);
      ADD_FAILURE() << "read a damaged forecast";
    } catch (const b::BagError& e) {
      EXPECT_THAT(e.what(), HasSubstr(expected));
    }
  }
}
#endif

}  // namespace
}  // namespace holdwatch::bag_test
