// Signal K round trip against a real signalk-server (npm, installed by scripts/install_signalk.sh
// in the CTest fixture): holdwatch pushes cargo values and alerts over the WebSocket delta
// stream, the test reads them back over REST, acknowledges and silences through the server's
// notifications API as a bridge display would, and sees holdwatch's AlertManager follow.
// The whole binary runs in a loopback-only network namespace (in_loopback_netns.sh); each test
// has its own server and throwaway config dir, stopped by PID in the fixture's destructor.
// Start-up takes ~5 s on an idle machine; under the full parallel suite it has taken over 40 s.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "nodes/bridge/bridge_app.hpp"
#include "nodes/bridge/http_client.hpp"
#include "nodes/bridge/signalk_client.hpp"
#include "nodes/bridge/websocket_client.hpp"
#include "nodes/transport/inprocess_transport.hpp"
#include "process.hpp"

namespace holdwatch::bridge::signalk {
namespace {

using nlohmann::json;
using predictor::AlertPriority;
using predictor::AlertState;
using test_support::ChildProcess;
using test_support::TempDir;

// The device access request's clientId of holdwatch in these tests (kept in
// <token_file>.request before the client first runs, as the ACL names it).
constexpr const char* kHoldwatchClientId = "7d3f7a52-1b7e-4c55-9d0a-holdwatch001";

// The server's security as docs/security.md configures it (signalk_security.json, shared with
// the cargo display's test): users admin, officer (readwrite) and viewer (readonly), passwords
// "<name>-pass", and an ACL under which only holdwatch's device writes holdwatch's paths and
// anyone reads them.
std::string security_json() {
  std::ifstream in(HOLDWATCH_BRIDGE_TEST_DIR "/signalk_security.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string placeholder = "@CLIENT_ID@";
  for (std::size_t at = s.find(placeholder); at != std::string::npos;
       at = s.find(placeholder, at)) {
    s.replace(at, placeholder.size(), kHoldwatchClientId);
  }
  return s;
}

class SignalKServer {
 public:
  explicit SignalKServer(bool secured = false) {
    const std::string entry = HOLDWATCH_SIGNALK_ENTRY;
    struct stat st {};
    if (stat(entry.c_str(), &st) != 0) {
      throw std::runtime_error(
          "signalk-server is not installed at " + entry +
          " (the bridge_signalk_install fixture runs scripts/install_signalk.sh)");
    }
    std::ofstream(dir_.path() + "/settings.json")
        << R"({"interfaces":{"appstore":false,"mfd_webapp":false,"nmea-tcp":false,"tcp":false},)"
        << R"("mdns":false,"ssl":false,"pipedProviders":[])"
        << (secured ? R"(,"security":{"strategy":"./tokensecurity"}})" : "}");
    if (secured) std::ofstream(dir_.path() + "/security.json") << security_json();
    std::ofstream(dir_.path() + "/baseDeltas.json")
        << R"([{"context":"vessels.self","updates":[{"values":[{"path":"","value":{"name":"TEST","mmsi":"230999999"}}]}]}])";
    port_ = test_support::freeTcpPort();
    process_ =
        ChildProcess({"node", entry, "-c", dir_.path()},
                     {{"PORT", std::to_string(port_)}, {"SIGNALK_DISABLE_SERVER_UPDATES", "1"}},
                     dir_.path() + "/server.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      if (!process_.running())
        throw std::runtime_error("signalk-server exited:\n" + process_.logTail());
      if (http_request("127.0.0.1", port_, "GET", "/signalk").status == 200) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    throw std::runtime_error("signalk-server not up within 120 s:\n" + process_.logTail());
  }
  int port() const { return port_; }
  /// A user's token ("" when the login fails).
  std::string login(const std::string& user) const {
    const HttpResponse r =
        http_request("127.0.0.1", port_, "POST", "/signalk/v1/auth/login",
                     json{{"username", user}, {"password", user + "-pass"}}.dump());
    const json j = json::parse(r.body, nullptr, false);
    return j.is_object() && j.value("token", json()).is_string() ? j["token"].get<std::string>()
                                                                 : std::string();
  }
  /// The administrator approves every pending device access request; how many there were.
  int approve_access_requests() const {
    const std::string admin = login("admin");
    const json pending = get("/skServer/security/access/requests", admin);
    int approved = 0;
    for (const json& r : pending.is_array() ? pending : json::array()) {
      const std::string id = r.value("accessIdentifier", "");
      const HttpResponse a = http_request(
          "127.0.0.1", port_, "PUT", "/skServer/security/access/requests/" + id + "/approved",
          json{{"permissions", "readwrite"}, {"expiration", "1y"}}.dump(), "application/json",
          std::chrono::milliseconds(5000), admin);
      if (a.status == 200) ++approved;
    }
    return approved;
  }
  json get(const std::string& target, const std::string& token = {}) const {
    const HttpResponse r = http_request("127.0.0.1", port_, "GET", target, {}, "application/json",
                                        std::chrono::milliseconds(5000), token);
    if (r.status != 200) return json();
    return json::parse(r.body, nullptr, false);
  }
  ChildProcess& process() { return process_; }

 private:
  TempDir dir_;
  int port_ = 0;
  ChildProcess process_;
};

// The alarm of a hold's liquefied fraction above 0.3 (cleared below 0.2).
predictor::AlertRule liquefaction_rule(int hold) {
  predictor::AlertRule r;
  r.id = "cargo_liquefaction";
  r.code = 10001;
  r.instance = hold;
  r.title = "CARGO LIQUEFACTION HOLD " + std::to_string(hold);
  r.quantity = "liquefied fraction of hold " + std::to_string(hold);
  r.priority = AlertPriority::kAlarm;
  r.threshold = 0.3;
  r.clear_threshold = 0.2;
  r.min_on_time = 0;
  return r;
}

class SignalKTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hold1_ = manager_.add_rule(liquefaction_rule(1));
    hold2_ = manager_.add_rule(liquefaction_rule(2));
    client_ = std::make_unique<SignalKClient>(manager_, client_config());
    ASSERT_TRUE(connect_approved(*client_, server_)) << client_->error();
    officer_ = server_.login("officer");
    ASSERT_FALSE(officer_.empty());
  }
  // holdwatch's side: the server's port, the token file (under the test's state dir) and its
  // device clientId kept beside it.
  ClientConfig client_config() {
    ClientConfig c;
    c.port = server_.port();
    c.token_file = state_.path() + "/signalk.token";
    std::ofstream(c.token_file + ".request")
        << json{{"clientId", kHoldwatchClientId}}.dump() << "\n";
    return c;
  }
  // Connects, the administrator approving holdwatch's access request on the way.
  static bool connect_approved(SignalKClient& client, const SignalKServer& server) {
    if (client.connect()) return true;
    server.approve_access_requests();
    for (int i = 0; i < 50; ++i) {
      if (client.connect()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
  // A display's command as the officer.
  HttpResponse display_command(const std::string& notification_id, const std::string& command) {
    return http_request("127.0.0.1", server_.port(), "POST",
                        "/signalk/v2/api/notifications/" + notification_id + "/" + command, {},
                        "application/json", std::chrono::milliseconds(5000), officer_);
  }
  void TearDown() override {
    client_.reset();
    EXPECT_TRUE(server_.process().running()) << "the server died during the test:\n"
                                             << server_.process().logTail();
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

  TempDir state_;
  SignalKServer server_{true};
  predictor::AlertManager manager_;
  std::unique_ptr<SignalKClient> client_;
  std::string officer_;
  int hold1_ = 0, hold2_ = 0;
};

constexpr const char* kNotif1 =
    "/signalk/v1/api/vessels/self/notifications/cargo/hold1/cargoLiquefaction";
constexpr const char* kNotif2 =
    "/signalk/v1/api/vessels/self/notifications/cargo/hold2/cargoLiquefaction";

// A forecast of 3 samples over 60 s: the bands at its end, the start's heel and residual area,
// hold 1 crossing 0.5 (times +inf for hold 2: no member crosses).
nodes::msg::CargoForecast test_forecast() {
  nodes::msg::CargoForecast f;
  f.horizon_s = 60;
  f.times_s = {0, 30, 60};
  f.liquefied_fraction_p10 = {0.40, 0.45, 0.48};
  f.liquefied_fraction_p50 = {0.42, 0.50, 0.56};
  f.liquefied_fraction_p90 = {0.44, 0.58, 0.71};
  f.heeling_moment_nm_p10 = f.heeling_moment_nm_p50 =
      f.heeling_moment_nm_p90 = {3.1e7, 3.3e7, 3.6e7};
  f.heel_angle_rad_p10 = {0.02, 0.025, 0.03};
  f.heel_angle_rad_p50 = {0.02, 0.04, 0.06};
  f.heel_angle_rad_p90 = {0.02, 0.07, 0.11};
  f.residual_gz_area_mrad_p10 = {0.19, 0.15, 0.12};
  f.residual_gz_area_mrad_p50 = {0.19, 0.17, 0.16};
  f.residual_gz_area_mrad_p90 = {0.19, 0.18, 0.18};
  const double inf = std::numeric_limits<double>::infinity();
  f.thresholds = {{"liquefied_fraction_hold_1", 0.75, 12, 30, 48},
                  {"liquefied_fraction_hold_2", 0, inf, inf, inf},
                  {"heel", 0, inf, inf, inf}};
  return f;
}

TEST_F(SignalKTest, CargoValuesAndAlarmReadBackOverRest) {
  const nodes::msg::CargoForecast f = test_forecast();
  nodes::msg::CargoState s1, s2;
  s1.hold_index = 1;
  s1.liquefied_fraction = 0.42;
  s1.cargo_moment_nm = 3.1e7;
  s1.mean_saturation = 0.93;
  s1.liquefied_fraction_p10 = 0.31;
  s1.liquefied_fraction_p50 = 0.41;
  s1.liquefied_fraction_p90 = 0.58;
  s1.cargo_moment_nm_p10 = 2.2e7;
  s1.cargo_moment_nm_p50 = 3.0e7;
  s1.cargo_moment_nm_p90 = 4.4e7;
  s1.ensemble_members = 8;
  s2.hold_index = 2;
  s2.liquefied_fraction = 0.05;
  s2.cargo_moment_nm = 1.0e6;
  s2.mean_saturation = 0.61;
  ShipValues ship;
  ship.forecast = from_forecast(f);
  ship.measured_list_rad = -0.031;
  ASSERT_TRUE(ship.forecast.has_value());
  ASSERT_TRUE(client_->publish_values({from_cargo_state(s1, &f), from_cargo_state(s2, &f)}, ship));
  manager_.update(hold1_, 1, 0.42, 0, "");
  ASSERT_TRUE(client_->publish_alerts());
  const json lf = wait_for("/signalk/v1/api/vessels/self/environment/cargo/hold1/liquefiedFraction",
                           [](const json& v) { return v.contains("value"); });
  EXPECT_DOUBLE_EQ(lf["value"].get<double>(), 0.42);
  EXPECT_EQ(lf["$source"], "holdwatch.XX");
  const json cargo = wait_for("/signalk/v1/api/vessels/self/environment/cargo", [](const json& v) {
    return v.contains("ship") && v["ship"].contains("forecastHorizon");
  });
  const json& h1 = cargo["hold1"];
  EXPECT_DOUBLE_EQ(h1["heelingMoment"]["value"].get<double>(), 3.1e7);
  EXPECT_DOUBLE_EQ(h1["meanSaturation"]["value"].get<double>(), 0.93);
  EXPECT_DOUBLE_EQ(h1["liquefiedFractionP10"]["value"].get<double>(), 0.31);
  EXPECT_DOUBLE_EQ(h1["liquefiedFractionP90"]["value"].get<double>(), 0.58);
  EXPECT_DOUBLE_EQ(h1["heelingMomentP10"]["value"].get<double>(), 2.2e7);
  EXPECT_DOUBLE_EQ(h1["heelingMomentP90"]["value"].get<double>(), 4.4e7);
  EXPECT_EQ(h1["liquefiedFractionP90"]["meta"]["units"], "ratio");
  EXPECT_DOUBLE_EQ(h1["liquefiedProbability"]["value"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(h1["timeToLiquefiedP10"]["value"].get<double>(), 12);
  EXPECT_DOUBLE_EQ(h1["timeToLiquefiedP50"]["value"].get<double>(), 30);
  EXPECT_DOUBLE_EQ(h1["timeToLiquefiedP90"]["value"].get<double>(), 48);
  EXPECT_FALSE(h1.contains("predictedHeel")) << "the heel is a ship value";
  const json& h2 = cargo["hold2"];
  EXPECT_DOUBLE_EQ(h2["liquefiedFraction"]["value"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(h2["liquefiedProbability"]["value"].get<double>(), 0);
  EXPECT_TRUE(h2["timeToLiquefiedP50"]["value"].is_null()) << "no crossing: null";
  const json& ship_tree = cargo["ship"];
  EXPECT_DOUBLE_EQ(ship_tree["listFromCargo"]["value"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(ship_tree["residualArea"]["value"].get<double>(), 0.19);
  EXPECT_DOUBLE_EQ(ship_tree["predictedHeel"]["value"].get<double>(), 0.06);
  EXPECT_DOUBLE_EQ(ship_tree["predictedHeelP10"]["value"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(ship_tree["predictedHeelP90"]["value"].get<double>(), 0.11);
  EXPECT_DOUBLE_EQ(ship_tree["predictedResidualArea"]["value"].get<double>(), 0.16);
  EXPECT_DOUBLE_EQ(ship_tree["predictedResidualAreaP10"]["value"].get<double>(), 0.12);
  EXPECT_DOUBLE_EQ(ship_tree["predictedResidualAreaP90"]["value"].get<double>(), 0.18);
  EXPECT_DOUBLE_EQ(ship_tree["predictedLiquefiedFraction"]["value"].get<double>(), 0.56);
  EXPECT_DOUBLE_EQ(ship_tree["predictedLiquefiedFractionP10"]["value"].get<double>(), 0.48);
  EXPECT_DOUBLE_EQ(ship_tree["predictedLiquefiedFractionP90"]["value"].get<double>(), 0.71);
  EXPECT_DOUBLE_EQ(ship_tree["forecastHorizon"]["value"].get<double>(), 60);
  EXPECT_DOUBLE_EQ(ship_tree["measuredList"]["value"].get<double>(), -0.031);
  EXPECT_EQ(ship_tree["measuredList"]["meta"]["units"], "rad");
  EXPECT_FALSE(server_.get("/signalk/v1/api/vessels/self/navigation").contains("attitude"))
      << "navigation.attitude is the attitude sensor's, not the bridge's";
  EXPECT_EQ(h1["liquefiedFraction"]["meta"]["units"], "ratio");
  EXPECT_EQ(h1["meanSaturation"]["meta"]["units"], "ratio");
  EXPECT_EQ(h1["heelingMoment"]["meta"]["units"], "Nm");
  EXPECT_EQ(h1["timeToLiquefiedP50"]["meta"]["units"], "s");
  EXPECT_EQ(h2["liquefiedProbability"]["meta"]["units"], "ratio");
  EXPECT_EQ(ship_tree["predictedHeel"]["meta"]["units"], "rad");
  EXPECT_EQ(ship_tree["listFromCargo"]["meta"]["units"], "rad");
  EXPECT_EQ(ship_tree["residualArea"]["meta"]["units"], "m rad");
  EXPECT_EQ(ship_tree["forecastHorizon"]["meta"]["units"], "s");

  const json n1 = wait_for(kNotif1, [](const json& v) { return v["value"]["state"] == "alarm"; });
  EXPECT_EQ(n1["value"]["method"], json::array({"visual", "sound"}));
  EXPECT_NE(n1["value"]["message"].get<std::string>().find("CARGO LIQUEFACTION HOLD 1"),
            std::string::npos);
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
  const HttpResponse ack = display_command(id, "acknowledge");
  ASSERT_EQ(ack.status, 200) << ack.body << ack.error;
  ASSERT_TRUE(wait_state(hold1_, AlertState::kActiveAcknowledged, 2));
  const json after = wait_for(
      kNotif1, [](const json& v) { return v["value"]["bamState"] == "active-acknowledged"; });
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
  const HttpResponse s = display_command(id, "silence");
  ASSERT_EQ(s.status, 200) << s.body << s.error;
  ASSERT_TRUE(wait_state(hold2_, AlertState::kActiveSilenced, 2));
  wait_for(kNotif2, [](const json& v) { return v["value"]["bamState"] == "active-silenced"; });
  // 30 s later (manager time) BAM sounds it again; the server forgets its silence.
  manager_.tick(32.5);
  ASSERT_EQ(manager_.alerts()[static_cast<std::size_t>(hold2_)].state,
            AlertState::kActiveUnacknowledged);
  ASSERT_TRUE(client_->publish_alerts());
  const json again = wait_for(kNotif2, [](const json& v) {
    return v["value"]["bamState"] == "active-unacknowledged" &&
           !v["value"]["status"]["silenced"].get<bool>();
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
  predictor_side.subscribe(tr::topics::stabilityAck(),
                           [&](const msg::StabilityAck& a) { acks.push_back(a); });
  iec450::UdpSocket sink(iec450::Endpoint{"127.0.0.1", 0});
  BridgeAppConfig c;
  c.destination = {"127.0.0.1", sink.port()};
  c.holds = {3};
  c.signalk = true;
  c.signalk_config = client_config();  // the token the fixture's client was given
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
  st.mean_saturation = 0.97;
  predictor_side.publish(tr::topics::cargoState(3), st);
  predictor_side.publish(tr::topics::cargoForecast(), test_forecast());
  // 61 s of IMU at 10 Hz rolling 0.1 rad about a list of 0.05 rad (whole periods of 10 s).
  tr::Topic<msg::Imu> imu = tr::topics::hullImu();
  imu.qos = c.sensor_qos;
  for (int i = 0; i <= 610; ++i) {
    msg::Imu m;
    m.header.stamp_ns = 100000000LL * i;
    const double roll = 0.05 + 0.1 * std::sin(2 * M_PI * 0.1 * i / 10.0);
    m.orientation = {std::sin(roll / 2), 0, 0, std::cos(roll / 2)};
    predictor_side.publish(imu, m);
    bridge_endpoint.spinOnce();
  }
  ASSERT_TRUE(bridge.list().list_rad().has_value());
  EXPECT_NEAR(*bridge.list().list_rad(), 0.05, 2e-3);
  bridge.spinOnce(5);
  constexpr const char* kNotif =
      "/signalk/v1/api/vessels/self/notifications/cargo/hold3/cargoLiquefied";
  const json n = wait_for(kNotif, [](const json& v) { return v["value"]["state"] == "warn"; });
  EXPECT_EQ(n["value"]["bamState"], "active-unacknowledged");
  const json lf = wait_for("/signalk/v1/api/vessels/self/environment/cargo/hold3/liquefiedFraction",
                           [](const json& v) { return v.contains("value"); });
  EXPECT_DOUBLE_EQ(lf["value"].get<double>(), 0.62);
  const json cargo = wait_for("/signalk/v1/api/vessels/self/environment/cargo", [](const json& v) {
    return v.contains("ship") && v["ship"].contains("predictedHeel");
  });
  EXPECT_DOUBLE_EQ(cargo["hold3"]["meanSaturation"]["value"].get<double>(), 0.97);
  EXPECT_FALSE(cargo["hold3"].contains("liquefiedProbability"))
      << "the forecast has no crossing of hold 3";
  EXPECT_DOUBLE_EQ(cargo["ship"]["predictedHeel"]["value"].get<double>(), 0.06);
  EXPECT_DOUBLE_EQ(cargo["ship"]["listFromCargo"]["value"].get<double>(), 0.02);
  const json list = wait_for("/signalk/v1/api/vessels/self/environment/cargo/ship/measuredList",
                             [](const json& v) { return v.contains("value"); });
  EXPECT_DOUBLE_EQ(list["value"].get<double>(), *bridge.list().list_rad());
  const HttpResponse ack = display_command(n["value"]["id"].get<std::string>(), "acknowledge");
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
  const HoldValues h = from_cargo_state(cs, nullptr);
  EXPECT_EQ(h.hold, 1);
  EXPECT_FALSE(h.liquefied.has_value()) << "no forecast yet";
  EXPECT_EQ(hold_path(h.hold), "environment.cargo.hold1");
  EXPECT_EQ(hold_path(0), "environment.cargo.ship");
}

// The published path set: every value path the delta writes, each with its meta units; the
// ship's only under environment.cargo.ship (the measured list too: navigation.attitude is the
// attitude sensor's).
TEST(SignalKPaths, PublishedPathsAndUnits) {
  const nodes::msg::CargoForecast f = test_forecast();
  nodes::msg::CargoState cs;
  cs.hold_index = 3;
  cs.liquefied_fraction = 0.2;
  cs.mean_saturation = 0.8;
  cs.liquefied_fraction_p10 = 0.15;
  cs.liquefied_fraction_p50 = 0.19;
  cs.liquefied_fraction_p90 = 0.27;
  cs.cargo_moment_nm_p10 = -2e5;
  cs.cargo_moment_nm_p50 = 1e5;
  cs.cargo_moment_nm_p90 = 4e5;
  const HoldValues h = from_cargo_state(cs, &f);
  EXPECT_FALSE(h.liquefied.has_value()) << "the forecast has no crossing of hold 3";
  ShipValues ship;
  ship.forecast = from_forecast(f);
  ship.measured_list_rad = 0.01;
  const json d = values_delta({h}, ship, "holdwatch");
  std::map<std::string, json> values;
  for (const json& v : d["updates"][0]["values"]) values[v["path"].get<std::string>()] = v["value"];
  std::vector<std::string> paths;
  for (const auto& [p, v] : values) paths.push_back(p);
  const std::vector<std::string> want = {"environment.cargo.hold3.heelingMoment",
                                         "environment.cargo.hold3.heelingMomentP10",
                                         "environment.cargo.hold3.heelingMomentP90",
                                         "environment.cargo.hold3.liquefiedFraction",
                                         "environment.cargo.hold3.liquefiedFractionP10",
                                         "environment.cargo.hold3.liquefiedFractionP90",
                                         "environment.cargo.hold3.meanSaturation",
                                         "environment.cargo.ship.forecastHorizon",
                                         "environment.cargo.ship.listFromCargo",
                                         "environment.cargo.ship.measuredList",
                                         "environment.cargo.ship.predictedHeel",
                                         "environment.cargo.ship.predictedHeelP10",
                                         "environment.cargo.ship.predictedHeelP90",
                                         "environment.cargo.ship.predictedLiquefiedFraction",
                                         "environment.cargo.ship.predictedLiquefiedFractionP10",
                                         "environment.cargo.ship.predictedLiquefiedFractionP90",
                                         "environment.cargo.ship.predictedResidualArea",
                                         "environment.cargo.ship.predictedResidualAreaP10",
                                         "environment.cargo.ship.predictedResidualAreaP90",
                                         "environment.cargo.ship.residualArea"};
  EXPECT_EQ(paths, want);
  EXPECT_EQ(values["environment.cargo.ship.measuredList"], 0.01);
  EXPECT_EQ(values["environment.cargo.hold3.liquefiedFraction"], 0.2) << "the mean, not p50";
  EXPECT_EQ(values["environment.cargo.hold3.liquefiedFractionP10"], 0.15);
  EXPECT_EQ(values["environment.cargo.hold3.liquefiedFractionP90"], 0.27);
  EXPECT_EQ(values["environment.cargo.hold3.heelingMomentP10"], -2e5);
  EXPECT_EQ(values["environment.cargo.hold3.heelingMomentP90"], 4e5);
  const json m = meta_delta({h});
  std::map<std::string, std::string> units;
  for (const json& v : m["updates"][0]["meta"])
    units[v["path"].get<std::string>()] = v["value"]["units"];
  for (const std::string& p : want) EXPECT_TRUE(units.count(p)) << p << " has no meta";
  EXPECT_EQ(units["environment.cargo.ship.measuredList"], "rad");
  EXPECT_EQ(units["environment.cargo.hold3.timeToLiquefiedP90"], "s");
  EXPECT_EQ(units["environment.cargo.hold3.liquefiedProbability"], "ratio");
  EXPECT_EQ(units["environment.cargo.ship.predictedResidualAreaP10"], "m rad");
  EXPECT_EQ(units["environment.cargo.hold3.liquefiedFractionP90"], "ratio");
  EXPECT_EQ(units["environment.cargo.hold3.heelingMomentP10"], "Nm");
  // Hold 1 crosses: probability and the three times; no ship values before a forecast or list.
  cs.hold_index = 1;
  const json d1 = values_delta({from_cargo_state(cs, &f)}, ShipValues{}, "holdwatch");
  std::map<std::string, json> v1;
  for (const json& v : d1["updates"][0]["values"]) v1[v["path"].get<std::string>()] = v["value"];
  EXPECT_EQ(v1.size(), 11u);
  EXPECT_EQ(v1["environment.cargo.hold1.liquefiedProbability"], 0.75);
  EXPECT_EQ(v1["environment.cargo.hold1.timeToLiquefiedP10"], 12.0);
  EXPECT_EQ(v1["environment.cargo.hold1.timeToLiquefiedP90"], 48.0);
  // A forecast with a missing series is not used.
  nodes::msg::CargoForecast bad = f;
  bad.heel_angle_rad_p90.pop_back();
  EXPECT_FALSE(from_forecast(bad).has_value());
  EXPECT_FALSE(from_forecast(nodes::msg::CargoForecast{}).has_value());
}

// Signal K with security on: holdwatch gets its token through the device access request that
// the server's administrator approves, keeps it readable by itself only and pushes with it; an
// acknowledgement from a client without a token or with a read-only one is refused by the server
// and changes nothing in the alert manager; the officer's reaches it; a restarted client uses the
// kept token; a revoked one leads to a new request.
TEST(SignalKSecurity, TokenByAccessRequestAndOnlyAnAuthorisedAcknowledgementCounts) {
  SignalKServer server(true);
  const int port = server.port();
  const std::string admin = server.login("admin"), officer = server.login("officer"),
                    viewer = server.login("viewer");
  ASSERT_FALSE(admin.empty());
  ASSERT_FALSE(officer.empty());
  ASSERT_FALSE(viewer.empty());

  predictor::AlertManager manager;
  const int hold1 = manager.add_rule(liquefaction_rule(1));
  TempDir state;
  ClientConfig config;
  config.port = port;
  config.token_file = state.path() + "/signalk.token";
  std::ofstream(config.token_file + ".request")
      << json{{"clientId", kHoldwatchClientId}}.dump() << "\n";
  SignalKClient client(manager, config);
  EXPECT_FALSE(client.connect());
  EXPECT_NE(client.error().find("waiting for the Signal K server's administrator"),
            std::string::npos)
      << client.error();
  EXPECT_FALSE(client.connect()) << "still pending";

  // The administrator approves the request (as on the server's admin page).
  const json requests = server.get("/skServer/security/access/requests", admin);
  ASSERT_TRUE(requests.is_array() && requests.size() == 1) << requests.dump();
  EXPECT_EQ(requests[0].value("accessIdentifier", ""), kHoldwatchClientId);
  ASSERT_EQ(server.approve_access_requests(), 1);
  bool up = false;
  for (int i = 0; i < 50 && !up; ++i) {
    up = client.connect();
    if (!up) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(up) << client.error();
  struct stat token_stat {};
  ASSERT_EQ(stat(config.token_file.c_str(), &token_stat), 0);
  EXPECT_EQ(token_stat.st_mode & 0777, 0600u);
  EXPECT_GT(token_stat.st_size, 20);

  manager.update(hold1, 1, 0.42, 0, "");
  ASSERT_TRUE(client.publish_alerts()) << client.error();
  json note;
  for (int i = 0; i < 100; ++i) {
    note = server.get(kNotif1, viewer);
    if (note.is_object() && note["value"].value("state", "") == "alarm") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(note["value"].value("state", ""), "alarm") << note.dump();
  const std::string ack_target =
      "/signalk/v2/api/notifications/" + note["value"]["id"].get<std::string>() + "/acknowledge";
  const auto ack_as = [&](const std::string& token) {
    return http_request("127.0.0.1", port, "POST", ack_target, {}, "application/json",
                        std::chrono::milliseconds(5000), token)
        .status;
  };
  const auto commands_within = [&](std::chrono::milliseconds how_long) {
    std::size_t n = 0;
    const auto end = std::chrono::steady_clock::now() + how_long;
    while (std::chrono::steady_clock::now() < end)
      n += client.poll(2, std::chrono::milliseconds(100)).size();
    return n;
  };
  // Without a token and with a read-only one: refused by the server; nothing reaches holdwatch.
  EXPECT_EQ(ack_as(""), 401);
  const int readonly_status = ack_as(viewer);
  EXPECT_TRUE(readonly_status == 401 || readonly_status == 403) << readonly_status;
  EXPECT_EQ(commands_within(std::chrono::milliseconds(1000)), 0u);
  EXPECT_EQ(manager.alerts()[static_cast<std::size_t>(hold1)].state,
            AlertState::kActiveUnacknowledged);
  // A forged notification in a delta from the officer's own client (the alarm shown as normal
  // and acknowledged): the ACL gives holdwatch's paths to holdwatch's device alone, so the server
  // drops it; displays still show the alarm, and holdwatch sees no command.
  WebSocketClient forger;
  ASSERT_TRUE(forger.connect("127.0.0.1", port, "/signalk/v1/stream?subscribe=none",
                             std::chrono::milliseconds(5000), officer))
      << forger.error();
  json forged = note["value"];
  forged["state"] = "normal";
  forged["status"]["acknowledged"] = true;
  forged["status"]["acknowledgedAt"] = "2026-12-21T00:00:00.000Z";
  ASSERT_TRUE(forger.send_text(
      json{{"context", "vessels.self"},
           {"updates",
            json::array(
                {{{"values", json::array({{{"path", "notifications.cargo.hold1.cargoLiquefaction"},
                                           {"value", forged}}})}}})}}
          .dump()));
  EXPECT_EQ(commands_within(std::chrono::milliseconds(1000)), 0u);
  EXPECT_EQ(manager.alerts()[static_cast<std::size_t>(hold1)].state,
            AlertState::kActiveUnacknowledged);
  const json shown = server.get(kNotif1, viewer);
  EXPECT_EQ(shown["value"].value("state", ""), "alarm") << shown.dump();
  EXPECT_FALSE(shown["value"]["status"].value("acknowledged", true)) << shown.dump();
  // The officer's acknowledgement counts.
  EXPECT_EQ(ack_as(officer), 200);
  for (int i = 0; i < 30 && manager.alerts()[static_cast<std::size_t>(hold1)].state !=
                                AlertState::kActiveAcknowledged;
       ++i) {
    for (const DisplayCommand& c : client.poll(3, std::chrono::milliseconds(100))) {
      EXPECT_TRUE(c.result.accepted) << c.result.reason;
    }
  }
  EXPECT_EQ(manager.alerts()[static_cast<std::size_t>(hold1)].state,
            AlertState::kActiveAcknowledged);

  // A restarted bridge reads the kept token: no new request.
  SignalKClient restarted(manager, config);
  EXPECT_TRUE(restarted.connect()) << restarted.error();
  // A token the server no longer knows (as after the administrator revoked it): forgotten, and
  // a new access request is made.
  std::ofstream(config.token_file) << "not-a-token\n";
  SignalKClient revoked(manager, config);
  EXPECT_FALSE(revoked.connect());
  EXPECT_NE(revoked.error().find("refused holdwatch's token"), std::string::npos)
      << revoked.error();
  EXPECT_FALSE(revoked.connect());
  EXPECT_NE(revoked.error().find("waiting for the Signal K server's administrator"),
            std::string::npos)
      << revoked.error();
  EXPECT_EQ(server.get("/skServer/security/access/requests", admin).size(), 1u);
  EXPECT_TRUE(server.process().running()) << server.process().logTail();
  server.process().stop();
}

}  // namespace
}  // namespace holdwatch::bridge::signalk
