#include "sim_core/waves/dispersion.hpp"

#include <cmath>

#include "sim_core/common/constants.hpp"

namespace holdwatch::waves {
namespace {

// tanh(k h) equals 1 to double precision beyond k h = 19.1; treat such depths as deep.
constexpr double kDeepKh = 20.0;

bool is_deep(double depth) {
  return !(depth > 0.0) || !std::isfinite(depth);
}

}  // namespace

double wave_number(double omega, double depth) {
  if (!(omega > 0.0)) return 0.0;
  const double k0 = omega * omega / kGravity;
  if (is_deep(depth) || k0 * depth > kDeepKh) return k0;
  const double y = k0 * depth;
  // Fenton & McKee (1990) explicit estimate, within ~0.1 % everywhere.
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  // f(x) = x tanh x - y is increasing and convex on x > 0, so Newton converges monotonically.
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double df = t + x * (1.0 - t * t);
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) <= 1e-15 * x) break;
  }
  return x / depth;
}

double angular_frequency(double k, double depth) {
  if (!(k > 0.0)) return 0.0;
  const double t = (is_deep(depth) || k * depth > kDeepKh) ? 1.0 : std::tanh(k * depth);
  return std::sqrt(kGravity * k * t);
}

double phase_speed(double omega, double depth) {
  const double k = wave_number(omega, depth);
  return k > 0.0 ? omega / k : 0.0;
}

}  // namespace holdwatch::waves
