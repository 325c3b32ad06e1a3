// Pore-pressure transducers that disagree with the rest of their hold: found by their
// innovations (reading minus the model's pressure at the sensor) and left out of the
// assimilation until they agree again.
//
// Design note. The nudging pulls the model near each sensor onto that sensor's reading within
// its time constant, so a sensor's own innovation alone says little: a transducer that drifts
// keeps only a lag, an offset shows only until the model has followed it. What stays is
// disagreement *between* the sensors of a hold: the faulty one drags the cargo-wide moisture its
// way and every healthy one then reads the other way (on S1's dry hold, a drift of 40 Pa/s keeps
// the drifting sensor's mean innovation near +290 Pa and the healthy one's near -150 to -270 Pa).
// A wrong declared moisture, the error the assimilation is there for, moves every sensor's
// innovation the same way. So the statistic is a sensor's mean innovation (an exponential mean
// over `window`) minus the mean of its hold's other trusted sensors' means: a sensor is suspect
// when that difference stays beyond `suspect_innovation` for `suspect_after` and its own mean
// is the largest of the trusted sensors' (the one the model disagrees with most), and trusted
// again after `agree_after` within half the limit. The limit, 400 Pa, is about twice the
// largest difference of the fault-free calibration voyage (183 Pa, S1 at its own seed, during
// the first minute), chosen there and never on verification voyages. A hold with one sensor
// can never tell a fault from a wrong moisture, and none is flagged. Only suction is compared
// with suction (as the nudging does): a saturated hold's transducers read the model's own
// excess pressure, which carries no moisture information, and are neither checked nor used.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace holdwatch::predictor {

struct SensorCheckDef {
  bool enabled = true;
  double window = 20;               ///< time constant of a sensor's mean innovation [s]
  double suspect_innovation = 400;  ///< |difference from the others| a sensor disagrees beyond [Pa]
  double suspect_after = 20;        ///< disagreeing this long: suspect [s]
  double agree_after = 60;          ///< within half the limit this long: trusted again [s]
};

/// The innovation statistics of one hold's sensors.
class SensorCheck {
 public:
  SensorCheck() = default;
  /// Throws std::invalid_argument when the definition is inconsistent.
  SensorCheck(const SensorCheckDef& def, std::size_t sensors);
  /// Sensor `s`'s innovation [Pa] (reading minus model, suction against suction) at time t [s].
  void add(std::size_t s, double t, double innovation);
  bool suspect(std::size_t s) const { return sensors_[s].suspect; }
  /// Mean innovation of sensor s [Pa] (0 before the first).
  double mean(std::size_t s) const { return sensors_[s].mean; }
  /// Times sensor s was found suspect.
  long flagged(std::size_t s) const { return sensors_[s].flagged; }
  /// Why sensor s is suspect (empty when it is not); `names` name the hold's sensors.
  std::string reason(std::size_t s, const std::vector<std::string>& names) const;

 private:
  struct Sensor {
    double mean = 0, last_t = 0;
    bool have = false, suspect = false;
    double disagree_since = -1, agree_since = -1;
    long flagged = 0;
  };
  /// Sensor s's mean minus the mean of the other trusted sensors' means (none: NaN) [Pa].
  double difference(std::size_t s) const;
  bool disagrees_most(std::size_t s) const;

  SensorCheckDef def_;
  std::vector<Sensor> sensors_;
};

}  // namespace holdwatch::predictor
