#include "sim_core/waves/jonswap.hpp"

#include <cmath>

#include "sim_core/common/constants.hpp"

namespace holdwatch::waves {

double JonswapSpectrum::peak_frequency() const {
  return 2.0 * kPi / peak_period;
}

double JonswapSpectrum::density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  const double tp4 = std::pow(peak_period, 4);
  const double w4 = std::pow(omega, 4);
  const double wp = peak_frequency();
  const double sigma = omega <= wp ? sigma_low : sigma_high;
  const double r = (omega / wp - 1.0) / (sigma * std::sqrt(2.0));
  const double a = std::exp(-r * r);
  return 320.0 * significant_height * significant_height / tp4 / (w4 * omega) *
         std::exp(-1950.0 / (tp4 * w4)) * std::pow(gamma, a);
}

}  // namespace holdwatch::waves
