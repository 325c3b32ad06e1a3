// The predictor node's logic, free of middleware: predictor::Predictor fed from the sensor
// topics, publishing its nowcast, forecasts, warnings and diagnostics on any Transport.
//
// Inputs: /hull/imu (msg::Imu -> ImuInput: roll from the quaternion, rate = angular_velocity.x,
// specific force y/z, orientation_covariance[0], frame id), /hold/<k>/pore_pressure/<j> for every
// sensor of the predictor definition, /stability/ack (-> alerts().command), /clock (sim time).
// Outputs: /cargo/<k>/state every state period of model time, /stability/warning on change
// (alerts().take_changed()) and every cyclic period for each active alert, /cargo/forecast after
// every forecast, /diagnostics every diagnostics period.
//
// Time. The predictor's time line is the data's: stamps minus an origin (the whole second of the
// first stamp when stamps are Unix times, else 0) so that doubles keep their resolution; output
// stamps add the origin back. "Receive clock" (`now`, for the input guards and lost sensors):
// the wall clock in live mode, the newest /clock with use_sim_time, the data time in
// deterministic mode.
//
// Modes.
// * live (default): inputs are used as they arrive; after every IMU sample the nowcast is
//   advanced to it; forecasts run on a worker thread from a snapshot (Predictor copy) while the
//   nowcast goes on, and a forecast that took longer than its budget (half the forecast period)
//   halves the ensemble of the next one (the diagnostics say so).
// * deterministic (replay, tests): inputs pass a reorder buffer and are used in stamp order
//   (ties: pressure before IMU, then by hold and index) once the newest IMU stamp is `hold_back_s`
//   past them; forecasts run synchronously when due with the full ensemble; every output is a
//   function of the input data alone, whatever the transport or the arrival interleaving, as long
//   as no input arrives later than hold_back_s of data time behind the IMU stream (such an input
//   is counted as late and dropped). finish() drains the buffer.
//
// Load. Live mode keeps no queue of its own: each input is judged and used in its callback. A
// flood costs microseconds per sample: the guards drop IMU samples and each pressure sensor's
// readings beyond 200 Hz (kFlood), so the nowcast advances at most at that rate and the state,
// warning and diagnostics schedules keep their periods. What waits before the callback is the
// transport's queue: ROS and DDS keep the newest 10 sensor samples, in-process and LCM are
// lossless, so they stay short only while the node keeps up (measured in load_test.cpp: a
// 10 kHz IMU and 2 x 2 kHz pressure flood for 10 s). Deterministic mode bounds its reorder buffer
// (max_buffered_inputs). Every drop is counted, and /diagnostics says "input dropped" (level
// WARN) in the status after it.
//
// Threading: every public function runs on the node's thread (the one that spins the transport);
// the only other thread is the forecast worker of live mode, which touches nothing but its
// snapshot. Bad inputs are counted with their reason and never throw.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "nodes/messages.hpp"
#include "nodes/transport/transport.hpp"
#include "sim_core/predictor/predictor.hpp"

namespace holdwatch::nodes {

struct PredictorAppConfig {
  bool deterministic = false;         ///< see the header note
  bool use_sim_time = false;          ///< receive clock from /clock (live mode)
  double hold_back_s = 1.0;           ///< deterministic reorder window [s of data time]
  double state_period_s = 1.0;        ///< /cargo/<k>/state period [s]; 0 = after every IMU sample
  double assess_period_s = 0.1;       ///< alert rules evaluated this often [s]
  double warning_cyclic_s = 10.0;     ///< active alerts repeated this often [s]
  double diagnostics_period_s = 1.0;  ///< [s]
  double duration_s = 0;              ///< stop once the model time reaches this [s]; 0 = never
  /// Deterministic reorder buffer bound [inputs]: beyond it the newest-stamped input is dropped
  /// (counted, noted in /diagnostics), so a flood or stamps far ahead cannot grow memory.
  std::size_t max_buffered_inputs = 20000;
  /// QoS of the sensor topics: kSensorData (default) or kReliable (tests, replay: no loss).
  transport::Qos sensor_qos = transport::Qos::kSensorData;
  std::string node_name = "holdwatch_predictor";
  /// Deterministic: a forecast computed at data time t takes effect (is published and assessed)
  /// at the first assessment at or after t + this [s], as a live node's would once computed; no
  /// other forecast starts meanwhile. 0: at once. A forecast still pending at the end is dropped.
  double forecast_latency_s = 0;
  /// Called with every forecast as it takes effect (deterministic mode), with that data time [s];
  /// e.g. a sweep keeping the members' values for its scores.
  std::function<void(const predictor::ForecastResult&, double)> on_forecast;
};

/// Input counters of the node (the core's guards count again inside the predictor).
struct PredictorAppStats {
  std::uint64_t imu_received = 0, imu_accepted = 0, imu_rejected = 0;
  std::uint64_t pressure_received = 0, pressure_accepted = 0, pressure_rejected = 0;
  std::uint64_t late_dropped = 0;     ///< deterministic: arrived behind the hold-back window
  std::uint64_t beyond_duration = 0;  ///< deterministic: stamped past the configured duration
  std::uint64_t buffer_overflow_dropped = 0;  ///< deterministic: beyond max_buffered_inputs
  std::size_t max_buffered = 0;          ///< deterministic: largest reorder buffer seen [inputs]
  std::uint64_t before_first_clock = 0;  ///< use_sim_time: arrived before any /clock
  std::uint64_t acks = 0, acks_refused = 0;
  std::uint64_t states_published = 0, warnings_published = 0, forecasts_published = 0;
  std::uint64_t diagnostics_published = 0;
  std::array<std::uint64_t, static_cast<int>(predictor::InputIssue::kCount)> imu_issues{};
  std::array<std::uint64_t, static_cast<int>(predictor::InputIssue::kCount)> pressure_issues{};
  double processing_wall_s = 0;                 ///< wall time spent in inputs and outputs [s]
  double last_forecast_wall_s = 0;              ///< [s]
  int forecast_members = 0;                     ///< ensemble size of the latest forecast
  std::uint64_t forecast_members_diverged = 0;  ///< members left out as non-finite, all forecasts
};

class PredictorApp {
 public:
  /// Builds the predictor (its reduced hold models are filled and settled here) and subscribes.
  /// Throws std::invalid_argument for an inconsistent definition.
  PredictorApp(transport::Transport& transport, const predictor::PredictorDef& def,
               const PredictorAppConfig& config = {});
  ~PredictorApp();  ///< waits for a forecast in flight
  PredictorApp(const PredictorApp&) = delete;
  PredictorApp& operator=(const PredictorApp&) = delete;

  /// Spins the transport once (callbacks feed the inputs), then does the work that is due.
  std::size_t spinOnce();
  /// Spins until `stop`, or until the model time reaches the configured duration; waits up to
  /// `idle_timeout_s` of wall time without input before giving up when that is > 0. Returns the
  /// exit status: 0 normal, 2 idle timeout.
  int run(const std::atomic<bool>* stop = nullptr, double idle_timeout_s = 0);
  /// Deterministic: uses every buffered input. Live: waits for the forecast in flight and
  /// publishes it. Then publishes a final state, warnings and diagnostics.
  void finish();

  // Inputs (what the subscriptions call; public for tests, the benchmark and replay).
  void on_imu(const msg::Imu& m);
  void on_pressure(int hold, int index, const msg::FluidPressure& m);
  void on_ack(const msg::StabilityAck& m);
  void on_clock(const msg::Clock& m);

  /// Model time [s from the origin] and whether the configured duration is reached.
  double time() const { return predictor_.time(); }
  bool reached_duration() const;
  const predictor::Predictor& predictor() const { return predictor_; }
  const PredictorAppStats& stats() const { return stats_; }
  /// One line for the end of a run: "model time 12.00 s, IMU 1200 received 1200 accepted, ...".
  std::string summary() const;
  /// Inputs waiting in the deterministic reorder buffer.
  std::size_t buffered_inputs() const { return buffer_.size(); }

  /// The conversions the node uses (exposed for tests).
  static predictor::ImuInput to_imu_input(const msg::Imu& m, msg::TimeNs origin_ns);
  static msg::StabilityWarning to_warning(const predictor::Alert& a, msg::TimeNs stamp_ns);
  /// The alert manager's command for a /stability/ack command.
  static predictor::AckCommand to_core(msg::AckCommand c);

 private:
  struct Input {
    int kind = 0;  ///< 0 pressure, 1 IMU (pressure first at equal stamps)
    int hold = 0, index = 0;
    msg::Imu imu;
    msg::FluidPressure pressure;
  };
  using InputKey = std::tuple<msg::TimeNs, int, int, int, std::uint64_t>;

  void set_origin(msg::TimeNs stamp_ns);
  double now() const;
  void use_imu(const msg::Imu& m, double now);
  void use_pressure(int hold, int index, const msg::FluidPressure& m, double now);
  void buffer_input(const InputKey& key, Input&& in);
  void release_buffered(msg::TimeNs up_to_ns);
  std::uint64_t dropped_inputs() const;
  void after_input(double now, bool imu_used);
  void tick(double now);
  bool beyond_duration(msg::TimeNs stamp_ns) const;
  void publish_states();
  void publish_changed_warnings(bool cyclic);
  void publish_forecast(const predictor::ForecastResult& f);
  /// Deterministic: the forecast is published, taken by the alert rules and handed on at data time
  /// t.
  void take_effect(const predictor::ForecastResult& f, double t);
  void publish_diagnostics(double now);
  void start_forecast();
  void poll_forecast(bool wait);
  msg::TimeNs out_stamp(double t) const { return origin_ns_ + msg::fromSeconds(t); }

  transport::Transport& transport_;
  PredictorAppConfig config_;
  predictor::Predictor predictor_;
  transport::Topic<msg::Imu> imu_topic_;
  std::vector<transport::Topic<msg::CargoState>> state_topics_;

  bool have_origin_ = false;
  msg::TimeNs origin_ns_ = 0;
  msg::TimeNs clock_ns_ = 0;
  bool have_clock_ = false;
  // Deterministic reorder buffer.
  std::map<InputKey, Input> buffer_;
  std::uint64_t arrival_ = 0;
  int imu_jumps_ = 0;  ///< consecutive IMU stamps far ahead of the watermark
  msg::TimeNs newest_imu_ns_ = 0;
  msg::TimeNs released_ns_ = -1;
  bool have_imu_ = false;
  // Schedules [s of model time, or receive time for diagnostics].
  double next_state_ = 0, next_assess_ = 0, next_cyclic_ = 0, next_diagnostics_ = -1e300;
  double last_forecast_start_ = -1e300;
  double last_input_wall_ = 0;
  // Live forecast worker.
  std::future<predictor::ForecastResult> forecast_future_;
  bool forecast_in_flight_ = false;
  std::optional<predictor::ForecastResult> pending_forecast_;  ///< deterministic, with a latency
  int forecast_members_next_ = 0;
  std::string degraded_;
  std::uint64_t dropped_at_last_diagnostics_ = 0;
  std::uint64_t transport_rejected_at_last_diagnostics_ = 0;
  PredictorAppStats stats_;
};

}  // namespace holdwatch::nodes
