#pragma once
// Every alert identifier holdwatch raises, in one place. They are the BAM alert identifiers of
// IEC 62923-1 (ALF/ALC/ACN on IEC 61162-450, the `code` of /stability/alerts, Signal K's
// notification ids) and so part of the interface: a number never changes meaning.
// The instance says which: the hold for 91xx per-hold alerts, hold*100 + sensor for 92xx,
// 0 for the ship.

namespace holdwatch::predictor {

enum class AlertCode : int {
  kLiquefactionOnset = 9101,     ///< caution: a hold's liquefied fraction passed the onset level
  kLiquefactionForecast = 9102,  ///< warning: probability that a hold liquefies within the horizon
  kCargoLiquefied = 9103,  ///< warning: a hold's liquefied fraction passed the liquefied level
  kHeelForecast = 9104,  ///< warning (alarm when imminent): probability of a heel beyond the limit
  kHeelFromCargoShift = 9105,  ///< alarm: static heel from the cargo shift beyond the limit
  kResidualStability = 9106,   ///< alarm: residual area between GZ and the heeling arm too small
  kIsCodeCriteria = 9107,      ///< warning: IS Code 2.2 criteria failing
  kBridgeInputRefused =
      9120,               ///< caution: repeated refused commands or sensor inputs at the bridge
  kSensorLost = 9201,     ///< caution: a pore-pressure sensor without valid readings
  kSensorSuspect = 9202,  ///< caution: a sensor disagreeing with its hold's others, left out
};

constexpr int code(AlertCode c) {
  return static_cast<int>(c);
}

/// 9101-9103: about one hold (the instance is the hold).
constexpr bool is_hold_alert(int alert_id) {
  return alert_id >= code(AlertCode::kLiquefactionOnset) &&
         alert_id <= code(AlertCode::kCargoLiquefied);
}
/// 9102, 9103: the liquefaction warnings of a hold (the onset caution excluded).
constexpr bool is_liquefaction_warning(int alert_id) {
  return alert_id == code(AlertCode::kLiquefactionForecast) ||
         alert_id == code(AlertCode::kCargoLiquefied);
}
/// 9104-9107: about the ship's stability.
constexpr bool is_stability_alert(int alert_id) {
  return alert_id >= code(AlertCode::kHeelForecast) && alert_id <= code(AlertCode::kIsCodeCriteria);
}

/// 9201, 9202: about one pore-pressure sensor (the instance is hold * 100 + sensor).
constexpr bool is_sensor_alert(int alert_id) {
  return alert_id == code(AlertCode::kSensorLost) || alert_id == code(AlertCode::kSensorSuspect);
}

}  // namespace holdwatch::predictor
