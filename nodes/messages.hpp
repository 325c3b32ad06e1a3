// Plain message structs used by the node apps: no middleware includes, one struct per message of
// the topic table in docs system.md. Each transport converts them to and from its generated
// types (nodes/transport/*_converters.*).
//
// Time: every stamp is an int64 count of nanoseconds (`*_ns`) since the Unix epoch, or since the
// start of the simulation under sim time. Integer nanoseconds are exact, totally ordered,
// convert losslessly to ROS (sec, nsec) and keep replays bit-identical; use toSeconds() where a
// double is wanted. Stamps must be >= 0 and < 2^32 s to be carried by ROS/LCM/DDS `time`.
//
// Units: SI, written as a suffix of each field name (`_m`, `_pa`, `_rad`, `_nm` = N m, ...);
// fields without a suffix are dimensionless. Frames follow REP-103 (ship body frame: x forward,
// y to port, z up; positive roll = starboard down).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace holdwatch::nodes::msg {

using TimeNs = std::int64_t;  // [ns]

constexpr double toSeconds(TimeNs t_ns) {
  return static_cast<double>(t_ns) * 1e-9;
}
// Rounds to the nearest nanosecond.
inline TimeNs fromSeconds(double t_s) {
  return static_cast<TimeNs>(std::llround(t_s * 1e9));
}

struct Header {
  std::uint32_t seq = 0;  // [-] sequence number (roscpp replaces it with its own counter)
  TimeNs stamp_ns = 0;    // [ns] time of the data
  std::string frame_id;   // [-] frame the data refer to
};

struct Vector3 {
  double x = 0.0;  // unit given where used
  double y = 0.0;
  double z = 0.0;
};

struct Quaternion {
  double x = 0.0;  // [-]
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

using Covariance3 = std::array<double, 9>;  // row-major 3x3 about x, y, z; [0] = -1: not given

// /hull/imu (10-100 Hz).
struct Imu {
  Header header;
  Quaternion orientation;                              // [-] orientation of the IMU frame
  Covariance3 orientation_covariance_rad2{};           // [rad^2]
  Vector3 angular_velocity_rad_s;                      // [rad/s]
  Covariance3 angular_velocity_covariance_rad2_s2{};   // [rad^2/s^2]
  Vector3 linear_acceleration_m_s2;                    // [m/s^2]
  Covariance3 linear_acceleration_covariance_m2_s4{};  // [m^2/s^4]
};

// /hold/<k>/pore_pressure/<j> (1-10 Hz).
struct FluidPressure {
  Header header;                 // frame_id: sensor location
  double fluid_pressure_pa = 0;  // [Pa] absolute pressure
  double variance_pa2 = 0;       // [Pa^2] 0 = unknown
};

struct KeyValue {
  std::string key;    // label (unit as a suffix of the key)
  std::string value;  // value as text
};

enum class DiagnosticLevel : std::int8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

struct DiagnosticStatus {
  DiagnosticLevel level = DiagnosticLevel::kOk;
  std::string name;         // component reporting
  std::string message;      // description of the status
  std::string hardware_id;  // hardware unique string
  std::vector<KeyValue> values;
};

// /diagnostics (1 Hz).
struct DiagnosticArray {
  Header header;
  std::vector<DiagnosticStatus> status;
};

// /clock.
struct Clock {
  TimeNs clock_ns = 0;  // [ns] current simulation time
};

enum class ModelHealth : std::uint8_t { kOk = 0, kDegraded = 1, kFailed = 2 };

// /cargo/<k>/state (>= 1 Hz).
struct CargoState {
  Header header;                         // stamp: model time of the nowcast; frame_id "hold_<k>"
  std::int32_t hold_index = 0;           // [-] hold number k (1-based, as in the scene)
  double liquefied_fraction = 0;         // [-] 0..1 of the cargo mass
  double mean_saturation = 0;            // [-] 0..1 of the pore space
  double cog_shift_y_m = 0;              // [m] transverse shift of the cargo CoG
  double cog_shift_z_m = 0;              // [m] vertical shift of the cargo CoG
  double cargo_moment_nm = 0;            // [N m] heeling moment about x from the cargo shift
  double liquefied_fraction_p10 = 0;     // [-] over the nowcast's ensemble members
  double liquefied_fraction_p50 = 0;     // [-] (one member: all three = liquefied_fraction)
  double liquefied_fraction_p90 = 0;     // [-]
  double cargo_moment_nm_p10 = 0;        // [N m] over the members
  double cargo_moment_nm_p50 = 0;        // [N m] (one member: all three = cargo_moment_nm)
  double cargo_moment_nm_p90 = 0;        // [N m]
  double saturation_spread = 0;          // [-] std dev of the members' mean saturation
  std::int32_t ensemble_members = 1;     // [-] members of the nowcast's ensemble (>= 1)
  std::vector<double> pore_pressure_pa;  // [Pa] modelled excess pore pressure, one per sensor
  ModelHealth model_health = ModelHealth::kOk;
};

struct ThresholdForecast {
  std::string name;                   // e.g. "heel_angle_rad>0.209"
  double probability = 0;             // [-] of crossing within the horizon
  double time_to_crossing_s_p10 = 0;  // [s] after header.stamp; +inf: no crossing
  double time_to_crossing_s_p50 = 0;  // [s]
  double time_to_crossing_s_p90 = 0;  // [s]
};

// /cargo/forecast. Invariant: every vector has times_s.size() entries (LCM refuses otherwise).
struct CargoForecast {
  Header header;                // stamp: model time the forecast starts from
  double horizon_s = 0;         // [s]
  std::vector<double> times_s;  // [s] after header.stamp (n)
  std::vector<double> liquefied_fraction_p10, liquefied_fraction_p50,
      liquefied_fraction_p90;                                                               // [-]
  std::vector<double> heeling_moment_nm_p10, heeling_moment_nm_p50, heeling_moment_nm_p90;  // [N m]
  std::vector<double> heel_angle_rad_p10, heel_angle_rad_p50, heel_angle_rad_p90;           // [rad]
  std::vector<double> residual_gz_area_mrad_p10, residual_gz_area_mrad_p50,
      residual_gz_area_mrad_p90;  // [m rad]
  std::vector<ThresholdForecast> thresholds;
};

// BAM (IMO MSC.302(87)) priorities and alert states.
enum class AlertPriority : std::uint8_t { kCaution = 1, kWarning = 2, kAlarm = 3 };
enum class AlertState : std::uint8_t {
  kNormal = 0,
  kActiveUnacknowledged = 1,
  kActiveAcknowledged = 2,
  kRectifiedUnacknowledged = 3,
  kActiveSilenced = 4,
};

// /stability/warning (on change + cyclic).
struct StabilityWarning {
  Header header;
  AlertPriority priority = AlertPriority::kCaution;
  AlertState state = AlertState::kNormal;
  std::int32_t alert_id = 0;          // [-] BAM alert identifier
  std::int32_t instance = 0;          // [-] alert instance
  std::int32_t revision = 0;          // [-] incremented on every change
  std::int32_t escalation_count = 0;  // [-] escalations while unacknowledged
  std::string text;                   // short alert text
  std::string cause;                  // which quantity, which threshold, how soon
  double time_to_breach_s = 0;        // [s] 0: now, +inf: none forecast
  std::string source_quantity;        // name with unit suffix, e.g. "heel_angle_rad"
  double value = 0;                   // [unit of source_quantity]
  double threshold = 0;               // [unit of source_quantity]
};

enum class AckCommand : std::uint8_t {
  kAcknowledge = 1,
  kSilence = 2,
  kTransfer = 3,
  kRequestRepeat = 4,
};

// /stability/ack (bridge -> predictor).
struct StabilityAck {
  Header header;
  std::int32_t alert_id = 0;
  std::int32_t instance = 0;
  AckCommand command = AckCommand::kAcknowledge;
};

struct HoldTruth {
  std::int32_t hold_index = 0;
  double liquefied_fraction = 0;  // [-]
  double cargo_moment_nm = 0;     // [N m]
};

// /truth/state (simulator only; never read by the predictor).
struct Truth {
  Header header;
  double roll_rad = 0;  // [rad] instantaneous roll
  double heel_rad = 0;  // [rad] mean heel
  std::vector<HoldTruth> holds;
};

// ---- equality (exact; NaN != NaN as usual)
namespace detail {
inline auto tie(const Header& m) {
  return std::tie(m.seq, m.stamp_ns, m.frame_id);
}
inline auto tie(const Vector3& m) {
  return std::tie(m.x, m.y, m.z);
}
inline auto tie(const Quaternion& m) {
  return std::tie(m.x, m.y, m.z, m.w);
}
inline auto tie(const Imu& m) {
  return std::tie(m.header, m.orientation, m.orientation_covariance_rad2, m.angular_velocity_rad_s,
                  m.angular_velocity_covariance_rad2_s2, m.linear_acceleration_m_s2,
                  m.linear_acceleration_covariance_m2_s4);
}
inline auto tie(const FluidPressure& m) {
  return std::tie(m.header, m.fluid_pressure_pa, m.variance_pa2);
}
inline auto tie(const KeyValue& m) {
  return std::tie(m.key, m.value);
}
inline auto tie(const DiagnosticStatus& m) {
  return std::tie(m.level, m.name, m.message, m.hardware_id, m.values);
}
inline auto tie(const DiagnosticArray& m) {
  return std::tie(m.header, m.status);
}
inline auto tie(const Clock& m) {
  return std::tie(m.clock_ns);
}
inline auto tie(const CargoState& m) {
  return std::tie(m.header, m.hold_index, m.liquefied_fraction, m.mean_saturation, m.cog_shift_y_m,
                  m.cog_shift_z_m, m.cargo_moment_nm, m.liquefied_fraction_p10,
                  m.liquefied_fraction_p50, m.liquefied_fraction_p90, m.cargo_moment_nm_p10,
                  m.cargo_moment_nm_p50, m.cargo_moment_nm_p90, m.saturation_spread,
                  m.ensemble_members, m.pore_pressure_pa, m.model_health);
}
inline auto tie(const ThresholdForecast& m) {
  return std::tie(m.name, m.probability, m.time_to_crossing_s_p10, m.time_to_crossing_s_p50,
                  m.time_to_crossing_s_p90);
}
inline auto tie(const CargoForecast& m) {
  return std::tie(m.header, m.horizon_s, m.times_s, m.liquefied_fraction_p10,
                  m.liquefied_fraction_p50, m.liquefied_fraction_p90, m.heeling_moment_nm_p10,
                  m.heeling_moment_nm_p50, m.heeling_moment_nm_p90, m.heel_angle_rad_p10,
                  m.heel_angle_rad_p50, m.heel_angle_rad_p90, m.residual_gz_area_mrad_p10,
                  m.residual_gz_area_mrad_p50, m.residual_gz_area_mrad_p90, m.thresholds);
}
inline auto tie(const StabilityWarning& m) {
  return std::tie(m.header, m.priority, m.state, m.alert_id, m.instance, m.revision,
                  m.escalation_count, m.text, m.cause, m.time_to_breach_s, m.source_quantity,
                  m.value, m.threshold);
}
inline auto tie(const StabilityAck& m) {
  return std::tie(m.header, m.alert_id, m.instance, m.command);
}
inline auto tie(const HoldTruth& m) {
  return std::tie(m.hold_index, m.liquefied_fraction, m.cargo_moment_nm);
}
inline auto tie(const Truth& m) {
  return std::tie(m.header, m.roll_rad, m.heel_rad, m.holds);
}
}  // namespace detail

#define HOLDWATCH_MSG_EQUALITY(T)                  \
  inline bool operator==(const T& a, const T& b) { \
    return detail::tie(a) == detail::tie(b);       \
  }                                                \
  inline bool operator!=(const T& a, const T& b) { \
    return !(a == b);                              \
  }
HOLDWATCH_MSG_EQUALITY(Header)
HOLDWATCH_MSG_EQUALITY(Vector3)
HOLDWATCH_MSG_EQUALITY(Quaternion)
HOLDWATCH_MSG_EQUALITY(Imu)
HOLDWATCH_MSG_EQUALITY(FluidPressure)
HOLDWATCH_MSG_EQUALITY(KeyValue)
HOLDWATCH_MSG_EQUALITY(DiagnosticStatus)
HOLDWATCH_MSG_EQUALITY(DiagnosticArray)
HOLDWATCH_MSG_EQUALITY(Clock)
HOLDWATCH_MSG_EQUALITY(CargoState)
HOLDWATCH_MSG_EQUALITY(ThresholdForecast)
HOLDWATCH_MSG_EQUALITY(CargoForecast)
HOLDWATCH_MSG_EQUALITY(StabilityWarning)
HOLDWATCH_MSG_EQUALITY(StabilityAck)
HOLDWATCH_MSG_EQUALITY(HoldTruth)
HOLDWATCH_MSG_EQUALITY(Truth)
#undef HOLDWATCH_MSG_EQUALITY

}  // namespace holdwatch::nodes::msg

// The message types that travel on topics, for code that must handle each of them (transports).
#define HOLDWATCH_TOPIC_MESSAGES(X) \
  X(Imu)                            \
  X(FluidPressure)                  \
  X(DiagnosticArray)                \
  X(Clock)                          \
  X(CargoState)                     \
  X(CargoForecast)                  \
  X(StabilityWarning)               \
  X(StabilityAck)                   \
  X(Truth)
