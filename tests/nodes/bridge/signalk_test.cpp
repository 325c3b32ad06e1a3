// Signal K round trip against a real signalk-server (npm, installed by scripts/install_signalk.sh
// in the CTest fixture): holdwatch pushes cargo values and alerts over the WebSocket delta
// stream, the test reads them back over REST, acknowledges and silences through the server's
// notifications API as a bridge display would, and sees holdwatch's AlertManager follow.
// The whole binary runs in a loopback-only network namespace (in_loopback_netns.sh); each test
// has its own server and throwaway config dir, stopped by PID in the fixture's destructor.
// Start-up takes ~5 s on an idle machine; under the full parallel suite it has taken over 40 s.
#include "nodes/bridge/signalk_client.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <thread>

#include "nodes/bridge/bridge_app.hpp"
#include "nodes/bridge/http_client.hpp"
#include "nodes/transport/inprocess_transport.hpp"
#include "process.hpp"

namespace holdwatch::bridge::signalk {
namespace {

using nlohmann::json;
using predictor::AlertPriority;
using predictor::AlertState;
using test_support::ChildProcess;
using test_support::TempDir;

class SignalKServer {
 public:
  SignalKServer() {
    const std::string entry = HOLDWATCH_SIGNALK_ENTRY;
    struct stat st {};
    if (stat(entry.c_str(), &st) != 0) {
      throw std::runtime_error("signalk-server is not installed at " + entry +
                               " (the bridge_signalk_install fixture runs scripts/install_signalk.sh)");
    }
    std::ofstream(dir_.path() + "/settings.json")
        << R"({"interfaces":{"appstore":false,"mfd_webapp":false,"nmea-tcp":false,"tcp":false},)"
        << R"("mdns":false,"ssl":false,"pipedProviders":[]})";
    std::ofstream(dir_.path() + "/baseDeltas.json")
        << R"([{"context":"vessels.self","updates":[{"values":[{"path":"","value":{"name":"TEST","mmsi":"230999999"}}]}]}])";
    port_ = test_support::freeTcpPort();
    process_ = ChildProcess({"node", entry, "-c", dir_.path()},
                            {{"PORT", std::to_string(port_)}, {"SIGNALK_DISABLE_SERVER_UPDATES", "1"}},
                            dir_.path() + "/server.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      if (!process_.running()) throw std::runtime_error("signalk-server exited:\n" + process_.logTail());
      if (http_request("127.0.0.1", port_, "GET", "/signalk").status == 200) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    throw std::runtime_error("signalk-server not up within 120 s:\n" + process_.logTail());
  }
  int port() const { return port_; }
  json get(const std::string& target) const {
    const HttpResponse r = http_request("127.0.0.1", port_, "GET", target);
    if (r.status != 200) return json();
    return json::parse(r.body, nullptr, false);
  }
  ChildProcess& process() { return process_; }

 private:
  TempDir dir_;
  int port_ = 0;
  ChildProcess process_;
};

class SignalKTest : public ::testing::Test {
 protected:
  void SetUp() override {
    predictor::AlertRule r;
    r.id = "cargo_liquefaction";
    r.code = 10001;
    r.instance = 1;
    r.title = "CARGO LIQUEFACTION HOLD 1";
    r.quantity = "liquefied fraction of hold 1";
    r.priority = AlertPriority::kAlarm;
    r.threshold = 0.3;
    r.clear_threshold = 0.2;
    r.min_on_time = 0;
    hold1_ = manager_.add_rule(r);
    r.instance = 2;
    r.title = "CARGO LIQUEFACTION HOLD 2";
    r.quantity = "liquefied fraction of hold 2";
    hold2_ = manager_.add_rule(r);
    ClientConfig c;
    c.port = server_.port();
    client_ = std::make_unique<SignalKClient>(manager_, c);
    ASSERT_TRUE(client_->connect()) << client_->error();
  }
  void TearDown() override {
    client_.reset();
    EXPECT_TRUE(server_.process().running()) << "the server died during the test:\n" << server_.process().logTail();
    const int rc = server_.process().stop();
    EXPECT_NE(rc, -1);
  }
  // Reads `target` until `ok` holds or 5 s pass.
  json wait_for(const std::string& target, const std::function<bool(const json&)>& ok) {
    json v;
    for (int i = 0; i < 100; ++i) {
      v = server_.get(target);
      if (!v.is_discarded() && !v.is_null() && ok(v)) return v;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ADD_FAILURE() << "timed out on " << target << ": " << v.dump();
    return v;
  }
  // Polls holdwatch's side until the alert reaches `state` or 5 s pass.
  bool wait_state(int index, AlertState state, double t) {
    for (int i = 0; i < 25; ++i) {
      for (const DisplayCommand& c : client_->poll(t, std::chrono::milliseconds(200))) {
        EXPECT_TRUE(c.result.accepted) << c.path << ": " << c.result.reason;
        client_->publish_alerts();
      }
      if (manager_.alerts()[static_cast<std::size_t>(index)].state == state) return true;
    }
    return false;
  }

  SignalKServer server_;
  predictor::AlertManager manager_;
  std::unique_ptr<SignalKClient> client_;
  int hold1_ = 0, hold2_ = 0;
};

constexpr const char* kNotif1 = "/signalk/v1/api/vessels/self/notifications/cargo/hold1/cargoLiquefaction";
constexpr const char* kNotif2 = "/signalk/v1/api/vessels/self/notifications/cargo/hold2/cargoLiquefaction";

TEST_F(SignalKTest, CargoValuesAndAlarmReadBackOverRest) {
  ASSERT_TRUE(client_->publish_holds({{1, 0.42, 3.1e7, 0.087}, {2, 0.05, 1.0e6, 0.01}}));
  manager_.update(hold1_, 1, 0.42, 0, "");
  ASSERT_TRUE(client_->publish_alerts());
  const json lf = wait_for("/signalk/v1/api/vessels/self/environment/cargo/hold1/liquefiedFraction",
                           [](const json& v) { return v.contains("value"); });
  EXPECT_DOUBLE_EQ(lf["value"].get<double>(), 0.42);
  EXPECT_EQ(lf["$source"], "holdwatch.XX");
  const json cargo = server_.get("/signalk/v1/api/vessels/self/environment/cargo");
  EXPECT_DOUBLE_EQ(cargo["hold1"]["heelingMoment"]["value"].get<double>(), 3.1e7);
  EXPECT_DOUBLE_EQ(cargo["hold1"]["predictedHeel"]["value"].get<double>(), 0.087);
  EXPECT_DOUBLE_EQ(cargo["hold2"]["liquefiedFraction"]["value"].get<double>(), 0.05);
  EXPECT_EQ(cargo["hold1"]["liquefiedFraction"]["meta"]["units"], "ratio");
  EXPECT_EQ(cargo["hold1"]["heelingMoment"]["meta"]["units"], "Nm");

  const json n1 = wait_for(kNotif1, [](const json& v) { return v["value"]["state"] == "alarm"; });
  EXPECT_EQ(n1["value"]["method"], json::array({"visual", "sound"}));
  EXPECT_NE(n1["value"]["message"].get<std::string>().find("CARGO LIQUEFACTION HOLD 1"), std::string::npos);
  EXPECT_EQ(n1["value"]["bamState"], "active-unacknowledged");
  EXPECT_EQ(n1["value"]["alertId"], 10001);
  EXPECT_FALSE(n1["value"]["status"]["acknowledged"].get<bool>());
  const json n2 = wait_for(kNotif2, [](const json& v) { return v.contains("value"); });
  EXPECT_EQ(n2["value"]["state"], "normal") << "a never-raised alert is announced as normal";
}

TEST_F(SignalKTest, AcknowledgeOnTheDisplayReachesAlertManager) {
  manager_.update(hold1_, 1, 0.42, 0, "");
  ASSERT_TRUE(client_->publish_alerts());
  const json n1 = wait_for(kNotif1, [](const json& v) { return v["value"]["state"] == "alarm"; });
  const std::string id = n1["value"]["id"].get<std::string>();
  ASSERT_FALSE(id.empty());
  const HttpResponse ack =
      http_request("127.0.0.1", server_.port(), "POST", "/signalk/v2/api/notifications/" + id + "/acknowledge");
  ASSERT_EQ(ack.status, 200) << ack.body << ack.error;
  ASSERT_TRUE(wait_state(hold1_, AlertState::kActiveAcknowledged, 2));
  const json after = wait_for(kNotif1, [](const json& v) { return v["value"]["bamState"] == "active-acknowledged"; });
  EXPECT_TRUE(after["value"]["status"]["acknowledged"].get<bool>());
  EXPECT_EQ(after["value"]["state"], "alarm");
  // Cleared: back to normal on the server too.
  manager_.update(hold1_, 100, 0.1, 0, "");
  manager_.update(hold1_, 131, 0.1, 0, "");  // safe for min_off_time (30 s)
  ASSERT_EQ(manager_.alerts()[static_cast<std::size_t>(hold1_)].state, AlertState::kNormal);
  ASSERT_TRUE(client_->publish_alerts());
  wait_for(kNotif1, [](const json& v) { return v["value"]["state"] == "normal"; });
}

TEST_F(SignalKTest, SilenceOnTheDisplayThenTheAlarmSoundsAgain) {
  manager_.update(hold2_, 1, 0.5, 0, "");
  ASSERT_TRUE(client_->publish_alerts());
  const json n2 = wait_for(kNotif2, [](const json& v) { return v["value"]["state"] == "alarm"; });
  const std::string id = n2["value"]["id"].get<std::string>();
  const HttpResponse s =
      http_request("127.0.0.1", server_.port(), "POST", "/signalk/v2/api/notifications/" + id + "/silence");
  ASSERT_EQ(s.status, 200) << s.body << s.error;
  ASSERT_TRUE(wait_state(hold2_, AlertState::kActiveSilenced, 2));
  wait_for(kNotif2, [](const json& v) { return v["value"]["bamState"] == "active-silenced"; });
  // 30 s later (manager time) BAM sounds it again; the server forgets its silence.
  manager_.tick(32.5);
  ASSERT_EQ(manager_.alerts()[static_cast<std::size_t>(hold2_)].state, AlertState::kActiveUnacknowledged);
  ASSERT_TRUE(client_->publish_alerts());
  const json again = wait_for(kNotif2, [](const json& v) {
    return v["value"]["bamState"] == "active-unacknowledged" && !v["value"]["status"]["silenced"].get<bool>();
  });
  EXPECT_EQ(again["value"]["method"], json::array({"visual", "sound"}));
}

// The bridge node's path: a warning on /stability/warning and a cargo state on /cargo/1/state
// reach the server through BridgeApp; the display's acknowledgement comes back as /stability/ack
// (the predictor's alert manager then moves the alert).
TEST_F(SignalKTest, BridgeNodeForwardsTheDisplaysAcknowledgementAsAck) {
  namespace msg = nodes::msg;
  namespace tr = nodes::transport;
  auto bus = std::make_shared<tr::InProcessBus>();
  tr::InProcessTransport predictor_side(bus), bridge_endpoint(bus);
  std::vector<msg::StabilityAck> acks;
  predictor_side.subscribe(tr::topics::stabilityAck(), [&](const msg::StabilityAck& a) { acks.push_back(a); });
  iec450::UdpSocket sink(iec450::Endpoint{"127.0.0.1", 0});
  BridgeAppConfig c;
  c.destination = {"127.0.0.1", sink.port()};
  c.holds = {3};
  c.signalk = true;
  c.signalk_config.port = server_.port();
  BridgeApp bridge(bridge_endpoint, c);
  msg::StabilityWarning w;
  w.header.stamp_ns = 5000000000LL;
  w.priority = msg::AlertPriority::kWarning;
  w.state = msg::AlertState::kActiveUnacknowledged;
  w.alert_id = 9103;
  w.instance = 3;
  w.revision = 1;
  w.text = "CARGO LIQUEFIED HOLD 3";
  w.cause = "liquefied fraction of hold 3 0.62, threshold 0.5";
  w.source_quantity = "cargo_liquefied";
  predictor_side.publish(tr::topics::stabilityWarning(), w);
  msg::CargoState st;
  st.hold_index = 3;
  st.liquefied_fraction = 0.62;
  st.cargo_moment_nm = 2.5e7;
  predictor_side.publish(tr::topics::cargoState(3), st);
  bridge.spinOnce(5);
  constexpr const char* kNotif = "/signalk/v1/api/vessels/self/notifications/cargo/hold3/cargoLiquefied";
  const json n = wait_for(kNotif, [](const json& v) { return v["value"]["state"] == "warn"; });
  EXPECT_EQ(n["value"]["bamState"], "active-unacknowledged");
  const json lf = wait_for("/signalk/v1/api/vessels/self/environment/cargo/hold3/liquefiedFraction",
                           [](const json& v) { return v.contains("value"); });
  EXPECT_DOUBLE_EQ(lf["value"].get<double>(), 0.62);
  const HttpResponse ack = http_request("127.0.0.1", server_.port(), "POST",
                                        "/signalk/v2/api/notifications/" + n["value"]["id"].get<std::string>() + "/acknowledge");
  ASSERT_EQ(ack.status, 200) << ack.body << ack.error;
  for (int i = 0; i < 250 && acks.empty(); ++i) {
    bridge.spinOnce(6);
    predictor_side.spinOnce();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(acks.size(), 1u) << bridge.stats().last_problem;
  EXPECT_EQ(acks[0].alert_id, 9103);
  EXPECT_EQ(acks[0].instance, 3);
  EXPECT_EQ(acks[0].command, msg::AckCommand::kAcknowledge);
  EXPECT_EQ(bridge.stats().signalk_commands, 1u);
}

TEST(SignalKPaths, NamesAndStates) {
  predictor::Alert a;
  a.id = "cargo_liquefaction";
  a.instance = 3;
  EXPECT_EQ(notification_path(a), "notifications.cargo.hold3.cargoLiquefaction");
  a.instance = 0;
  EXPECT_EQ(notification_path(a), "notifications.cargo.ship.cargoLiquefaction");
  a.state = AlertState::kActiveUnacknowledged;
  a.priority = AlertPriority::kCaution;
  EXPECT_STREQ(notification_state(a), "alert");
  EXPECT_EQ(notification_value(a)["method"], json::array({"visual"}));
  a.priority = AlertPriority::kWarning;
  EXPECT_STREQ(notification_state(a), "warn");
  EXPECT_EQ(notification_value(a)["method"], json::array({"visual", "sound"}));
  a.state = AlertState::kRectifiedUnacknowledged;
  EXPECT_EQ(notification_value(a)["method"], json::array({"visual"}));
  a.state = AlertState::kNormal;
  EXPECT_STREQ(notification_state(a), "normal");
  EXPECT_EQ(notification_value(a)["method"], json::array());
  nodes::msg::CargoState cs;
  cs.hold_index = 1;  // the hold number, as the predictor publishes it
  cs.liquefied_fraction = 0.3;
  cs.cargo_moment_nm = 5;
  const HoldValues h = from_cargo_state(cs, 0.1);
  EXPECT_EQ(h.hold, 1);
  EXPECT_EQ(hold_path(h.hold), "environment.cargo.hold1");
}

}  // namespace
}  // namespace holdwatch::bridge::signalk
