// Fast DDS: converter round trips (struct and CDR bytes) and pub/sub between two participants
// in separate processes, loopback only (SHM + UDPv4 127.0.0.1, or UDPv4 only, or the XML
// profile in launch_configs/dds/), on a domain id chosen from the PID to keep parallel tests
// apart.
#include "nodes/transport/dds_transport.hpp"

#include <gtest/gtest.h>
#include <holdwatchPubSubTypes.h>
#include <unistd.h>

#include <cstdio>

#include "nodes/transport/dds_converters.hpp"
#include "pubsub_check.hpp"
#include "roundtrip.hpp"
#include "servers.hpp"

namespace msg = holdwatch::nodes::msg;
namespace tr = holdwatch::nodes::transport;
namespace ts = holdwatch::test_support;
using ts::sample;

namespace {
template <class W>
struct PubSubOf;
#define HOLDWATCH_PUBSUB(NS, T)                    \
  template <>                                      \
  struct PubSubOf<holdwatch_dds::NS::T> {          \
    using type = holdwatch_dds::NS::T##PubSubType; \
  };
HOLDWATCH_PUBSUB(sensor_msgs, Imu)
HOLDWATCH_PUBSUB(sensor_msgs, FluidPressure)
HOLDWATCH_PUBSUB(diagnostic_msgs, DiagnosticArray)
HOLDWATCH_PUBSUB(rosgraph_msgs, Clock)
HOLDWATCH_PUBSUB(holdwatch_msgs, CargoState)
HOLDWATCH_PUBSUB(holdwatch_msgs, CargoForecast)
HOLDWATCH_PUBSUB(holdwatch_msgs, StabilityWarning)
HOLDWATCH_PUBSUB(holdwatch_msgs, StabilityAck)
HOLDWATCH_PUBSUB(holdwatch_msgs, Truth)
#undef HOLDWATCH_PUBSUB

struct CdrBytes {
  template <class W>
  W operator()(const W& w) const {
    typename PubSubOf<W>::type type;
    W copy = w;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
    EXPECT_TRUE(type.serialize(&copy, &payload));
    W out;
    EXPECT_TRUE(type.deserialize(&payload, &out));
    return out;
  }
};

int testDomain() {
  return 1 + static_cast<int>(getpid() % 200);
}
}  // namespace

TEST(DdsConverter, EveryTypeRoundTrips) {
  ts::expectAllRoundTrips<tr::DdsConverter>(ts::Identity{});
}

TEST(DdsConverter, EveryTypeRoundTripsThroughCdrBytes) {
  ts::expectAllRoundTrips<tr::DdsConverter>(CdrBytes{});
}

TEST(DdsConverter, FieldsLandWhereTheirNamesSay) {
  const auto f = sample<msg::CargoForecast>(2);
  const auto w = tr::DdsConverter::to_message(f);
  EXPECT_EQ(w.liquefied_fraction_p10(), f.liquefied_fraction_p10);
  EXPECT_EQ(w.liquefied_fraction_p90(), f.liquefied_fraction_p90);
  EXPECT_EQ(w.thresholds().at(0).time_to_crossing_p90(), f.thresholds.at(0).time_to_crossing_s_p90);
  const auto s = tr::DdsConverter::to_message(sample<msg::StabilityWarning>(2));
  EXPECT_EQ(s.priority(),
            holdwatch_dds::holdwatch_msgs::StabilityWarning_Constants::PRIORITY_ALARM);
  EXPECT_EQ(s.alert_id(), 3002);
  EXPECT_EQ(s.instance(), 3);
}

TEST(DdsConverter, CargoStateEnsembleFieldsLandWhereTheirNamesSay) {
  const auto s = sample<msg::CargoState>(2);
  const auto w = tr::DdsConverter::to_message(s);
  EXPECT_EQ(w.liquefied_fraction_p10(), s.liquefied_fraction_p10);
  EXPECT_EQ(w.liquefied_fraction_p50(), s.liquefied_fraction_p50);
  EXPECT_EQ(w.liquefied_fraction_p90(), s.liquefied_fraction_p90);
  EXPECT_EQ(w.cargo_moment_p10(), s.cargo_moment_nm_p10);
  EXPECT_EQ(w.cargo_moment_p50(), s.cargo_moment_nm_p50);
  EXPECT_EQ(w.cargo_moment_p90(), s.cargo_moment_nm_p90);
  EXPECT_EQ(w.saturation_spread(), s.saturation_spread);
  EXPECT_EQ(w.ensemble_members(), s.ensemble_members);
  EXPECT_EQ(w.cargo_moment(), s.cargo_moment_nm);  // the mean is not one of the percentiles
  const msg::CargoState back = tr::DdsConverter::from_message(w);
  EXPECT_TRUE(back == s) << "every field comes back";
}

TEST(DdsConverter, RefusesWhatDdsCannotCarry) {
  auto h = sample<msg::FluidPressure>(0);
  h.header.stamp_ns = -5;
  EXPECT_THROW(tr::DdsConverter::to_message(h), std::invalid_argument);
  auto d = tr::DdsConverter::to_message(sample<msg::DiagnosticArray>(2));
  d.status().at(0).level(7);
  EXPECT_THROW(tr::DdsConverter::from_message(d), std::invalid_argument);
}

class DdsPubSub : public ::testing::Test {
 protected:
  void start(bool shared_memory, const std::string& profile = "") {
    tr::DdsOptions o;
    o.domain_id = testDomain();
    o.shared_memory = shared_memory;
    o.profile_file = profile;
    o.participant_name = "holdwatch_test";
    transport_ = std::make_unique<tr::DdsTransport>(o);
    launch_.transport_args = {"--transport", "dds", "--dds-domain", std::to_string(o.domain_id)};
    if (!shared_memory) launch_.transport_args.push_back("--dds-udp-only");
    if (!profile.empty())
      launch_.transport_args.insert(launch_.transport_args.end(), {"--dds-profile", profile});
    launch_.log_dir = log_dir_.path();
  }
  ts::TempDir log_dir_;
  std::unique_ptr<tr::DdsTransport> transport_;
  ts::PeerLaunch launch_;
};

TEST_F(DdsPubSub, EveryMessageTypeCrossesIntactOverSharedMemoryAndUdp) {
  start(true);
  EXPECT_TRUE(ts::allTypesCross(*transport_, launch_));
}

TEST_F(DdsPubSub, EveryMessageTypeCrossesIntactOverUdpLoopbackOnly) {
  start(false);
  EXPECT_TRUE(ts::allTypesCross(*transport_, launch_));
}

TEST_F(DdsPubSub, EveryMessageTypeCrossesIntactWithTheXmlProfile) {
  start(true, HOLDWATCH_SOURCE_DIR "/launch_configs/dds/holdwatch_loopback.xml");
  EXPECT_TRUE(ts::allTypesCross(*transport_, launch_));
}

TEST_F(DdsPubSub, ThousandImuMessagesOnTheReliablePathArriveInOrder) {
  start(true);
  double seconds = 0;
  EXPECT_TRUE(ts::reliableImuStream(*transport_, launch_, 1000, &seconds));
  std::printf("dds: 1000 IMU messages received in %.4f s\n", seconds);
}
