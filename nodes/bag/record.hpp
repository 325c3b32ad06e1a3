// Recording a simulated voyage: the scene's SimulatorApp publishing straight into a bag (or an
// LCM log) through a recording-only RecordingTransport: no master, no bus, as fast as possible
// (or paced by the wall clock). The recording holds every topic the simulator publishes
// (/hull/imu, /hold/<k>/pore_pressure/<j>, /truth/state, /clock, /diagnostics) and the scene text
// on /holdwatch/scene. It appears under its name only when complete.
#pragma once

#include <cstdint>
#include <string>

#include "nodes/bag/rosbag_writer.hpp"
#include "nodes/simulator_app.hpp"
#include "scene/scene.hpp"

namespace holdwatch::nodes::bag {

struct RecordOptions {
  double duration_s = 0;        // simulated time [s]; 0 = the scene's time.duration_s
  bool real_time = false;       // pace by the wall clock (rate below)
  double rate = 1.0;            // simulated seconds per wall second when real_time
  double clock_period_s = 0.1;  // /clock tick [s] (a bag needs no more)
  double truth_period_s = 0.1;  // /truth/state period [s]
  Compression compression = Compression::kLz4;  // rosbag only
  // Leave the simulator's wall-clock measurements out of the recorded /diagnostics
  // (withoutWallTimes()), so that a scene always records to the same bytes.
  bool drop_wall_times = true;
};

struct RecordResult {
  std::string format;  // "rosbag" or "lcm"
  std::uint64_t messages = 0;
  SimulatorStats simulator;
  double simulated_s = 0;
  double wall_s = 0;
  bool capsized = false;
};

// "lcm" for a path ending in .lcmlog or .lcm, else "rosbag".
std::string formatForPath(const std::string& path);

// Runs the voyage of `scene` and records it to `path`. `scene_text` is what goes on
// /holdwatch/scene (recordedSceneText() of the file and its overrides). Throws BagError
// (recording) or what the simulator throws (scene); no file is left behind then.
RecordResult recordVoyage(const scene::Scene& scene, const std::string& scene_text,
                          const std::string& path, const RecordOptions& options = {});

}  // namespace holdwatch::nodes::bag
