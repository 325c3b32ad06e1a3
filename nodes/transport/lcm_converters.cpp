#include "nodes/transport/lcm_converters.hpp"

#include <stdexcept>
#include <string>

namespace holdwatch::nodes::transport {

namespace {
// A decoded LCM message has length fields and vectors in step; check anyway, cheaply.
template <class V>
void check_length(const V& v, std::int32_t n, const char* what) {
  if (n < 0 || v.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string("LCM ") + what + ": length field disagrees");
  }
}
}  // namespace

void LcmWire::set_lengths(holdwatch_lcm::DiagnosticStatus& w) {
  w.n_values = convert::wire_length(w.values.size());
}
void LcmWire::set_lengths(holdwatch_lcm::DiagnosticArray& w) {
  w.n_status = convert::wire_length(w.status.size());
}
void LcmWire::set_lengths(holdwatch_lcm::CargoState& w) {
  w.n_pore_pressure = convert::wire_length(w.pore_pressure.size());
}
void LcmWire::set_lengths(holdwatch_lcm::CargoForecast& w) {
  w.n_times = convert::wire_length(w.times.size());
  w.n_thresholds = convert::wire_length(w.thresholds.size());
}
void LcmWire::set_lengths(holdwatch_lcm::Truth& w) {
  w.n_holds = convert::wire_length(w.holds.size());
}

void LcmWire::check_lengths(const holdwatch_lcm::DiagnosticStatus& w) {
  check_length(w.values, w.n_values, "DiagnosticStatus.values");
}
void LcmWire::check_lengths(const holdwatch_lcm::DiagnosticArray& w) {
  check_length(w.status, w.n_status, "DiagnosticArray.status");
}
void LcmWire::check_lengths(const holdwatch_lcm::CargoState& w) {
  check_length(w.pore_pressure, w.n_pore_pressure, "CargoState.pore_pressure");
}
void LcmWire::check_lengths(const holdwatch_lcm::CargoForecast& w) {
  check_length(w.times, w.n_times, "CargoForecast.times");
  check_length(w.thresholds, w.n_thresholds, "CargoForecast.thresholds");
}
void LcmWire::check_lengths(const holdwatch_lcm::Truth& w) {
  check_length(w.holds, w.n_holds, "Truth.holds");
}

template struct Converter<LcmWire>;

}  // namespace holdwatch::nodes::transport
