// Righting-arm (GZ) curve of an upright-symmetric ship on a fixed heel grid.
//
// Design: every curve is resampled once onto the same grid, 0 to 180 deg in 0.25 deg steps
// (kGridCount points), with the cumulative trapezoid integral stored beside it. GZ between grid
// points is linear, so the stored integral is exact for the curve as represented and
// gz(phi) / area(a, b) are O(1) lookups with no allocation; assessments that scan the curve
// are O(kGridCount). The predictor calls these many times per second.
//
// Angles: GZ is odd, GZ(-phi) = -GZ(phi), and 2 pi periodic; any phi is wrapped to
// (-pi, pi]. A table that stops short of 180 deg is continued linearly to GZ(180 deg) = 0
// (upside down the ship is again in equilibrium), so a curve whose last entry is negative
// stays negative until it capsizes fully instead of jumping to zero.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "sim_core/common/constants.hpp"

namespace holdwatch::stability {

constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

constexpr int kGridCount = 721;                       ///< grid points 0..180 deg [-]
constexpr double kGridStep = kPi / (kGridCount - 1);  ///< 0.25 deg [rad]

using GridArray = std::array<double, kGridCount>;

class GzCurve {
 public:
  /// Zero curve (GZ = 0, neutral).
  GzCurve();

  /// From a table: heel angles [rad] strictly ascending in [0, pi], GZ [m]; 0 is prepended if
  /// the first angle is above 0. gm0 [m] is the initial metacentric height; NaN takes the slope
  /// of the first table segment. Throws std::invalid_argument for an unusable table (fewer
  /// than 1 point, unsorted, angles outside [0, pi], non-finite values, GZ(0) != 0).
  static GzCurve from_table(const std::vector<double>& heel, const std::vector<double>& gz,
                            double gm0 = kUseTableSlope);

  /// Wall-sided formula GZ = sin phi (GM + BM tan^2 phi / 2) [m]; gm, bm [m]. It is exact only
  /// until deck-edge immersion or bilge emergence, and tan^2 grows without bound at 90 deg,
  /// so tan^2 is held at its value at cap_angle [rad] (0 < cap_angle < pi/2) beyond it:
  /// GZ = sin phi (GM + BM tan^2 cap / 2) there, which stays finite and returns to 0 at
  /// 180 deg. Use the deck-edge immersion angle atan(2 freeboard / B) as the cap for a real
  /// ship; use a GZ table for capsize studies.
  static GzCurve wall_sided(double gm, double bm, double cap_angle = deg_to_rad(40.0));

  /// The same ship with G raised by dkg [m]: GZ - dkg sin phi, GM - dkg.
  GzCurve with_kg_shift(double dkg) const;

  /// GZ [m] at any heel phi [rad] (odd, 2 pi periodic); NaN for a non-finite phi. O(1).
  double gz(double phi) const;
  /// Integral of GZ from phi0 to phi1 [m rad], both in [0, pi] (clamped). O(1).
  double area(double phi0, double phi1) const;
  /// Initial metacentric height GM0 [m].
  double gm() const { return gm_; }
  /// Largest GZ on (0, pi] [m] and the first heel where it occurs [rad].
  double max_gz() const { return max_gz_; }
  double angle_of_max_gz() const { return angle_of_max_gz_; }
  /// Angle of vanishing stability [rad]: the first heel above the angle of max GZ where GZ
  /// falls to <= 0 (pi if it never does); 0 if GZ has no positive part at all.
  double vanishing_angle() const { return vanishing_angle_; }

  /// GZ at grid point i (heel i kGridStep) [m], (kGridCount x 1).
  const GridArray& samples() const { return gz_; }
  /// Cumulative integral from 0 to grid point i [m rad], (kGridCount x 1).
  const GridArray& cumulative_area() const { return area_; }

  static constexpr double kUseTableSlope = std::numeric_limits<double>::quiet_NaN();

 private:
  void finish();  // area_, max and vanishing angle from gz_

  GridArray gz_{};
  GridArray area_{};
  double gm_ = 0.0;
  double max_gz_ = 0.0;
  double angle_of_max_gz_ = 0.0;
  double vanishing_angle_ = 0.0;
};

/// Linear interpolation of a grid array at heel phi in [0, pi] (clamped) [same unit].
double grid_value(const GridArray& values, double phi);
/// Integral of a piecewise-linear grid function from a to b, 0 <= a <= b <= pi, using the
/// cumulative array of that function. O(1).
double grid_integral(const GridArray& values, const GridArray& cumulative, double a, double b);
/// Cumulative trapezoid integral of a grid function.
GridArray grid_cumulative(const GridArray& values);

}  // namespace holdwatch::stability
