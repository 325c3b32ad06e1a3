#include "nodes/bag/record.hpp"

#include <chrono>
#include <memory>

#include "nodes/bag/recording_transport.hpp"
#ifdef HOLDWATCH_BAG_HAVE_LCM
#include "nodes/bag/lcm_log.hpp"
#endif

namespace holdwatch::nodes::bag {

std::string formatForPath(const std::string& path) {
  auto ends = [&](const std::string& s) {
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".lcmlog") || ends(".lcm") ? "lcm" : "rosbag";
}

RecordResult recordVoyage(const scene::Scene& scene, const std::string& scene_text,
                          const std::string& path, const RecordOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  RecordResult result;
  result.format = formatForPath(path);
  std::unique_ptr<BagSink> sink;
  if (result.format == "lcm") {
#ifdef HOLDWATCH_BAG_HAVE_LCM
    sink = std::make_unique<LcmLogWriter>(path);
#else
    throw BagError(path + ": LCM logs need a build with LCM");
#endif
  } else {
    RosBagWriterOptions wo;
    wo.compression = options.compression;
    sink = std::make_unique<RosBagWriter>(path, wo);
  }
  sink->writeScene(scene_text);
  RecordingOptions rec;
  rec.drop_wall_times = options.drop_wall_times;
  RecordingTransport transport(*sink, nullptr, rec);
  SimulatorConfig sc;
  sc.duration_s = options.duration_s;
  sc.real_time = options.real_time;
  sc.rate = options.rate;
  sc.publish_clock = true;
  sc.clock_period_s = options.clock_period_s;
  sc.truth_period_s = options.truth_period_s;
  sc.sensor_qos = transport::Qos::kReliable;
  SimulatorApp simulator(transport, scene, sc);
  simulator.run();
  simulator.finish();
  sink->close();
  result.messages = sink->count();
  result.simulator = simulator.stats();
  result.simulated_s = simulator.time();
  result.capsized = simulator.simulation().capsized();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace holdwatch::nodes::bag
