// LCM: converter round trips (struct and encoded bytes), memq in one process, and tcpq through
// the LCM TCP hub started on a free port on 127.0.0.1 (stopped by PID) with the peer in a
// separate process.
#include "nodes/transport/lcm_transport.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <lcm/lcm-cpp.hpp>

#include "nodes/transport/lcm_converters.hpp"
#include "pubsub_check.hpp"
#include "roundtrip.hpp"
#include "servers.hpp"

namespace msg = holdwatch::nodes::msg;
namespace tr = holdwatch::nodes::transport;
namespace ts = holdwatch::test_support;
using ts::sample;
using namespace std::chrono_literals;

namespace {
struct LcmBytes {
  template <class W>
  W operator()(const W& w) const {
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(w.getEncodedSize()));
    const int n = w.encode(buf.data(), 0, static_cast<int>(buf.size()));
    EXPECT_EQ(n, static_cast<int>(buf.size()));
    W out;
    EXPECT_EQ(out.decode(buf.data(), 0, n), n);
    return out;
  }
};
}  // namespace

TEST(LcmConverter, EveryTypeRoundTrips) {
  ts::expectAllRoundTrips<tr::LcmConverter>(ts::Identity{});
}

TEST(LcmConverter, EveryTypeRoundTripsThroughEncodedBytes) {
  ts::expectAllRoundTrips<tr::LcmConverter>(LcmBytes{});
}

TEST(LcmConverter, FieldsLandWhereTheirNamesSayAndLengthsAreSet) {
  const auto f = sample<msg::CargoForecast>(2);
  const auto w = tr::LcmConverter::to_message(f);
  EXPECT_EQ(w.n_times, static_cast<int>(f.times_s.size()));
  EXPECT_EQ(w.heel_angle_p10, f.heel_angle_rad_p10);
  EXPECT_EQ(w.heel_angle_p90, f.heel_angle_rad_p90);
  EXPECT_EQ(w.n_thresholds, 2);
  EXPECT_EQ(w.thresholds.at(1).time_to_crossing_p10, f.thresholds.at(1).time_to_crossing_s_p10);
  const auto t = tr::LcmConverter::to_message(sample<msg::Truth>(3));
  EXPECT_EQ(t.n_holds, 3);
  EXPECT_EQ(t.heel, sample<msg::Truth>(3).heel_rad);
  // uint32 seconds beyond 2038 survive the int32_t wire field.
  msg::Clock late{static_cast<msg::TimeNs>(4000000000LL) * 1000000000LL + 7};
  EXPECT_EQ(tr::LcmConverter::from_message(LcmBytes{}(tr::LcmConverter::to_message(late))), late);
}

TEST(LcmConverter, CargoStateEnsembleFieldsLandWhereTheirNamesSay) {
  const auto s = sample<msg::CargoState>(2);
  const auto w = tr::LcmConverter::to_message(s);
  ts::expect_ensemble_fields_on_wire(w, s);
  const msg::CargoState back = tr::LcmConverter::from_message(w);
  EXPECT_TRUE(back == s) << "every field comes back";
}

TEST(LcmConverter, RefusesWhatLcmCannotCarry) {
  auto f = sample<msg::CargoForecast>(1);
  f.times_s.push_back(1.0);
  EXPECT_THROW(tr::LcmConverter::to_message(f), std::invalid_argument);
  auto a = tr::LcmConverter::to_message(sample<msg::StabilityAck>(0));
  a.command = 0;
  EXPECT_THROW(tr::LcmConverter::from_message(a), std::invalid_argument);
}

TEST(LcmTransport, MemqEveryMessageTypeCrossesIntact) {
  tr::LcmOptions o;
  o.url = "memq://";
  tr::LcmTransport t(o);
  int n = 0;
#define HOLDWATCH_CROSS(T)                             \
  t.subscribe<msg::T>("/x/" #T, [&](const msg::T& m) { \
    EXPECT_EQ(m, sample<msg::T>(3));                   \
    ++n;                                               \
  });                                                  \
  t.publish("/x/" #T, sample<msg::T>(3));
  HOLDWATCH_TOPIC_MESSAGES(HOLDWATCH_CROSS)
#undef HOLDWATCH_CROSS
  for (int k = 0; k < 20 && n < 9; ++k) t.spinFor(50ms);
  EXPECT_EQ(n, 9);
  EXPECT_EQ(t.stats().delivered, 9u);
}

TEST(LcmTransport, RefusesMulticastUrls) {
  // The multicast default, in pieces (an input that must be refused; see inprocess_transport_test).
  const std::string multicast = std::string("udp") + "m://" + "239." + "255.76.67:7667?ttl=0";
  for (const std::string& url :
       {std::string(), multicast, std::string("tcpq://192.168.1.2:7700")}) {
    EXPECT_THROW(tr::validateLcmUrl(url), std::invalid_argument) << url;
  }
  EXPECT_NO_THROW(tr::validateLcmUrl("tcpq://127.0.0.1:7700"));
  EXPECT_NO_THROW(tr::validateLcmUrl("memq://"));
}

class LcmHubPubSub : public ::testing::Test {
 protected:
  void SetUp() override {
    hub_ = std::make_unique<ts::LcmHub>();
    tr::LcmOptions o;
    o.url = hub_->url();
    transport_ = std::make_unique<tr::LcmTransport>(o);
    launch_.transport_args = {"--transport", "lcm", "--lcm-url", hub_->url()};
    launch_.log_dir = log_dir_.path();
  }
  void TearDown() override {
    transport_.reset();
    hub_.reset();  // kill -INT <hub pid>
  }
  ts::TempDir log_dir_;
  std::unique_ptr<ts::LcmHub> hub_;
  std::unique_ptr<tr::LcmTransport> transport_;
  ts::PeerLaunch launch_;
};

TEST_F(LcmHubPubSub, EveryMessageTypeCrossesIntact) {
  EXPECT_TRUE(ts::allTypesCross(*transport_, launch_));
}

TEST_F(LcmHubPubSub, ThousandImuMessagesArriveInOrder) {
  double seconds = 0;
  EXPECT_TRUE(ts::reliableImuStream(*transport_, launch_, 1000, &seconds));
  std::printf("lcm tcpq: 1000 IMU messages received in %.4f s\n", seconds);
}

// A remote publisher's damaged bytes: an array count the message cannot hold, and bytes of
// another type on the channel. Both are refused before lcm-gen decodes them (no huge
// allocation), counted with their reason, and the next good message still arrives.
TEST_F(LcmHubPubSub, DamagedAndForeignBytesAreRefusedAndCounted) {
  const std::string channel = "/test/raw_forecast";
  std::vector<msg::CargoForecast> got;
  transport_->subscribe<msg::CargoForecast>(channel,
                                            [&](const msg::CargoForecast& f) { got.push_back(f); });
  lcm::LCM raw(hub_->url());
  ASSERT_TRUE(raw.good());
  auto wire = tr::LcmConverter::to_message(sample<msg::CargoForecast>(2));
  std::vector<std::uint8_t> good(static_cast<std::size_t>(wire.getEncodedSize()));
  wire.encode(good.data(), 0, static_cast<int>(good.size()));
  const auto publish = [&](const std::vector<std::uint8_t>& bytes) {
    raw.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  };
  // Until the hub has both subscriptions, messages are not relayed.
  for (int i = 0; i < 200 && got.empty(); ++i) {
    publish(good);
    transport_->spinFor(20ms);
  }
  ASSERT_FALSE(got.empty()) << "no message through the hub";
  transport_->spinFor(100ms);
  got.clear();
  const std::uint64_t rejected_before = transport_->stats().rejected;

  // n_times follows the fingerprint, the header (seq, stamp, frame_id) and the horizon.
  std::vector<std::uint8_t> damaged = good;
  const std::size_t at = 8 + 4 + 8 + 4 + wire.header.frame_id.size() + 1 + 8;
  for (int k = 0; k < 4; ++k) damaged[at + static_cast<std::size_t>(k)] = 0x7f;
  std::vector<std::uint8_t> foreign = good;
  foreign[0] ^= 0xff;  // another type's fingerprint
  publish(foreign);
  publish(damaged);
  publish(good);
  // Wait for all three: a good message still on its way from the warm-up above may arrive
  // first (under load it did, and the two refusals came after the check).
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while ((got.empty() || transport_->stats().rejected - rejected_before < 2) &&
         std::chrono::steady_clock::now() < deadline) {
    transport_->spinFor(20ms);
  }
  ASSERT_FALSE(got.empty());
  for (const msg::CargoForecast& f : got)
    EXPECT_EQ(f.times_s, sample<msg::CargoForecast>(2).times_s);
  const tr::TransportStats s = transport_->stats();
  EXPECT_EQ(s.rejected - rejected_before, 2u);
  EXPECT_NE(s.last_rejection.find(channel), std::string::npos) << s.last_rejection;
  EXPECT_NE(s.last_rejection.find("times: 2139062143 elements of double"), std::string::npos)
      << s.last_rejection;
}
