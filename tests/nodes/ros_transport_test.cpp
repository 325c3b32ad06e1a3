// ROS 1: converter round trips (struct and serialized bytes) and pub/sub through a real roscore
// started on a free port on 127.0.0.1 (stopped by PID), with the peer in a separate process.
#include "nodes/transport/ros_transport.hpp"

#include <gtest/gtest.h>
#include <ros/init.h>
#include <ros/node_handle.h>
#include <ros/serialization.h>

#include <cstdio>
#include <cstring>
#include <limits>

#include "nodes/transport/ros_converters.hpp"
#include "pubsub_check.hpp"
#include "roundtrip.hpp"
#include "servers.hpp"

// Bytes published as they are under CargoForecast's type name and MD5: what a remote node with
// a broken serializer (or a damaged link) would send.
struct RawForecastBytes {
  std::vector<std::uint8_t> bytes;
};
namespace ros {
namespace message_traits {
template <>
struct MD5Sum<RawForecastBytes> {
  static const char* value() { return MD5Sum<holdwatch_msgs::CargoForecast>::value(); }
  static const char* value(const RawForecastBytes&) { return value(); }
};
template <>
struct DataType<RawForecastBytes> {
  static const char* value() { return DataType<holdwatch_msgs::CargoForecast>::value(); }
  static const char* value(const RawForecastBytes&) { return value(); }
};
template <>
struct Definition<RawForecastBytes> {
  static const char* value() { return Definition<holdwatch_msgs::CargoForecast>::value(); }
  static const char* value(const RawForecastBytes&) { return value(); }
};
}  // namespace message_traits
namespace serialization {
template <>
struct Serializer<RawForecastBytes> {
  template <typename Stream>
  static void write(Stream& s, const RawForecastBytes& m) {
    std::memcpy(s.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(),
                m.bytes.size());
  }
  static std::uint32_t serializedLength(const RawForecastBytes& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};
}  // namespace serialization
}  // namespace ros

namespace msg = holdwatch::nodes::msg;
namespace tr = holdwatch::nodes::transport;
namespace ts = holdwatch::test_support;
using ts::sample;

namespace {
struct RosBytes {
  template <class W>
  W operator()(const W& w) const {
    namespace ser = ros::serialization;
    const std::uint32_t n = ser::serializationLength(w);
    std::vector<std::uint8_t> buf(n);
    ser::OStream os(buf.data(), n);
    ser::serialize(os, w);
    W out;
    ser::IStream is(buf.data(), n);
    ser::deserialize(is, out);
    return out;
  }
};
}  // namespace

TEST(RosConverter, EveryTypeRoundTrips) {
  ts::expectAllRoundTrips<tr::RosConverter>(ts::Identity{});
}

TEST(RosConverter, EveryTypeRoundTripsThroughSerializedBytes) {
  ts::expectAllRoundTrips<tr::RosConverter>(RosBytes{});
}

TEST(RosConverter, FieldsLandWhereTheirNamesSay) {
  const auto f = sample<msg::CargoForecast>(2);
  const auto w = tr::RosConverter::to_message(f);
  EXPECT_EQ(w.heel_angle_p10, f.heel_angle_rad_p10);
  EXPECT_EQ(w.heel_angle_p90, f.heel_angle_rad_p90);
  EXPECT_EQ(w.residual_gz_area_p50, f.residual_gz_area_mrad_p50);
  EXPECT_EQ(w.thresholds.at(1).time_to_crossing_p90, f.thresholds.at(1).time_to_crossing_s_p90);
  const auto imu = tr::RosConverter::to_message(sample<msg::Imu>(1));
  EXPECT_EQ(imu.linear_acceleration.z, sample<msg::Imu>(1).linear_acceleration_m_s2.z);
  EXPECT_EQ(imu.header.stamp.sec, 1700000000u);
  EXPECT_EQ(imu.header.stamp.nsec, 123456790u);
  const auto cs = tr::RosConverter::to_message(sample<msg::CargoState>(1));
  EXPECT_EQ(cs.cog_shift_y, sample<msg::CargoState>(1).cog_shift_y_m);
  EXPECT_EQ(cs.model_health, holdwatch_msgs::CargoState::HEALTH_DEGRADED);
}

TEST(RosConverter, CargoStateEnsembleFieldsLandWhereTheirNamesSay) {
  const auto s = sample<msg::CargoState>(2);
  const auto w = tr::RosConverter::to_message(s);
  ts::expect_ensemble_fields_on_wire(w, s);
  const msg::CargoState back = tr::RosConverter::from_message(w);
  EXPECT_TRUE(back == s) << "every field comes back";
}

TEST(RosConverter, RefusesWhatRosCannotCarry) {
  auto c = sample<msg::Clock>(0);
  c.clock_ns = -1;
  EXPECT_THROW(tr::RosConverter::to_message(c), std::invalid_argument);
  auto f = sample<msg::CargoForecast>(1);
  f.heel_angle_rad_p50.pop_back();
  EXPECT_THROW(tr::RosConverter::to_message(f), std::invalid_argument);
  auto w = tr::RosConverter::to_message(sample<msg::StabilityWarning>(0));
  w.priority = 9;
  EXPECT_THROW(tr::RosConverter::from_message(w), std::invalid_argument);
}

// ros::init binds a process to one master, so the roscore is started once per process, on
// first use, and stopped (kill -INT <pid>) by the environment's TearDown after the last test.
// ctest runs every test in its own process, hence its own roscore.
namespace {
std::unique_ptr<ts::RosCore> g_core;
std::unique_ptr<tr::RosTransport> g_transport;

class RosCoreEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    g_transport.reset();
    g_core.reset();
  }
};
const auto* const g_env = ::testing::AddGlobalTestEnvironment(new RosCoreEnvironment);
}  // namespace

class RosPubSub : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!g_core) {
      g_core = std::make_unique<ts::RosCore>();
      g_core->exportToThisProcess();
      tr::RosOptions o;
      o.node_name = "holdwatch_test";
      o.master_uri = g_core->masterUri();
      g_transport = std::make_unique<tr::RosTransport>(o);
    }
    launch_.transport_args = {"--transport", "ros", "--ros-master", g_core->masterUri()};
    launch_.env = g_core->env();
    launch_.log_dir = log_dir_.path();
  }
  tr::RosTransport& transport() { return *g_transport; }
  ts::TempDir log_dir_;
  ts::PeerLaunch launch_;
};

TEST_F(RosPubSub, EveryMessageTypeCrossesIntact) {
  EXPECT_TRUE(ts::allTypesCross(transport(), launch_));
}

TEST_F(RosPubSub, ThousandImuMessagesOnTheReliablePathArriveInOrder) {
  double seconds = 0;
  EXPECT_TRUE(ts::reliableImuStream(transport(), launch_, 1000, &seconds));
  std::printf("ros: 1000 IMU messages received in %.4f s\n", seconds);
}

// A remote publisher's damaged bytes (an array count the message cannot hold) are refused
// before roscpp sizes the array from them, counted with their reason, and the next good message
// still arrives.
TEST_F(RosPubSub, DamagedBytesAreRefusedAndCounted) {
  const std::string topic = "/test/raw_forecast";
  std::vector<msg::CargoForecast> got;
  transport().subscribe<msg::CargoForecast>(topic,
                                            [&](const msg::CargoForecast& f) { got.push_back(f); });
  ros::NodeHandle nh;
  ros::Publisher raw = nh.advertise<RawForecastBytes>(topic, 100);
  const auto wire = tr::RosConverter::to_message(sample<msg::CargoForecast>(2));
  RawForecastBytes good;
  good.bytes.resize(ros::serialization::serializationLength(wire));
  ros::serialization::OStream os(good.bytes.data(), static_cast<std::uint32_t>(good.bytes.size()));
  ros::serialization::serialize(os, wire);
  for (int i = 0; i < 250 && got.empty(); ++i) {
    raw.publish(good);
    transport().spinFor(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(got.empty()) << "no message from the raw publisher";
  transport().spinFor(std::chrono::milliseconds(100));
  got.clear();
  const std::uint64_t rejected_before = transport().stats().rejected;

  RawForecastBytes damaged = good;  // the times count follows the header and the horizon
  const std::size_t at = ros::serialization::serializationLength(wire.header) + 8;
  const std::uint32_t huge = 0x7fffffffu;
  std::memcpy(&damaged.bytes[at], &huge, 4);
  raw.publish(damaged);
  raw.publish(good);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    transport().spinFor(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].times_s, sample<msg::CargoForecast>(2).times_s);
  const tr::TransportStats s = transport().stats();
  EXPECT_EQ(s.rejected - rejected_before, 1u);
  EXPECT_NE(s.last_rejection.find(topic + ": times: 2147483647 elements of float64"),
            std::string::npos)
      << s.last_rejection;
  raw.shutdown();
}

TEST(RosTransport, RefusesToStartWithoutMaster) {
  if (ros::isInitialized()) GTEST_SKIP() << "ROS already initialised in this process";
  tr::RosOptions o;
  o.master_uri = "http://127.0.0.1:" + std::to_string(ts::freeTcpPort());
  o.master_timeout = std::chrono::milliseconds(300);
  EXPECT_THROW(tr::RosTransport t(o), std::runtime_error);
}
