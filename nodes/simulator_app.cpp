#include "nodes/simulator_app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/format.hpp"
#include "sim_core/liquefaction/cargo_liquefaction.hpp"

namespace holdwatch::nodes {
namespace {

// Cubic Hermite of (x, v) between two hull states: value and rate at t.
void hermite(const hull::RollState& a, const hull::RollState& b, double t, double& x, double& v) {
  const double h = b.time - a.time;
  if (h <= 0) {
    x = b.roll;
    v = b.roll_rate;
    return;
  }
  const double s = std::clamp((t - a.time) / h, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  x = (2 * s3 - 3 * s2 + 1) * a.roll + (s3 - 2 * s2 + s) * h * a.roll_rate +
      (-2 * s3 + 3 * s2) * b.roll + (s3 - s2) * h * b.roll_rate;
  v = ((6 * s2 - 6 * s) * a.roll + (3 * s2 - 4 * s + 1) * h * a.roll_rate +
       (-6 * s2 + 6 * s) * b.roll + (3 * s2 - 2 * s) * h * b.roll_rate) /
      h;
}

}  // namespace

SimulatorApp::SimulatorApp(transport::Transport& transport, const scene::Scene& scene,
                           const SimulatorConfig& config)
    : transport_(transport), config_(config), imu_topic_(transport::topics::hullImu()) {
  if (!scene.hull || scene.hull->type != scene::HullComponent::Type::kDynamic) {
    throw std::invalid_argument(
        scene.file + ": the simulator needs a scene with a dynamic hull (hull.type: dynamic)");
  }
  if (!(config_.rate > 0) || !std::isfinite(config_.rate))
    throw std::invalid_argument("simulator rate must be > 0");
  const coupled::WavesDef waves = scene.waves ? *scene.waves : coupled::WavesDef{};
  sim_ = std::make_unique<coupled::ShipCargoSimulation>(scene.hull->ship, waves, scene.hull->holds);
  duration_ = config_.duration_s > 0 ? config_.duration_s
                                     : (scene.cargo ? scene.cargo->time.duration : 0.0);
  gravity_ = scene.cargo ? scene.cargo->gravity : kGravity;
  imu_topic_.qos = config_.sensor_qos;
  if (scene.sensors && scene.sensors->imu) {
    imu_ = std::make_unique<sensors::ImuModel>(*scene.sensors->imu);
    transport_.advertise(imu_topic_);
  }
  if (scene.sensors) {
    for (const sensors::PressureSensorDef& d : scene.sensors->pore_pressure) {
      PressureChannel c{
          sensors::PressureSensorModel(d), transport::topics::porePressure(d.hold, d.index),
          "hold_" + std::to_string(d.hold) + "_pore_pressure_" + std::to_string(d.index), 0.0};
      c.topic.qos = config_.sensor_qos;
      transport_.advertise(c.topic);
      pressure_.push_back(std::move(c));
    }
  }
  transport_.advertise(transport::topics::truth());
  transport_.advertise(transport::topics::diagnostics());
  if (config_.publish_clock) transport_.advertise(transport::topics::clock());
  sim_->observe(observation_);
}

SimulatorApp::~SimulatorApp() = default;

bool SimulatorApp::done() const {
  return sim_->stopped() || sim_->time() >= duration_ - 1e-12;
}

void SimulatorApp::publish_imu(const sensors::ImuSample& s) {
  msg::Imu m;
  m.header.seq = imu_seq_++;
  m.header.stamp_ns = stamp(s.stamp);
  m.header.frame_id = "imu_link";
  m.orientation.x = std::sin(0.5 * s.roll);
  m.orientation.w = std::cos(0.5 * s.roll);
  const sensors::ImuDef& d = imu_->def();
  m.orientation_covariance_rad2 = {d.roll_noise * d.roll_noise, 0, 0, 0, -1, 0, 0, 0, -1};
  m.angular_velocity_rad_s.x = s.roll_rate;
  m.angular_velocity_covariance_rad2_s2 = {d.rate_noise * d.rate_noise, 0, 0, 0, -1, 0, 0, 0, -1};
  m.linear_acceleration_m_s2.y = s.accel_y;
  m.linear_acceleration_m_s2.z = s.accel_z;
  const double a2 = d.accel_noise * d.accel_noise;
  m.linear_acceleration_covariance_m2_s4 = {-1, 0, 0, 0, a2, 0, 0, 0, a2};
  imu_pending_.push_back({s.delivery, std::move(m)});
}

double SimulatorApp::true_pore_pressure(const sensors::PressureSensorDef& d) const {
  const dem::CargoModel& m = sim_->cargo(static_cast<std::size_t>(d.hold - 1));
  const liquefaction::CargoLiquefaction* liq = liquefaction::liquefaction_of(m);
  if (!liq) return 0.0;  // a dry cargo has no pore water
  const dem::ParticleArrays& p = m.particles();
  double sum = 0, best = 1e300, nearest = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::hypot(p.y[i] - d.y, p.z[i] - d.z);
    if (r <= d.radius) {
      sum += liq->pore_pressure(i);
      ++n;
    }
    if (r < best) {
      best = r;
      nearest = liq->pore_pressure(i);
    }
  }
  return n > 0 ? sum / n : nearest;
}

void SimulatorApp::publish_truth() {
  sim_->observe(observation_);
  msg::Truth m;
  m.header.stamp_ns = stamp(observation_.time);
  m.header.frame_id = "base_link";
  m.roll_rad = observation_.roll;
  m.heel_rad = observation_.static_heel.angle;
  for (std::size_t i = 0; i < observation_.holds.size(); ++i) {
    m.holds.push_back({static_cast<std::int32_t>(i + 1), observation_.holds[i].liquefied_fraction,
                       observation_.holds[i].moment});
  }
  transport_.publish(transport::topics::truth(), m);
  ++stats_.truth_published;
}

void SimulatorApp::publish_diagnostics() {
  msg::DiagnosticArray a;
  a.header.stamp_ns = stamp(sim_->time());
  msg::DiagnosticStatus s;
  s.name = config_.node_name + ": simulation";
  s.hardware_id = "simulator";
  s.level = sim_->failed()     ? msg::DiagnosticLevel::kError
            : sim_->capsized() ? msg::DiagnosticLevel::kWarn
                               : msg::DiagnosticLevel::kOk;
  s.message = sim_->failed()     ? "simulation failed: " + sim_->failure()
              : sim_->capsized() ? "capsized at " + fmt(sim_->capsize_time()) + " s"
                                 : "running";
  const auto kv = [&](const std::string& k, const std::string& v) { s.values.push_back({k, v}); };
  kv("time_s", fmt(sim_->time()));
  kv("duration_s", fmt(duration_));
  kv("coupling_interval_s", fmt(sim_->interval()));
  kv("wall_s", fmt(stats_.wall_seconds));
  kv("real_time_factor", fmt(stats_.wall_seconds > 0 ? sim_->time() / stats_.wall_seconds : 0.0));
  kv("imu_published", std::to_string(stats_.imu_published));
  kv("imu_dropped", std::to_string(stats_.imu_dropped));
  kv("pressure_published", std::to_string(stats_.pressure_published));
  kv("pressure_dropped", std::to_string(stats_.pressure_dropped));
  kv("roll_rad", fmt(sim_->roll_state().roll));
  transport::reportHealth(transport_, s);
  a.status.push_back(std::move(s));
  transport_.publish(transport::topics::diagnostics(), a);
  ++stats_.diagnostics_published;
}

void SimulatorApp::flush_pending(double t) {
  while (!imu_pending_.empty() && imu_pending_.front().delivery <= t + 1e-12) {
    transport_.publish(imu_topic_, imu_pending_.front().message);
    ++stats_.imu_published;
    imu_pending_.pop_front();
  }
}

void SimulatorApp::sample_due(double t_sim) {
  // The last coupling step may pass the duration: nothing is sampled beyond it.
  const double t = std::min(t_sim, duration_);
  for (PressureChannel& c : pressure_) {
    while (c.next <= t + 1e-12) {
      sensors::PressureSample s;
      if (c.model.measure(c.next, true_pore_pressure(c.model.def()), s)) {
        msg::FluidPressure m;
        m.header.stamp_ns = stamp(s.stamp);
        m.header.frame_id = c.frame_id;
        m.fluid_pressure_pa = s.pressure;
        m.variance_pa2 = s.variance;
        transport_.publish(c.topic, m);
        ++stats_.pressure_published;
      } else {
        ++stats_.pressure_dropped;
      }
      c.next += c.model.period();
    }
  }
  if (t + 1e-12 >= next_truth_) {
    publish_truth();
    while (next_truth_ <= t + 1e-12) next_truth_ += config_.truth_period_s;
  }
  if (config_.publish_clock && t + 1e-12 >= next_clock_) {
    // The newest tick of the clock grid that the simulation has reached.
    long tick = std::lround(std::floor((t + 1e-12) / config_.clock_period_s));
    transport_.publish(transport::topics::clock(),
                       msg::Clock{stamp(static_cast<double>(tick) * config_.clock_period_s)});
    ++stats_.clock_published;
    next_clock_ = static_cast<double>(tick + 1) * config_.clock_period_s;
  }
  if (t + 1e-12 >= next_diagnostics_) {
    publish_diagnostics();
    while (next_diagnostics_ <= t + 1e-12) next_diagnostics_ += config_.diagnostics_period_s;
  }
}

void SimulatorApp::step_to(double t) {
  const auto w0 = std::chrono::steady_clock::now();
  t = std::min(t, duration_);
  if (sim_->time() == 0 && stats_.truth_published == 0) sample_due(0.0);
  while (sim_->time() < t - 1e-12 && !sim_->stopped()) {
    const hull::RollState before = sim_->roll_state();
    sim_->step();
    const hull::RollState& after = sim_->roll_state();
    if (imu_) {
      // IMU samples at k / rate inside this coupling step, from the Hermite of the hull state.
      for (;;) {
        const double ts = static_cast<double>(imu_count_) * imu_->period();
        if (ts > after.time + 1e-12 || ts > duration_ + 1e-12) break;
        dem::HoldKinematics k;
        hermite(before, after, ts, k.roll, k.roll_rate);
        k.roll_acceleration =
            before.roll_accel +
            (after.roll_accel - before.roll_accel) *
                (after.time > before.time ? (ts - before.time) / (after.time - before.time) : 1.0);
        sensors::ImuSample s;
        if (imu_->measure(ts, k, gravity_, s)) {
          publish_imu(s);
        } else {
          ++stats_.imu_dropped;
        }
        ++imu_count_;
      }
    }
    flush_pending(after.time);
    sample_due(after.time);
  }
  if (sim_->stopped() && !reported_stop_) {
    reported_stop_ = true;
    publish_diagnostics();
  }
  stats_.wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
}

int SimulatorApp::run(const std::atomic<bool>* stop) {
  using Clock = std::chrono::steady_clock;
  if (config_.wait_for_subscribers > 0) {
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(config_.wait_timeout_s));
    bool all = !imu_ || transport_.waitForSubscribers(
                            imu_topic_.name, static_cast<std::size_t>(config_.wait_for_subscribers),
                            timeout);
    for (const PressureChannel& c : pressure_) {
      all =
          all && transport_.waitForSubscribers(
                     c.topic.name, static_cast<std::size_t>(config_.wait_for_subscribers), timeout);
    }
    if (!all) return 3;
  }
  const auto start = Clock::now();
  const double slice = 0.01;  // [s] of simulated time between pacing checks
  while (!done() && !(stop && stop->load())) {
    const double target = std::min(duration_, sim_->time() + slice);
    step_to(target);
    transport_.spinOnce();
    if (config_.real_time) {
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(sim_->time() / config_.rate)));
    }
  }
  finish();
  return sim_->failed() ? 1 : 0;
}

void SimulatorApp::finish() {
  flush_pending(1e300);
  publish_diagnostics();
}

std::string SimulatorApp::summary() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "%.2f s simulated in %.2f s wall, %llu IMU, %llu pressure samples", time(),
                stats_.wall_seconds, static_cast<unsigned long long>(stats_.imu_published),
                static_cast<unsigned long long>(stats_.pressure_published));
  return line;
}

}  // namespace holdwatch::nodes
