#include "nodes/predictor_app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "nodes/member_threads.hpp"
#include "sim_core/common/constants.hpp"
#include "sim_core/common/format.hpp"

namespace holdwatch::nodes {
namespace {

namespace tr = transport;
using predictor::InputIssue;
using predictor::InputVerdict;

constexpr msg::TimeNs kSecondNs = 1000000000LL;
// A stamp more than this ahead of the IMU watermark moves it only when it repeats (clock jump).
constexpr msg::TimeNs kMaxWatermarkJumpNs = 10 * kSecondNs;

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

msg::AlertPriority to_msg(predictor::AlertPriority p) {
  switch (p) {
    case predictor::AlertPriority::kCaution:
      return msg::AlertPriority::kCaution;
    case predictor::AlertPriority::kWarning:
      return msg::AlertPriority::kWarning;
    case predictor::AlertPriority::kAlarm:
      return msg::AlertPriority::kAlarm;
  }
  return msg::AlertPriority::kAlarm;
}

msg::AlertState to_msg(predictor::AlertState s) {
  switch (s) {
    case predictor::AlertState::kNormal:
      return msg::AlertState::kNormal;
    case predictor::AlertState::kActiveUnacknowledged:
      return msg::AlertState::kActiveUnacknowledged;
    case predictor::AlertState::kActiveAcknowledged:
      return msg::AlertState::kActiveAcknowledged;
    case predictor::AlertState::kActiveSilenced:
      return msg::AlertState::kActiveSilenced;
    case predictor::AlertState::kRectifiedUnacknowledged:
      return msg::AlertState::kRectifiedUnacknowledged;
  }
  return msg::AlertState::kNormal;
}

std::string snake(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == ' ') ? '_' : c;
  return out;
}

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids)
    s += (s.empty() ? "" : " ") + std::to_string(id / 100) + "/" + std::to_string(id % 100);
  return s.empty() ? "none" : s;
}

}  // namespace

PredictorApp::PredictorApp(tr::Transport& transport, const predictor::PredictorDef& def,
                           const PredictorAppConfig& config)
    : transport_(transport), config_(config), predictor_(def), imu_topic_(tr::topics::hullImu()) {
  if (!(config_.hold_back_s >= 0) || !(config_.state_period_s >= 0) ||
      !(config_.assess_period_s > 0) || !(config_.warning_cyclic_s > 0) ||
      !(config_.diagnostics_period_s > 0)) {
    throw std::invalid_argument("predictor node: periods must be > 0 (state period >= 0)");
  }
  imu_topic_.qos = config_.sensor_qos;
  for (const predictor::MonitoredHoldDef& h : def.holds) {
    state_topics_.push_back(tr::topics::cargoState(h.hold));
    transport_.advertise(state_topics_.back());
  }
  transport_.advertise(tr::topics::cargoForecast());
  transport_.advertise(tr::topics::stabilityWarning());
  transport_.advertise(tr::topics::diagnostics());
  transport_.subscribe(imu_topic_, [this](const msg::Imu& m) { on_imu(m); });
  for (const predictor::MonitoredHoldDef& h : def.holds) {
    for (const predictor::SensorPlacement& s : h.sensors) {
      tr::Topic<msg::FluidPressure> t = tr::topics::porePressure(h.hold, s.index);
      t.qos = config_.sensor_qos;
      const int hold = h.hold, index = s.index;
      transport_.subscribe(
          t, [this, hold, index](const msg::FluidPressure& m) { on_pressure(hold, index, m); });
    }
  }
  transport_.subscribe(tr::topics::stabilityAck(),
                       [this](const msg::StabilityAck& m) { on_ack(m); });
  if (config_.use_sim_time) {
    transport_.subscribe(tr::topics::clock(), [this](const msg::Clock& m) { on_clock(m); });
  }
  forecast_members_next_ = def.forecast.members;
  last_input_wall_ = wall_seconds();
  // One status at start: tells peers (and tests) that the node is up and subscribed.
  publish_diagnostics(0.0);
}

PredictorApp::~PredictorApp() {
  if (forecast_in_flight_) forecast_future_.wait();
}

predictor::ImuInput PredictorApp::to_imu_input(const msg::Imu& m, msg::TimeNs origin_ns) {
  predictor::ImuInput in;
  in.stamp = msg::toSeconds(m.header.stamp_ns - origin_ns);
  in.frame_id = m.header.frame_id;
  const msg::Quaternion& q = m.orientation;
  in.roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  in.roll_rate = m.angular_velocity_rad_s.x;
  in.accel_y = m.linear_acceleration_m_s2.y;
  in.accel_z = m.linear_acceleration_m_s2.z;
  in.orientation_covariance0 = m.orientation_covariance_rad2[0];
  return in;
}

predictor::AckCommand PredictorApp::to_core(msg::AckCommand c) {
  switch (c) {
    case msg::AckCommand::kAcknowledge:
      return predictor::AckCommand::kAcknowledge;
    case msg::AckCommand::kSilence:
      return predictor::AckCommand::kSilence;
    case msg::AckCommand::kTransfer:
      return predictor::AckCommand::kTransferResponsibility;
    case msg::AckCommand::kRequestRepeat:
      return predictor::AckCommand::kRequestRepeat;
  }
  // A value outside the enum must never acknowledge or silence an alarm: a repeat is harmless.
  return predictor::AckCommand::kRequestRepeat;
}

msg::StabilityWarning PredictorApp::to_warning(const predictor::Alert& a, msg::TimeNs stamp_ns) {
  msg::StabilityWarning w;
  w.header.stamp_ns = stamp_ns;
  w.header.frame_id = "base_link";
  w.priority = to_msg(a.priority);
  w.state = to_msg(a.state);
  w.alert_id = a.code;
  w.instance = a.instance;
  w.revision = a.revision;
  w.escalation_count = a.escalation_count;
  w.text = a.title;
  w.cause = a.cause.empty() ? a.text : a.text + " (" + a.cause + ")";
  w.time_to_breach_s = a.time_to_breach;
  w.source_quantity = a.id;
  w.value = a.value;
  w.threshold = a.threshold;
  return w;
}

void PredictorApp::set_origin(msg::TimeNs stamp_ns) {
  if (have_origin_) return;
  have_origin_ = true;
  // Unix-time stamps (after 1971): keep the whole second of the first one as the origin.
  origin_ns_ = stamp_ns > 365LL * 86400LL * kSecondNs ? (stamp_ns / kSecondNs) * kSecondNs : 0;
  // Live, the receive clock restarts on the data's time line: a diagnostics time scheduled on
  // it before the origin (Unix seconds) would otherwise not come round again.
  if (!config_.deterministic) next_diagnostics_ = -1e300;
}

double PredictorApp::now() const {
  if (config_.deterministic) return predictor_.time();
  if (config_.use_sim_time) return msg::toSeconds(clock_ns_ - origin_ns_);
  const msg::TimeNs wall = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  return msg::toSeconds(wall - origin_ns_);
}

bool PredictorApp::beyond_duration(msg::TimeNs stamp_ns) const {
  return config_.duration_s > 0 && stamp_ns - origin_ns_ > msg::fromSeconds(config_.duration_s);
}

bool PredictorApp::reached_duration() const {
  if (config_.duration_s <= 0 || !have_imu_) return false;
  if (config_.deterministic) {
    return newest_imu_ns_ - msg::fromSeconds(config_.hold_back_s) >=
           origin_ns_ + msg::fromSeconds(config_.duration_s);
  }
  return predictor_.time() >= config_.duration_s - 1e-9;
}

void PredictorApp::on_clock(const msg::Clock& m) {
  clock_ns_ = std::max(clock_ns_, m.clock_ns);
  have_clock_ = true;
}

void PredictorApp::on_imu(const msg::Imu& m) {
  const double w0 = wall_seconds();
  last_input_wall_ = w0;
  ++stats_.imu_received;
  if (config_.use_sim_time && !have_clock_ && !config_.deterministic) {
    ++stats_.before_first_clock;
    return;
  }
  set_origin(m.header.stamp_ns);
  if (config_.deterministic) {
    const msg::TimeNs s = m.header.stamp_ns;
    if (s <= released_ns_) {
      ++stats_.late_dropped;
    } else if (beyond_duration(s)) {
      ++stats_.beyond_duration;
    } else {
      Input in;
      in.kind = 1;
      in.imu = m;
      buffer_input(InputKey{s, 1, 0, 0, arrival_++}, std::move(in));
    }
    // The watermark follows the IMU stream; a single stamp far ahead (a bad clock) does not
    // move it, five in a row do (the clock jumped).
    if (!have_imu_ || s - newest_imu_ns_ <= kMaxWatermarkJumpNs) {
      imu_jumps_ = 0;
      if (!have_imu_ || s > newest_imu_ns_) newest_imu_ns_ = s;
    } else if (++imu_jumps_ >= 5) {
      imu_jumps_ = 0;
      newest_imu_ns_ = s;
    }
    have_imu_ = true;
    release_buffered(newest_imu_ns_ - msg::fromSeconds(config_.hold_back_s));
  } else {
    have_imu_ = true;
    const double t_now = now();
    use_imu(m, t_now);
    after_input(t_now, true);
  }
  stats_.processing_wall_s += wall_seconds() - w0;
}

void PredictorApp::on_pressure(int hold, int index, const msg::FluidPressure& m) {
  const double w0 = wall_seconds();
  last_input_wall_ = w0;
  ++stats_.pressure_received;
  if (config_.use_sim_time && !have_clock_ && !config_.deterministic) {
    ++stats_.before_first_clock;
    return;
  }
  set_origin(m.header.stamp_ns);
  if (config_.deterministic) {
    if (m.header.stamp_ns <= released_ns_ || beyond_duration(m.header.stamp_ns)) {
      if (m.header.stamp_ns <= released_ns_) {
        ++stats_.late_dropped;
      } else {
        ++stats_.beyond_duration;
      }
      return;
    }
    Input in;
    in.kind = 0;
    in.hold = hold;
    in.index = index;
    in.pressure = m;
    buffer_input(InputKey{m.header.stamp_ns, 0, hold, index, arrival_++}, std::move(in));
  } else {
    const double t_now = now();
    use_pressure(hold, index, m, t_now);
    after_input(t_now, false);
  }
  stats_.processing_wall_s += wall_seconds() - w0;
}

void PredictorApp::on_ack(const msg::StabilityAck& m) {
  ++stats_.acks;
  const predictor::CommandResult r =
      predictor_.alerts().command(m.alert_id, m.instance, to_core(m.command), predictor_.time());
  if (!r.accepted) ++stats_.acks_refused;
  publish_changed_warnings(m.command == msg::AckCommand::kRequestRepeat);
}

void PredictorApp::use_imu(const msg::Imu& m, double t_now) {
  const predictor::GuardResult r = predictor_.on_imu(to_imu_input(m, origin_ns_), t_now);
  ++stats_.imu_issues[static_cast<std::size_t>(r.issue)];
  if (r.verdict == InputVerdict::kRejected) {
    ++stats_.imu_rejected;
    return;
  }
  ++stats_.imu_accepted;
  predictor_.advance();
}

void PredictorApp::use_pressure(int hold, int index, const msg::FluidPressure& m, double t_now) {
  const predictor::GuardResult r = predictor_.on_pressure(
      hold, index, msg::toSeconds(m.header.stamp_ns - origin_ns_), m.fluid_pressure_pa, t_now);
  ++stats_.pressure_issues[static_cast<std::size_t>(r.issue)];
  if (r.verdict == InputVerdict::kRejected) {
    ++stats_.pressure_rejected;
  } else {
    ++stats_.pressure_accepted;
  }
}

void PredictorApp::buffer_input(const InputKey& key, Input&& in) {
  buffer_.emplace(key, std::move(in));
  if (buffer_.size() > config_.max_buffered_inputs) {
    // Full: drop the input furthest from release (newest stamp: a flood's tail or a stamp far
    // ahead); what is due keeps its order.
    buffer_.erase(std::prev(buffer_.end()));
    ++stats_.buffer_overflow_dropped;
  }
  stats_.max_buffered = std::max(stats_.max_buffered, buffer_.size());
}

std::uint64_t PredictorApp::dropped_inputs() const {
  const auto flood = static_cast<std::size_t>(InputIssue::kFlood);
  return stats_.imu_issues[flood] + stats_.pressure_issues[flood] + stats_.buffer_overflow_dropped +
         stats_.late_dropped;
}

void PredictorApp::release_buffered(msg::TimeNs up_to_ns) {
  while (!buffer_.empty() && std::get<0>(buffer_.begin()->first) <= up_to_ns) {
    auto node = buffer_.extract(buffer_.begin());
    const Input& in = node.mapped();
    released_ns_ = std::get<0>(node.key());
    // Data time is the receive clock here: the guards judge stamps against it.
    const double t_data = msg::toSeconds(released_ns_ - origin_ns_);
    if (in.kind == 1) {
      use_imu(in.imu, t_data);
    } else {
      use_pressure(in.hold, in.index, in.pressure, t_data);
    }
    after_input(t_data, in.kind == 1);
  }
}

void PredictorApp::after_input(double t_now, bool imu_used) {
  const double t = predictor_.time();
  if (config_.state_period_s == 0) {
    if (imu_used) publish_states();
  } else if (t >= next_state_) {
    publish_states();
    next_state_ = (std::floor(t / config_.state_period_s + 1e-9) + 1) * config_.state_period_s;
  }
  if (t >= next_assess_) {
    next_assess_ = (std::floor(t / config_.assess_period_s + 1e-9) + 1) * config_.assess_period_s;
    predictor_.assess(t);
    publish_changed_warnings(false);
    const double period = predictor_.def().forecast.period;
    if (pending_forecast_ && t + 1e-9 >= last_forecast_start_ + config_.forecast_latency_s) {
      take_effect(*pending_forecast_, t);
      pending_forecast_.reset();
    }
    if (!forecast_in_flight_ && !pending_forecast_ && predictor_.forecast_due(t) &&
        t - last_forecast_start_ >= period) {
      last_forecast_start_ = t;
      if (config_.deterministic) {
        predictor::ForecastResult f =
            predictor_.forecast(0, member_threads(predictor_.def().forecast.threads));
        stats_.last_forecast_wall_s = f.wall_seconds;
        stats_.forecast_members = f.members;
        stats_.forecast_members_diverged += static_cast<std::uint64_t>(f.diverged);
        if (config_.forecast_latency_s > 0) {
          pending_forecast_ = std::move(f);
        } else {
          take_effect(f, t);
        }
      } else {
        start_forecast();
      }
    }
  }
  if (t >= next_cyclic_) {
    if (next_cyclic_ > 0) publish_changed_warnings(true);
    next_cyclic_ = (std::floor(t / config_.warning_cyclic_s + 1e-9) + 1) * config_.warning_cyclic_s;
  }
  tick(t_now);
}

void PredictorApp::take_effect(const predictor::ForecastResult& f, double t) {
  predictor_.take_forecast(f);
  publish_forecast(f);
  predictor_.assess(t);
  publish_changed_warnings(false);
  if (config_.on_forecast) config_.on_forecast(f, t);
}

void PredictorApp::tick(double t_now) {
  if (!config_.deterministic) poll_forecast(false);
  const double clock = config_.deterministic ? predictor_.time() : t_now;
  if (clock >= next_diagnostics_) {
    publish_diagnostics(t_now);
    next_diagnostics_ = (std::floor(clock / config_.diagnostics_period_s + 1e-9) + 1) *
                        config_.diagnostics_period_s;
  }
}

void PredictorApp::start_forecast() {
  auto snapshot = std::make_shared<predictor::Predictor>(predictor_);
  const int members = forecast_members_next_;
  forecast_future_ = std::async(std::launch::async, [snapshot, members] {
    return snapshot->forecast(members, member_threads(snapshot->def().forecast.threads));
  });
  forecast_in_flight_ = true;
}

void PredictorApp::poll_forecast(bool wait) {
  if (!forecast_in_flight_) return;
  if (!wait && forecast_future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  predictor::ForecastResult f = forecast_future_.get();
  forecast_in_flight_ = false;
  // Budget: half the forecast period of wall time. Over it, halve the next ensemble (>= 2);
  // well under it, grow back towards the definition's size.
  const predictor::ForecastDef& fd = predictor_.def().forecast;
  const double budget = 0.5 * fd.period;
  if (f.wall_seconds > budget && f.members > 2) {
    forecast_members_next_ = std::max(2, f.members / 2);
    degraded_ = "forecast took " + fmt(f.wall_seconds) + " s, over its budget of " + fmt(budget) +
                " s: next ensemble " + std::to_string(forecast_members_next_) + " members";
  } else if (f.wall_seconds < 0.25 * budget && forecast_members_next_ < fd.members) {
    forecast_members_next_ = std::min(fd.members, 2 * forecast_members_next_);
    degraded_ =
        forecast_members_next_ < fd.members
            ? "ensemble growing back: next " + std::to_string(forecast_members_next_) + " members"
            : "";
  }
  f.degraded = f.degraded.empty()  ? degraded_
               : degraded_.empty() ? f.degraded
                                   : degraded_ + "; " + f.degraded;
  stats_.last_forecast_wall_s = f.wall_seconds;
  stats_.forecast_members = f.members;
  stats_.forecast_members_diverged += static_cast<std::uint64_t>(f.diverged);
  predictor_.take_forecast(f);
  publish_forecast(f);
  predictor_.assess(predictor_.time());
  publish_changed_warnings(false);
}

void PredictorApp::publish_states() {
  const std::vector<predictor::HoldNowcast>& nowcast = predictor_.nowcast();
  const std::vector<int> lost = predictor_.health(now()).lost_sensors;
  for (std::size_t i = 0; i < nowcast.size(); ++i) {
    const predictor::HoldNowcast& n = nowcast[i];
    msg::CargoState s;
    s.header.stamp_ns = out_stamp(n.time);
    s.header.frame_id = "hold_" + std::to_string(n.hold);
    s.hold_index = n.hold;
    s.liquefied_fraction = n.liquefied_fraction;
    s.mean_saturation = n.mean_saturation;
    s.cog_shift_y_m = n.cog_shift_y;
    s.cog_shift_z_m = n.cog_shift_z;
    s.cargo_moment_nm = n.cargo_moment;
    s.liquefied_fraction_p10 = n.liquefied_fraction_range.p10;
    s.liquefied_fraction_p50 = n.liquefied_fraction_range.p50;
    s.liquefied_fraction_p90 = n.liquefied_fraction_range.p90;
    s.cargo_moment_nm_p10 = n.cargo_moment_range.p10;
    s.cargo_moment_nm_p50 = n.cargo_moment_range.p50;
    s.cargo_moment_nm_p90 = n.cargo_moment_range.p90;
    s.saturation_spread = n.saturation_spread;
    s.ensemble_members = n.members;
    s.pore_pressure_pa = n.sensor_pressure;
    const bool sensor_lost =
        std::any_of(lost.begin(), lost.end(), [&](int id) { return id / 100 == n.hold; });
    s.model_health = !n.healthy    ? msg::ModelHealth::kFailed
                     : sensor_lost ? msg::ModelHealth::kDegraded
                                   : msg::ModelHealth::kOk;
    transport_.publish(state_topics_[i], s);
    ++stats_.states_published;
  }
}

void PredictorApp::publish_changed_warnings(bool cyclic) {
  const std::vector<int> changed = predictor_.alerts().take_changed();
  const std::vector<predictor::Alert>& alerts = predictor_.alerts().alerts();
  const msg::TimeNs stamp = out_stamp(predictor_.time());
  std::vector<char> sent(alerts.size(), 0);
  for (int i : changed) {
    transport_.publish(tr::topics::stabilityWarning(),
                       to_warning(alerts[static_cast<std::size_t>(i)], stamp));
    sent[static_cast<std::size_t>(i)] = 1;
    ++stats_.warnings_published;
  }
  if (!cyclic) return;
  for (std::size_t i = 0; i < alerts.size(); ++i) {
    if (sent[i] || alerts[i].state == predictor::AlertState::kNormal) continue;
    transport_.publish(tr::topics::stabilityWarning(), to_warning(alerts[i], stamp));
    ++stats_.warnings_published;
  }
}

void PredictorApp::publish_forecast(const predictor::ForecastResult& f) {
  if (!f.valid) return;
  msg::CargoForecast m;
  m.header.stamp_ns = out_stamp(f.start_time);
  m.header.frame_id = "base_link";
  m.horizon_s = f.horizon;
  m.times_s = f.times;
  // One liquefied-fraction series for the ship: at each time the largest percentile over the
  // monitored holds (the envelope of the worst hold).
  for (std::size_t k = 0; k < f.times.size(); ++k) {
    predictor::Percentiles worst{0, 0, 0};
    for (const std::vector<predictor::Percentiles>& hold : f.liquefied) {
      worst.p10 = std::max(worst.p10, hold[k].p10);
      worst.p50 = std::max(worst.p50, hold[k].p50);
      worst.p90 = std::max(worst.p90, hold[k].p90);
    }
    m.liquefied_fraction_p10.push_back(worst.p10);
    m.liquefied_fraction_p50.push_back(worst.p50);
    m.liquefied_fraction_p90.push_back(worst.p90);
    m.heeling_moment_nm_p10.push_back(f.cargo_moment[k].p10);
    m.heeling_moment_nm_p50.push_back(f.cargo_moment[k].p50);
    m.heeling_moment_nm_p90.push_back(f.cargo_moment[k].p90);
    m.heel_angle_rad_p10.push_back(f.heel[k].p10);
    m.heel_angle_rad_p50.push_back(f.heel[k].p50);
    m.heel_angle_rad_p90.push_back(f.heel[k].p90);
    m.residual_gz_area_mrad_p10.push_back(f.residual_area[k].p10);
    m.residual_gz_area_mrad_p50.push_back(f.residual_area[k].p50);
    m.residual_gz_area_mrad_p90.push_back(f.residual_area[k].p90);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const predictor::ThresholdCrossing& c : f.crossings) {
    const bool none = c.probability <= 0;
    m.thresholds.push_back({c.name, c.probability, none ? inf : c.time.p10, none ? inf : c.time.p50,
                            none ? inf : c.time.p90});
  }
  transport_.publish(tr::topics::cargoForecast(), m);
  ++stats_.forecasts_published;
}

void PredictorApp::publish_diagnostics(double t_now) {
  const predictor::PredictorHealth h = predictor_.health(t_now);
  msg::DiagnosticArray a;
  a.header.stamp_ns = out_stamp(config_.deterministic ? predictor_.time() : t_now);
  msg::DiagnosticStatus s;
  s.name = config_.node_name + ": predictor";
  s.hardware_id = "predictor";
  const bool unhealthy = std::any_of(predictor_.nowcast().begin(), predictor_.nowcast().end(),
                                     [](const predictor::HoldNowcast& n) { return !n.healthy; });
  const std::uint64_t dropped = dropped_inputs();
  const std::uint64_t dropped_now = dropped - dropped_at_last_diagnostics_;
  dropped_at_last_diagnostics_ = dropped;
  // Messages the transport refused before they were messages (damaged bytes, wrong type).
  const transport::TransportStats link = transport_.stats();
  const std::uint64_t refused_now = link.rejected - transport_rejected_at_last_diagnostics_;
  transport_rejected_at_last_diagnostics_ = link.rejected;
  const bool warn = !h.lost_sensors.empty() || !h.stuck_sensors.empty() ||
                    !h.suspect_sensors.empty() || !degraded_.empty() || stats_.late_dropped > 0 ||
                    stats_.imu_rejected > 0 || stats_.pressure_rejected > 0 ||
                    stats_.buffer_overflow_dropped > 0 || dropped_now > 0 || refused_now > 0;
  s.level = unhealthy ? msg::DiagnosticLevel::kError
            : warn    ? msg::DiagnosticLevel::kWarn
                      : msg::DiagnosticLevel::kOk;
  s.message =
      unhealthy                  ? "a hold model is not healthy"
      : !h.lost_sensors.empty()  ? "pore-pressure sensors lost: " + id_list(h.lost_sensors)
      : !h.stuck_sensors.empty() ? "pore-pressure sensors stuck: " + id_list(h.stuck_sensors)
      : !h.suspect_sensors.empty()
          ? "pore-pressure sensors suspect, left out of the assimilation: " +
                id_list(h.suspect_sensors)
      : !degraded_.empty() ? degraded_
      : dropped_now > 0    ? "input dropped: " + std::to_string(dropped_now) +
                              " samples since the last status (flood, late or buffer full)"
      : refused_now > 0 ? "messages refused by the transport: " + std::to_string(refused_now) +
                              " since the last status (" + link.last_rejection + ")"
      : stats_.imu_received == 0 ? "waiting for /hull/imu"
                                 : "running";
  const auto kv = [&](const std::string& k, const std::string& v) { s.values.push_back({k, v}); };
  kv("mode", config_.deterministic  ? "deterministic"
             : config_.use_sim_time ? "live_sim_time"
                                    : "live");
  kv("model_time_s", fmt(predictor_.time()));
  kv("imu_received", std::to_string(stats_.imu_received));
  kv("imu_accepted", std::to_string(stats_.imu_accepted));
  kv("imu_rejected", std::to_string(stats_.imu_rejected));
  kv("pressure_received", std::to_string(stats_.pressure_received));
  kv("pressure_accepted", std::to_string(stats_.pressure_accepted));
  kv("pressure_rejected", std::to_string(stats_.pressure_rejected));
  for (int i = 1; i < static_cast<int>(InputIssue::kCount); ++i) {
    const std::string name = snake(predictor::to_string(static_cast<InputIssue>(i)));
    if (stats_.imu_issues[static_cast<std::size_t>(i)] > 0) {
      kv("imu_" + name, std::to_string(stats_.imu_issues[static_cast<std::size_t>(i)]));
    }
    if (stats_.pressure_issues[static_cast<std::size_t>(i)] > 0) {
      kv("pressure_" + name, std::to_string(stats_.pressure_issues[static_cast<std::size_t>(i)]));
    }
  }
  kv("late_dropped", std::to_string(stats_.late_dropped));
  kv("transport_rejected", std::to_string(link.rejected));
  if (!link.last_rejection.empty()) kv("transport_last_rejection", link.last_rejection);
  kv("input_dropped", std::to_string(dropped));
  kv("buffer_overflow_dropped", std::to_string(stats_.buffer_overflow_dropped));
  kv("buffered_inputs", std::to_string(buffer_.size()));
  kv("buffered_inputs_max", std::to_string(stats_.max_buffered));
  kv("before_first_clock", std::to_string(stats_.before_first_clock));
  kv("lost_sensors", id_list(h.lost_sensors));
  kv("stuck_sensors", id_list(h.stuck_sensors));
  kv("suspect_sensors", id_list(h.suspect_sensors));
  kv("sensor_suspicions", std::to_string(h.sensor_suspicions));
  for (const auto& [id, innovation] : h.sensor_innovation) {
    kv("innovation_pa_" + std::to_string(id), fmt(innovation));
  }
  kv("measured_list_deg", h.measured_list.valid ? fmt(h.measured_list.list / kDegree) : "unknown");
  kv("measured_list_window_s", fmt(h.measured_list.window));
  kv("list_innovation_deg", h.measured_list.valid ? fmt(h.list_innovation / kDegree) : "unknown");
  for (const predictor::HoldNowcast& n : predictor_.nowcast()) {
    const std::string k = std::to_string(n.hold);
    kv("nowcast_members_" + k, std::to_string(n.members));
    kv("saturation_spread_" + k, fmt(n.saturation_spread));
  }
  kv("roll_model_valid", h.roll_model_valid ? "true" : "false");
  kv("roll_natural_frequency_rad_s", fmt(h.natural_frequency));
  kv("roll_damping_ratio", fmt(h.damping_ratio));
  kv("nowcast_lag_s", fmt(h.nowcast_lag));
  kv("processing_wall_s", fmt(stats_.processing_wall_s));
  kv("forecast_wall_s", fmt(stats_.last_forecast_wall_s));
  kv("forecast_budget_s", fmt(0.5 * predictor_.def().forecast.period));
  kv("forecast_members", std::to_string(stats_.forecast_members));
  kv("forecast_degraded", degraded_.empty() ? "no" : degraded_);
  kv("forecast_members_diverged", std::to_string(stats_.forecast_members_diverged));
  kv("acks", std::to_string(stats_.acks));
  kv("acks_refused", std::to_string(stats_.acks_refused));
  tr::reportHealth(transport_, s);
  a.status.push_back(std::move(s));
  transport_.publish(tr::topics::diagnostics(), a);
  ++stats_.diagnostics_published;
}

std::size_t PredictorApp::spinOnce() {
  const std::size_t n = transport_.spinOnce();
  tick(now());
  return n;
}

int PredictorApp::run(const std::atomic<bool>* stop, double idle_timeout_s) {
  int status = 0;
  while (!(stop && stop->load()) && !reached_duration()) {
    transport_.spinFor(std::chrono::milliseconds(10));
    tick(now());
    if (idle_timeout_s > 0 && wall_seconds() - last_input_wall_ > idle_timeout_s) {
      status = 2;
      break;
    }
  }
  finish();
  return status;
}

void PredictorApp::finish() {
  if (config_.deterministic) {
    release_buffered(std::numeric_limits<msg::TimeNs>::max());
  } else {
    poll_forecast(true);
  }
  publish_states();
  predictor_.assess(predictor_.time());
  publish_changed_warnings(false);
  publish_diagnostics(now());
}

std::string PredictorApp::summary() const {
  char line[300];
  std::snprintf(line, sizeof line,
                "model time %.2f s, IMU %llu received %llu accepted, pressure %llu, %llu states, "
                "%llu warnings, %llu forecasts",
                time(), static_cast<unsigned long long>(stats_.imu_received),
                static_cast<unsigned long long>(stats_.imu_accepted),
                static_cast<unsigned long long>(stats_.pressure_received),
                static_cast<unsigned long long>(stats_.states_published),
                static_cast<unsigned long long>(stats_.warnings_published),
                static_cast<unsigned long long>(stats_.forecasts_published));
  return line;
}

}  // namespace holdwatch::nodes
