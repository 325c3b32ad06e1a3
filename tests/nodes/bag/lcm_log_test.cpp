// LcmLogWriter / LcmLogReader: round trip of every type, a log the LCM file:// provider replays,
// identical bytes from identical input, clear errors for cut-short, corrupt and foreign logs.
#include "nodes/bag/lcm_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <map>

#include "bag_test_util.hpp"
#include "nodes/bag/bag_reader.hpp"
#include "nodes/transport/lcm_converters.hpp"
#include "process.hpp"

namespace holdwatch::bag_test {
namespace {

using ::testing::HasSubstr;

std::string readError(const std::string& path) {
  try {
    auto r = b::openRecording(path);
    readAll(*r);
    return "";
  } catch (const b::BagError& e) {
    return e.what();
  }
}

std::string goodLog(const test_support::TempDir& dir, int rounds = 30) {
  const std::string path = dir.path() + "/good.lcmlog";
  b::LcmLogWriter w(path);
  writeAll(w, sampleVoyage(rounds));
  w.close();
  return path;
}

TEST(LcmLog, EveryMessageTypeRoundTripsInLogOrder) {
  test_support::TempDir dir;
  const auto input = sampleVoyage(5);
  const std::string path = dir.path() + "/v.lcmlog";
  {
    b::LcmLogWriter w(path);
    writeAll(w, input);
    w.close();
  }
  auto r = b::openRecording(path);
  EXPECT_EQ(r->format(), "lcm");
  ASSERT_TRUE(r->sceneText().has_value());
  EXPECT_EQ(*r->sceneText(), kScene);
  const auto out = readAll(*r);
  ASSERT_EQ(out.size(), input.size() + 1);
  EXPECT_EQ(out[0].topic, b::kSceneTopic);
  for (std::size_t i = 0; i < input.size(); ++i) {
    EXPECT_EQ(out[i + 1].topic, input[i].topic);
    EXPECT_EQ(out[i + 1].message, input[i].message) << input[i].topic;
    EXPECT_EQ(out[i + 1].time_ns, out[i + 1].stamp_ns / 1000 * 1000);  // microseconds
  }
  EXPECT_EQ(r->topics().size(), 10u);
}

TEST(LcmLog, IdenticalInputGivesIdenticalBytes) {
  test_support::TempDir dir;
  const auto input = sampleVoyage(10);
  for (const char* name : {"a.lcmlog", "b.lcmlog"}) {
    b::LcmLogWriter w(dir.path() + "/" + name);
    writeAll(w, input);
    w.close();
  }
  EXPECT_EQ(fileBytes(dir.path() + "/a.lcmlog"), fileBytes(dir.path() + "/b.lcmlog"));
}

struct ImuCollector {
  std::vector<m::Imu> got;
  void onImu(const lcm::ReceiveBuffer*, const std::string&, const holdwatch_lcm::Imu* msg) {
    got.push_back(nodes::transport::LcmConverter::from_message(*msg));
  }
};

TEST(LcmLog, TheFileProviderReplaysIt) {
  test_support::TempDir dir;
  const auto input = sampleVoyage(8);
  const std::string path = goodLog(dir, 8);
  lcm::LCM lc("file://" + path + "?speed=0");
  ASSERT_TRUE(lc.good());
  ImuCollector c;
  lc.subscribe("/hull/imu", &ImuCollector::onImu, &c);
  for (int i = 0; i < 1000 && lc.handleTimeout(1000) > 0; ++i) {
  }
  std::vector<m::Imu> expected;
  for (const auto& r : input) {
    if (r.topic == "/hull/imu") expected.push_back(std::get<m::Imu>(r.message));
  }
  EXPECT_EQ(c.got, expected);
}

TEST(LcmLogErrors, EmptyCutShortCorruptAndForeign) {
  test_support::TempDir dir;
  const std::string bytes = fileBytes(goodLog(dir));
  const std::string bad = dir.path() + "/bad.lcmlog";
  writeBytes(bad, "");
  EXPECT_THAT(readError(bad), HasSubstr("empty file"));
  for (std::size_t len : {std::size_t{4}, std::size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
    writeBytes(bad, bytes.substr(0, len));
    EXPECT_THAT(readError(bad), HasSubstr("truncated: the log ends inside event")) << len;
  }
  std::string no_sync = bytes;
  // The second event's sync word: right after the first event (the scene).
  const std::size_t second = 28 + std::string(b::kSceneTopic).size() + kScene.size();
  no_sync[second] = 0;
  writeBytes(bad, no_sync);
  EXPECT_THAT(readError(bad), HasSubstr("corrupt: no sync word at byte " + std::to_string(second)));

  // FluidPressure bytes on /hull/imu.
  {
    lcm::LogFile log(bad, "w");
    auto p = nodes::transport::LcmConverter::to_message(ts::sample<m::FluidPressure>(1));
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(p.getEncodedSize()));
    p.encode(buf.data(), 0, p.getEncodedSize());
    lcm::LogEvent e;
    e.eventnum = 0;
    e.timestamp = 1;
    e.channel = "/hull/imu";
    e.datalen = static_cast<std::int32_t>(buf.size());
    e.data = buf.data();
    log.writeEvent(&e);
  }
  EXPECT_THAT(readError(bad),
              HasSubstr("channel /hull/imu carries data that is not a holdwatch_lcm/Imu"));
}

TEST(LcmLogErrors, StampsGoingBackwardsAreFlagged) {
  test_support::TempDir dir;
  const std::string path = dir.path() + "/back.lcmlog";
  {
    b::LcmLogWriter w(path);
    for (m::TimeNs t : {1000000000LL, 1100000000LL, 1050000000LL}) {
      w.write("/hull/imu", stamped<m::Imu>(1, t));
    }
    w.close();
  }
  auto r = b::openRecording(path);
  const auto out = readAll(*r);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[2].stamp_went_back);
  EXPECT_EQ(r->stats().stamps_went_back, 1u);
}

}  // namespace
}  // namespace holdwatch::bag_test
