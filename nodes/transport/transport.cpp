#include "nodes/transport/transport.hpp"

#include <stdexcept>
#include <thread>

namespace holdwatch::nodes::transport {

const char* toString(Qos qos) {
  switch (qos) {
    case Qos::kReliable:
      return "reliable";
    case Qos::kSensorData:
      return "sensor_data";
  }
  return "?";
}

namespace topics {
Topic<msg::Imu> hullImu() {
  return {"/hull/imu"};
}
Topic<msg::FluidPressure> porePressure(int hold, int sensor) {
  return {"/hold/" + std::to_string(hold) + "/pore_pressure/" + std::to_string(sensor)};
}
Topic<msg::CargoState> cargoState(int hold) {
  return {"/cargo/" + std::to_string(hold) + "/state"};
}
Topic<msg::CargoForecast> cargoForecast() {
  return {"/cargo/forecast"};
}
Topic<msg::StabilityWarning> stabilityWarning() {
  return {"/stability/warning"};
}
Topic<msg::StabilityAck> stabilityAck() {
  return {"/stability/ack"};
}
Topic<msg::DiagnosticArray> diagnostics() {
  return {"/diagnostics"};
}
Topic<msg::Truth> truth() {
  return {"/truth/state"};
}
Topic<msg::Clock> clock() {
  return {"/clock"};
}
}  // namespace topics

void validateTopicName(const std::string& name) {
  auto fail = [&](const char* why) {
    throw std::invalid_argument("topic name '" + name + "': " + why);
  };
  if (name.size() < 2 || name[0] != '/') fail("must start with '/' and name something");
  bool segment_start = true;
  for (std::size_t i = 1; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (segment_start) fail("empty segment");
      segment_start = true;
      continue;
    }
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (!alpha && !digit) fail("only [A-Za-z0-9_] and '/' are allowed");
    // ROS forbids a leading digit in a segment, but /hold/<k>/... needs one: allowed after '/'
    // only when the whole segment is a number.
    if (segment_start && digit) {
      std::size_t j = i;
      while (j < name.size() && name[j] >= '0' && name[j] <= '9') ++j;
      if (j < name.size() && name[j] != '/')
        fail("a segment starting with a digit must be a number");
    }
    segment_start = false;
  }
  if (segment_start) fail("must not end with '/'");
}

void reportHealth(const Transport& t, msg::DiagnosticStatus& status) {
  const TransportHealth h = t.health();
  status.values.push_back({"transport", t.name()});
  status.values.push_back({"transport_connected", h.connected ? "true" : "false"});
  status.values.push_back({"transport_outages", std::to_string(h.outages)});
  status.values.push_back({"transport_recoveries", std::to_string(h.recoveries)});
  status.values.push_back({"transport_dropped_offline", std::to_string(h.dropped_offline)});
  status.values.push_back({"transport_event", h.event.empty() ? "none" : h.event});
  if (!h.connected && status.level == msg::DiagnosticLevel::kOk) {
    status.level = msg::DiagnosticLevel::kWarn;
    status.message = h.event;
  }
}

void Transport::registerTopicType(const std::string& name, std::type_index type, Qos qos) {
  auto it = topics_.find(name);
  if (it == topics_.end()) {
    validateTopicName(name);
    topics_.emplace(name, TopicInfo{type, qos});
    return;
  }
  if (it->second.type != type) {
    throw std::invalid_argument("topic '" + name + "' is already used with another message type");
  }
  if (it->second.qos != qos) {
    throw std::invalid_argument("topic '" + name + "' is already used with QoS " +
                                toString(it->second.qos) + ", not " + toString(qos));
  }
}

bool detail::pollUntil(std::chrono::nanoseconds timeout, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace holdwatch::nodes::transport
