// The wave/hull simulator node's logic, free of middleware: the coupled hull + DEM cargo of a
// scene (coupled::ShipCargoSimulation) with the scene's sensors, publishing on any Transport.
//
// Topics published (system.md topic table):
//   /hull/imu                    sensor_msgs/Imu conventions: orientation = the roll quaternion
//                                (sin(phi/2), 0, 0, cos(phi/2)), angular velocity about x, specific
//                                force (gravity reaction included) in the hull frame; frame
//                                imu_link
//   /hold/<k>/pore_pressure/<j>  FluidPressure, absolute [Pa]: atmospheric + the mean pore water
//                                pressure of the particles within the sensor radius (nearest
//                                particle when none is), through the sensor model and its faults
//   /truth/state                 roll, mean heel, per hold liquefied fraction and moment
//   (evaluation) /clock                       simulation time, every coupling step that crosses a
//   clock tick /diagnostics                 1 Hz of simulated time
//
// Time: stamps are simulated time since t = 0 of the voyage, plus `stamp_origin_ns` (the Unix
// time at start for a live run without sim time). A sample measured at time t is published once
// the simulation has reached t + the sensor latency. Determinism: the published sequence depends
// only on the scene (its seeds); pacing (real time, a rate, or as fast as possible) changes only
// when messages leave, never what they carry.
//
// Threading: single-threaded; run() owns the loop, step_to() is the building block for a caller
// that interleaves the simulator with other work (the in-process voyage).
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "nodes/messages.hpp"
#include "nodes/transport/transport.hpp"
#include "scene/scene.hpp"
#include "sim_core/coupled/ship_cargo.hpp"
#include "sim_core/sensors/sensor_models.hpp"

namespace holdwatch::nodes {

struct SimulatorConfig {
  double duration_s = 0;         ///< simulated time to run [s]; 0 = the scene's time.duration_s
  bool real_time = false;        ///< pace by the wall clock (HIL); false = as fast as possible
  double rate = 1.0;             ///< simulated seconds per wall second when real_time [-]
  bool publish_clock = true;     ///< publish /clock (sim time for the other nodes)
  double clock_period_s = 0.01;  ///< /clock tick [s]
  double truth_period_s = 0.1;   ///< /truth/state period [s]
  double diagnostics_period_s = 1.0;  ///< [s] of simulated time
  msg::TimeNs stamp_origin_ns = 0;    ///< added to every stamp [ns]
  /// QoS of the sensor topics: kSensorData (default) or kReliable (tests, recording: no loss).
  transport::Qos sensor_qos = transport::Qos::kSensorData;
  std::string node_name = "holdwatch_simulator";
  /// run(): before the first sample, wait until /hull/imu and every pressure topic have this
  /// many matched subscribers (ROS and DDS drop what a fresh publisher sends before a subscriber
  /// has connected); 0 = do not wait.
  int wait_for_subscribers = 0;
  double wait_timeout_s = 20;
};

struct SimulatorStats {
  std::uint64_t imu_published = 0, imu_dropped = 0;  ///< dropped: sensor dropout
  std::uint64_t pressure_published = 0, pressure_dropped = 0;
  std::uint64_t truth_published = 0, clock_published = 0, diagnostics_published = 0;
  double wall_seconds = 0;  ///< spent in step_to() [s]
};

class SimulatorApp {
 public:
  /// Builds the coupled simulation (fills and settles every hold). Throws std::invalid_argument
  /// when the scene has no dynamic hull or the simulation cannot be built.
  SimulatorApp(transport::Transport& transport, const scene::Scene& scene,
               const SimulatorConfig& config = {});
  ~SimulatorApp();
  SimulatorApp(const SimulatorApp&) = delete;
  SimulatorApp& operator=(const SimulatorApp&) = delete;

  /// Advances the simulation to `t` [s] (at most the duration) and publishes everything due.
  void step_to(double t);
  /// Runs to the duration, paced as configured; returns early when `stop` becomes true.
  /// Returns 0 on a normal end (a capsize included: it is reported), 1 when the state failed,
  /// 3 when the subscribers it was told to wait for did not appear.
  int run(const std::atomic<bool>* stop = nullptr);

  /// Publishes the samples still waiting out their latency and a last diagnostics message.
  void finish();

  bool done() const;
  double time() const { return sim_->time(); }
  double duration() const { return duration_; }
  const coupled::ShipCargoSimulation& simulation() const { return *sim_; }
  const SimulatorStats& stats() const { return stats_; }
  /// One line for the end of a run: "12.00 s simulated in 1.20 s wall, 1200 IMU, ...".
  std::string summary() const;
  std::size_t pressure_sensor_count() const { return pressure_.size(); }
  bool has_imu() const { return imu_ != nullptr; }

 private:
  struct PressureChannel {
    sensors::PressureSensorModel model;
    transport::Topic<msg::FluidPressure> topic;
    std::string frame_id;
    double next = 0;  ///< next sample time [s]
  };
  template <class T>
  struct Pending {
    double delivery = 0;
    T message;
  };
  void sample_due(double t);
  void publish_imu(const sensors::ImuSample& s);
  double true_pore_pressure(const sensors::PressureSensorDef& d) const;
  void publish_truth();
  void publish_diagnostics();
  void flush_pending(double t);
  msg::TimeNs stamp(double t) const { return config_.stamp_origin_ns + msg::fromSeconds(t); }

  transport::Transport& transport_;
  SimulatorConfig config_;
  std::unique_ptr<coupled::ShipCargoSimulation> sim_;
  double duration_ = 0;
  double gravity_ = 9.81;
  std::unique_ptr<sensors::ImuModel> imu_;
  std::vector<PressureChannel> pressure_;
  std::deque<Pending<msg::Imu>> imu_pending_;
  transport::Topic<msg::Imu> imu_topic_;
  long imu_count_ = 0;
  std::uint32_t imu_seq_ = 0;
  double next_truth_ = 0, next_clock_ = 0, next_diagnostics_ = 0;
  coupled::ShipObservation observation_;
  SimulatorStats stats_;
  bool reported_stop_ = false;
};

}  // namespace holdwatch::nodes
