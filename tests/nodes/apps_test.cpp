// The node apps on the in-process bus: the voyage of the T1 scene (contents, determinism), the
// IMU conversion, bad input flagged without a crash, and acknowledgements.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "nodes/predictor_app.hpp"
#include "nodes/transport/inprocess_transport.hpp"
#include "nodes/voyage.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

namespace msg = holdwatch::nodes::msg;
namespace tr = holdwatch::nodes::transport;
namespace hn = holdwatch::nodes;

namespace {

const std::string kScene =
    std::string(HOLDWATCH_SOURCE_DIR) + "/launch_configs/scenes/t1_small_voyage.yaml";

const holdwatch::scene::Scene& scene() {
  static const holdwatch::scene::Scene s = holdwatch::scene::load_scene(kScene);
  return s;
}

msg::Imu imu_at(double t, double roll) {
  msg::Imu m;
  m.header.stamp_ns = msg::fromSeconds(t);
  m.header.frame_id = "imu_link";
  m.orientation.x = std::sin(0.5 * roll);
  m.orientation.w = std::cos(0.5 * roll);
  m.orientation_covariance_rad2[0] = 1e-6;
  m.angular_velocity_rad_s.x = 0.0;
  m.linear_acceleration_m_s2.z = 9.81;
  return m;
}

}  // namespace

TEST(SensorSchema, ReadsTheT1Sensors) {
  ASSERT_TRUE(scene().sensors);
  ASSERT_TRUE(scene().sensors->imu);
  EXPECT_EQ(scene().sensors->imu->rate, 100);
  ASSERT_EQ(scene().sensors->pore_pressure.size(), 2u);
  EXPECT_EQ(scene().sensors->pore_pressure[1].faults.size(), 1u);
  EXPECT_EQ(scene().sensors->pore_pressure[1].faults[0].kind,
            holdwatch::sensors::PressureFault::kDropout);
  const std::string base =
      "hold: {shape: rectangle, width_m: 1, height_m: 1}\ncargo: {particles: {count: 4, radius_m: "
      "0.05}}\n";
  EXPECT_THROW(
      holdwatch::scene::load_scene_text(base + "sensors: {imu: {rate_hz: 50}}\n", "x.yaml"),
      holdwatch::scene::SceneError);  // no dynamic hull
}

TEST(PredictorApp, RollFromTheQuaternion) {
  for (double roll : {-0.7, -0.1, 0.0, 0.25, 1.1}) {
    const holdwatch::predictor::ImuInput in = hn::PredictorApp::to_imu_input(imu_at(2.5, roll), 0);
    EXPECT_NEAR(in.roll, roll, 1e-12);
    EXPECT_EQ(in.stamp, 2.5);
    EXPECT_EQ(in.orientation_covariance0, 1e-6);
    EXPECT_EQ(in.frame_id, "imu_link");
  }
}

TEST(Voyage, T1PublishesEveryOutputAndRepeatsExactly) {
  hn::VoyageConfig c;
  c.duration_s = 30;
  int printed = 0;
  const hn::VoyageResult a = hn::run_voyage(scene(), c, [&](const msg::StabilityWarning& w) {
    EXPECT_FALSE(hn::describe(w).empty());
    ++printed;
  });
  EXPECT_EQ(a.simulator.imu_published, 3001u);
  EXPECT_EQ(a.predictor.imu_accepted, 3001u);
  EXPECT_EQ(a.predictor.late_dropped, 0u);
  ASSERT_EQ(a.states.size(), 1u);
  EXPECT_GE(a.states[0].size(), 30u);
  EXPECT_GE(a.forecasts.size(), 1u);
  EXPECT_FALSE(a.warnings.empty());
  EXPECT_EQ(printed, static_cast<int>(a.warnings.size()));
  const hn::VoyageResult b = hn::run_voyage(scene(), c);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.forecasts, b.forecasts);
}

// /cargo/<k>/state carries the nowcast ensemble's spread: ordered percentiles that bracket the
// mean, at least one member, and with a single member the percentiles are the value itself.
TEST(PredictorApp, PublishedStatesCarryTheNowcastEnsemble) {
  hn::VoyageConfig c;
  c.duration_s = 10;
  const hn::VoyageResult r = hn::run_voyage(scene(), c);
  ASSERT_EQ(r.states.size(), 1u);
  ASSERT_GE(r.states[0].size(), 5u);
  for (const msg::CargoState& s : r.states[0]) {
    SCOPED_TRACE("t " + std::to_string(msg::toSeconds(s.header.stamp_ns)));
    EXPECT_GE(s.ensemble_members, 1);
    EXPECT_LE(s.liquefied_fraction_p10, s.liquefied_fraction_p50);
    EXPECT_LE(s.liquefied_fraction_p50, s.liquefied_fraction_p90);
    EXPECT_GE(s.liquefied_fraction_p10, 0.0);
    EXPECT_LE(s.liquefied_fraction_p90, 1.0);
    EXPECT_LE(s.cargo_moment_nm_p10, s.cargo_moment_nm_p50);
    EXPECT_LE(s.cargo_moment_nm_p50, s.cargo_moment_nm_p90);
    EXPECT_TRUE(std::isfinite(s.cargo_moment_nm_p10) && std::isfinite(s.cargo_moment_nm_p90));
    EXPECT_GE(s.saturation_spread, 0.0);
    EXPECT_TRUE(std::isfinite(s.saturation_spread));
    if (s.ensemble_members == 1) {
      EXPECT_EQ(s.liquefied_fraction_p10, s.liquefied_fraction);
      EXPECT_EQ(s.liquefied_fraction_p50, s.liquefied_fraction);
      EXPECT_EQ(s.liquefied_fraction_p90, s.liquefied_fraction);
      EXPECT_EQ(s.cargo_moment_nm_p50, s.cargo_moment_nm);
      EXPECT_EQ(s.saturation_spread, 0.0);
    }
  }
}

// With an ensemble nowcast the states carry its members and their spread, and /diagnostics says
// how many members each hold's nowcast has.
TEST(PredictorApp, AnEnsembleNowcastPublishesItsMembersAndSpread) {
  const holdwatch::scene::Scene s = holdwatch::scene::load_scene(
      kScene, {holdwatch::scene::parse_override("predictor.ensemble.members=4")});
  hn::VoyageConfig c;
  c.duration_s = 10;
  const hn::VoyageResult r = hn::run_voyage(s, c);
  ASSERT_EQ(r.states.size(), 1u);
  ASSERT_FALSE(r.states[0].empty());
  double largest_spread = 0;
  for (const msg::CargoState& state : r.states[0]) {
    EXPECT_EQ(state.ensemble_members, 4);
    EXPECT_LE(state.liquefied_fraction_p10, state.liquefied_fraction_p90);
    EXPECT_LE(state.cargo_moment_nm_p10, state.cargo_moment_nm_p90);
    largest_spread = std::max(largest_spread, state.saturation_spread);
  }
  EXPECT_GT(largest_spread, 0.0) << "the members draw their moisture";
  bool members_shown = false;
  for (const auto& status : r.last_predictor_diagnostics.status) {
    for (const auto& kv : status.values) {
      if (kv.key.rfind("nowcast_members_", 0) == 0) {
        EXPECT_EQ(kv.value, "4");
        members_shown = true;
      }
    }
  }
  EXPECT_TRUE(members_shown);
}

TEST(PredictorApp, BadInputIsCountedNotFatal) {
  auto bus = std::make_shared<tr::InProcessBus>();
  tr::InProcessTransport t(bus);
  hn::PredictorAppConfig c;
  c.deterministic = true;
  c.hold_back_s = 0;
  hn::PredictorApp app(t, *scene().predictor, c);
  for (int i = 0; i < 200; ++i) app.on_imu(imu_at(0.01 * i, 0.05 * std::sin(0.5 * i * 0.01)));
  msg::Imu nan = imu_at(2.5, 0.0);
  nan.orientation.x = std::numeric_limits<double>::quiet_NaN();
  app.on_imu(nan);
  msg::Imu degrees = imu_at(2.6, 0.0);
  degrees.angular_velocity_rad_s.x = 20.0;  // deg/s sent as rad/s
  app.on_imu(degrees);
  msg::Imu frame = imu_at(2.7, 0.0);
  frame.header.frame_id = "somewhere";
  app.on_imu(frame);
  app.on_imu(imu_at(1.0, 0.0));  // behind what was already used
  msg::FluidPressure p;
  p.header.stamp_ns = msg::fromSeconds(2.8);
  p.fluid_pressure_pa = std::numeric_limits<double>::infinity();
  app.on_pressure(1, 0, p);
  app.on_imu(imu_at(2.9, 0.0));
  app.finish();
  EXPECT_EQ(app.stats().imu_accepted, 201u);
  EXPECT_EQ(app.stats().imu_rejected, 3u);
  EXPECT_EQ(app.stats().late_dropped, 1u);
  EXPECT_EQ(app.stats().pressure_rejected, 1u);
  EXPECT_GE(app.stats().imu_issues[static_cast<int>(holdwatch::predictor::InputIssue::kNonFinite)],
            1u);
  EXPECT_NEAR(app.time(), 2.9, 1e-9);
}

TEST(PredictorApp, AcknowledgementReachesTheAlertManager) {
  auto bus = std::make_shared<tr::InProcessBus>();
  tr::InProcessTransport t(bus), bridge(bus);
  std::vector<msg::StabilityWarning> warnings;
  bridge.subscribe(tr::topics::stabilityWarning(),
                   [&](const msg::StabilityWarning& w) { warnings.push_back(w); });
  hn::PredictorAppConfig c;
  c.deterministic = true;
  c.hold_back_s = 0;
  hn::PredictorApp app(t, *scene().predictor, c);
  msg::StabilityAck ack;
  ack.alert_id = 9105;  // heel from cargo shift: normal, so the command is refused
  ack.instance = 0;
  bridge.publish(tr::topics::stabilityAck(), ack);
  ack.alert_id = 424242;  // no such alert
  bridge.publish(tr::topics::stabilityAck(), ack);
  t.spinOnce();
  EXPECT_EQ(app.stats().acks, 2u);
  EXPECT_EQ(app.stats().acks_refused, 2u);
}

TEST(PredictorApp, AnAckCommandOutsideTheEnumOnlyAsksForARepeat) {
  EXPECT_EQ(hn::PredictorApp::to_core(msg::AckCommand::kAcknowledge),
            holdwatch::predictor::AckCommand::kAcknowledge);
  EXPECT_EQ(hn::PredictorApp::to_core(msg::AckCommand::kTransfer),
            holdwatch::predictor::AckCommand::kTransferResponsibility);
  // A damaged command must never acknowledge or silence an alarm.
  EXPECT_EQ(hn::PredictorApp::to_core(static_cast<msg::AckCommand>(0)),
            holdwatch::predictor::AckCommand::kRequestRepeat);
  EXPECT_EQ(hn::PredictorApp::to_core(static_cast<msg::AckCommand>(99)),
            holdwatch::predictor::AckCommand::kRequestRepeat);
}
