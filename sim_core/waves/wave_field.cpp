#include "sim_core/waves/wave_field.hpp"

#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/random.hpp"

namespace holdwatch::waves {

void WaveField::add_component(double amplitude, double omega, double bin_width, double phase) {
  const double k = wave_number(omega, depth_);
  // Surface horizontal velocity factor cosh(k h)/sinh(k h); 1 in deep water.
  const double kh = k * depth_;
  const double coth =
      (std::isfinite(depth_) && depth_ > 0.0 && kh < 20.0) ? 1.0 / std::tanh(kh) : 1.0;
  amplitude_.push_back(amplitude);
  omega_.push_back(omega);
  bin_width_.push_back(bin_width);
  k_.push_back(k);
  phase_.push_back(phase);
  ak_.push_back(amplitude * k);
  aw_.push_back(amplitude * omega);
  aw2_.push_back(amplitude * omega * omega);
  u_amp_.push_back(amplitude * omega * coth);
  du_amp_.push_back(amplitude * omega * omega * coth);
}

WaveField WaveField::regular(const RegularWaveDef& def) {
  if (!(def.amplitude >= 0.0) || !(def.omega > 0.0)) {
    throw std::invalid_argument("RegularWaveDef: amplitude must be >= 0 and omega > 0");
  }
  WaveField field;
  field.depth_ = def.depth;
  field.add_component(def.amplitude, def.omega, 0.0, def.phase);
  return field;
}

WaveField WaveField::jonswap(const JonswapSeaDef& def) {
  const JonswapSpectrum& s = def.spectrum;
  if (!(s.significant_height > 0.0) || !(s.peak_period > 0.0) || def.component_count <= 0 ||
      !(def.omega_min_factor > 0.0) || !(def.omega_max_factor > def.omega_min_factor)) {
    throw std::invalid_argument(
        "JonswapSeaDef: need H_s > 0, T_p > 0, component_count > 0 and 0 < omega_min_factor < "
        "omega_max_factor");
  }
  WaveField field;
  field.depth_ = def.depth;
  const int n = def.component_count;
  const double wp = s.peak_frequency();
  const double lo = def.omega_min_factor * wp;
  const double ratio = std::pow(def.omega_max_factor / def.omega_min_factor, 1.0 / n);
  Random rng(def.seed);
  for (int i = 0; i < n; ++i) {
    const double edge0 = lo * std::pow(ratio, i);
    const double edge1 = edge0 * ratio;
    const double width = edge1 - edge0;
    const double omega = edge0 + width * rng.uniform();
    const double phase = 2.0 * kPi * rng.uniform();
    field.add_component(std::sqrt(2.0 * s.density(omega) * width), omega, width, phase);
  }
  return field;
}

WaveSample WaveField::sample(double x, double t) const {
  WaveSample out;
  const std::size_t n = omega_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = k_[i] * x - omega_[i] * t + phase_[i];
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    out.elevation += amplitude_[i] * c;
    out.elevation_rate += aw_[i] * s;
    out.elevation_accel -= aw2_[i] * c;
    out.slope -= ak_[i] * s;
    out.slope_rate += ak_[i] * omega_[i] * c;
    out.horizontal_velocity += u_amp_[i] * c;
    out.horizontal_accel += du_amp_[i] * s;
  }
  return out;
}

double WaveField::elevation(double x, double t) const {
  double eta = 0.0;
  const std::size_t n = omega_.size();
  for (std::size_t i = 0; i < n; ++i) {
    eta += amplitude_[i] * std::cos(k_[i] * x - omega_[i] * t + phase_[i]);
  }
  return eta;
}

double WaveField::slope(double x, double t) const {
  double slope = 0.0;
  const std::size_t n = omega_.size();
  for (std::size_t i = 0; i < n; ++i) {
    slope -= ak_[i] * std::sin(k_[i] * x - omega_[i] * t + phase_[i]);
  }
  return slope;
}

double WaveField::variance() const {
  double m0 = 0.0;
  for (double a : amplitude_) m0 += 0.5 * a * a;
  return m0;
}

double WaveField::autocorrelation(double tau) const {
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < omega_.size(); ++i) {
    const double a2 = amplitude_[i] * amplitude_[i];
    num += a2 * std::cos(omega_[i] * tau);
    den += a2;
  }
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace holdwatch::waves
