#include "sim_core/stability/heeling_arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace holdwatch::stability {

double heeling_arm_from_moment(double moment, double displacement) {
  if (!(displacement > 0.0)) throw std::invalid_argument("heeling arm: displacement <= 0");
  return moment / (displacement * kGravity);
}

HeelingArm::HeelingArm() = default;

HeelingArm HeelingArm::constant(double arm) {
  HeelingArm h;
  h.arm_.fill(arm);
  return h;
}

HeelingArm HeelingArm::cosine(double transverse, double vertical) {
  HeelingArm h;
  for (int i = 0; i < kGridCount; ++i) {
    const double phi = i * kGridStep;
    h.arm_[i] = transverse * std::cos(phi) + vertical * std::sin(phi);
  }
  return h;
}

HeelingArm HeelingArm::from_cargo_shift(double cargo_mass, double shift_y, double shift_z,
                                        double displacement) {
  if (!(displacement > 0.0)) throw std::invalid_argument("from_cargo_shift: displacement <= 0");
  const double r = cargo_mass / displacement;
  return cosine(-r * shift_y, r * shift_z);
}

HeelingArm HeelingArm::grain_code(double vhm, double stowage_factor, double displacement) {
  if (!(stowage_factor > 0.0) || !(displacement > 0.0)) {
    throw std::invalid_argument("grain_code: stowage factor and displacement must be > 0");
  }
  const double lambda0 = vhm / (stowage_factor * displacement);
  const double slope = -0.2 * lambda0 / deg_to_rad(40.0);
  HeelingArm h;
  for (int i = 0; i < kGridCount; ++i) h.arm_[i] = lambda0 + slope * (i * kGridStep);
  return h;
}

HeelingArm HeelingArm::from_moment_table(const std::vector<double>& heel,
                                         const std::vector<double>& moment, double displacement) {
  if (heel.empty() || heel.size() != moment.size() || !(displacement > 0.0)) {
    throw std::invalid_argument("from_moment_table: need matching non-empty tables, Delta > 0");
  }
  for (std::size_t i = 0; i < heel.size(); ++i) {
    if (!std::isfinite(heel[i]) || !std::isfinite(moment[i]) || heel[i] < 0.0 || heel[i] > kPi ||
        (i > 0 && !(heel[i] > heel[i - 1]))) {
      throw std::invalid_argument(
          "from_moment_table: heel must ascend strictly within [0, pi], values finite");
    }
  }
  const double w = displacement * kGravity;
  HeelingArm h;
  std::size_t j = 0;
  for (int i = 0; i < kGridCount; ++i) {
    const double phi = i * kGridStep;
    if (heel.size() == 1 || phi <= heel.front()) {
      h.arm_[i] = moment.front() / w;
    } else if (phi >= heel.back()) {
      h.arm_[i] = moment.back() / w;
    } else {
      while (phi > heel[j + 1]) ++j;
      const double f = (phi - heel[j]) / (heel[j + 1] - heel[j]);
      h.arm_[i] = (moment[j] + f * (moment[j + 1] - moment[j])) / w;
    }
  }
  return h;
}

HeelingArm HeelingArm::toward_positive() const {
  HeelingArm h = *this;
  if (arm_[0] < 0.0) {
    for (double& v : h.arm_) v = -v;
  }
  return h;
}

}  // namespace holdwatch::stability
