#include "sim_core/stability/gz_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdwatch::stability {
namespace {

double wrap_angle(double phi) {
  if (phi > -kPi && phi <= kPi) return phi;
  double w = std::fmod(phi + kPi, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w - kPi;
}

// Grid segment index and fraction for phi in [0, pi].
void locate(double phi, int& i, double& f) {
  // NaN maps to 0 so that the cast below stays defined.
  const double x = phi > 0.0 ? std::min(phi, kPi) / kGridStep : 0.0;
  i = std::min(static_cast<int>(x), kGridCount - 2);
  f = x - i;
}

}  // namespace

double grid_value(const GridArray& values, double phi) {
  int i = 0;
  double f = 0.0;
  locate(phi, i, f);
  return values[i] + f * (values[i + 1] - values[i]);
}

double grid_integral(const GridArray& values, const GridArray& cumulative, double a, double b) {
  auto integral_to = [&](double phi) {
    int i = 0;
    double f = 0.0;
    locate(phi, i, f);
    const double v = values[i] + f * (values[i + 1] - values[i]);
    return cumulative[i] + 0.5 * (values[i] + v) * f * kGridStep;
  };
  return integral_to(b) - integral_to(a);
}

GridArray grid_cumulative(const GridArray& values) {
  GridArray c{};
  for (int i = 1; i < kGridCount; ++i) {
    c[i] = c[i - 1] + 0.5 * (values[i - 1] + values[i]) * kGridStep;
  }
  return c;
}

GzCurve::GzCurve() {
  finish();
}

GzCurve GzCurve::from_table(const std::vector<double>& heel, const std::vector<double>& gz,
                            double gm0) {
  if (heel.empty() || heel.size() != gz.size()) {
    throw std::invalid_argument("GzCurve::from_table: heel and gz must be non-empty, same size");
  }
  std::vector<double> a;
  std::vector<double> g;
  if (heel.front() > 0.0) {
    a.push_back(0.0);
    g.push_back(0.0);
  }
  for (std::size_t i = 0; i < heel.size(); ++i) {
    if (!std::isfinite(heel[i]) || !std::isfinite(gz[i]) || heel[i] < 0.0 || heel[i] > kPi) {
      throw std::invalid_argument("GzCurve::from_table: heel must be finite in [0, pi], gz finite");
    }
    if (!a.empty() && !(heel[i] > a.back())) {
      throw std::invalid_argument("GzCurve::from_table: heel angles must be strictly ascending");
    }
    a.push_back(heel[i]);
    g.push_back(gz[i]);
  }
  if (g.front() != 0.0) {
    throw std::invalid_argument("GzCurve::from_table: GZ(0) must be 0 (upright-symmetric ship)");
  }
  // Continue to GZ(pi) = 0.
  if (a.back() < kPi) {
    a.push_back(kPi);
    g.push_back(0.0);
  }
  GzCurve c;
  std::size_t j = 0;
  for (int i = 0; i < kGridCount; ++i) {
    const double phi = i * kGridStep;
    while (j + 2 < a.size() && phi > a[j + 1]) ++j;
    const double f = (phi - a[j]) / (a[j + 1] - a[j]);
    c.gz_[i] = g[j] + std::clamp(f, 0.0, 1.0) * (g[j + 1] - g[j]);
  }
  c.gz_[kGridCount - 1] = 0.0;
  c.gm_ = std::isnan(gm0) ? (g[1] - g[0]) / (a[1] - a[0]) : gm0;
  c.finish();
  return c;
}

GzCurve GzCurve::wall_sided(double gm, double bm, double cap_angle) {
  if (!std::isfinite(gm) || !(bm >= 0.0) || !(cap_angle > 0.0) || !(cap_angle < 0.5 * kPi)) {
    throw std::invalid_argument(
        "GzCurve::wall_sided: need finite gm, bm >= 0 and 0 < cap_angle < pi/2");
  }
  const double tan_cap = std::tan(cap_angle);
  GzCurve c;
  for (int i = 0; i < kGridCount; ++i) {
    const double phi = i * kGridStep;
    const double t = phi < cap_angle ? std::tan(phi) : tan_cap;
    c.gz_[i] = std::sin(phi) * (gm + 0.5 * bm * t * t);
  }
  c.gz_[kGridCount - 1] = 0.0;
  c.gm_ = gm;
  c.finish();
  return c;
}

GzCurve GzCurve::with_kg_shift(double dkg) const {
  GzCurve c = *this;
  for (int i = 0; i < kGridCount; ++i) c.gz_[i] -= dkg * std::sin(i * kGridStep);
  c.gz_[kGridCount - 1] = 0.0;
  c.gm_ = gm_ - dkg;
  c.finish();
  return c;
}

double GzCurve::gz(double phi) const {
  if (!std::isfinite(phi)) return std::numeric_limits<double>::quiet_NaN();
  const double w = wrap_angle(phi);
  const double v = grid_value(gz_, std::abs(w));
  return w < 0.0 ? -v : v;
}

double GzCurve::area(double phi0, double phi1) const {
  return grid_integral(gz_, area_, std::clamp(phi0, 0.0, kPi), std::clamp(phi1, 0.0, kPi));
}

void GzCurve::finish() {
  area_ = grid_cumulative(gz_);
  int imax = 0;
  for (int i = 1; i < kGridCount; ++i) {
    if (gz_[i] > gz_[imax]) imax = i;
  }
  max_gz_ = gz_[imax];
  angle_of_max_gz_ = imax * kGridStep;
  if (!(max_gz_ > 0.0)) {
    vanishing_angle_ = 0.0;
    return;
  }
  vanishing_angle_ = kPi;
  for (int i = imax + 1; i < kGridCount; ++i) {
    if (gz_[i] <= 0.0) {
      // Linear zero crossing between i-1 (positive) and i.
      const double f = gz_[i - 1] / (gz_[i - 1] - gz_[i]);
      vanishing_angle_ = (i - 1 + f) * kGridStep;
      break;
    }
  }
}

}  // namespace holdwatch::stability
