// Heeling-arm curves lambda(phi) [m] on the GzCurve grid (0 to 180 deg).
//
// A heeling moment M_h(phi) [N m] is expressed as an arm lambda = M_h / (Delta g), positive
// when it heels the ship to positive roll (starboard down), so it can be set against GZ.
//
// Static arm from a cargo CoG shift (dy, dz) of cargo mass m (hull frame, y to port):
// the cargo weight m g acting at the shifted point has the moment
//   M_h(phi) = m g (-dy cos phi + dz sin phi)
// about the roll axis (gravity in the heeled hull frame is g (0, -sin phi, -cos phi)), so a
// shift to starboard (dy < 0) heels to starboard and its arm falls off with cos phi, the usual
// form lambda = lambda_0 cos phi; a rise dz adds dz sin phi (the same as a KG rise).
// Dynamic arm: the moment the cargo exerts on the hold walls, from the DEM, includes the
// cargo's inertial reaction as well; lambda_dyn = M_wall / (Delta g) at the current heel, or a
// table of quasi-static wall moments against heel (a slow DEM tilt) as a full curve.
// International Grain Code: lambda_0 = VHM / (SF Delta), lambda_40 = 0.8 lambda_0, a straight
// line through both (A 7.1, continued linearly beyond 40 deg).
#pragma once

#include <vector>

#include "sim_core/stability/gz_curve.hpp"

namespace holdwatch::stability {

/// lambda = M / (Delta g) [m]; moment [N m], displacement Delta [kg] (> 0).
double heeling_arm_from_moment(double moment, double displacement);

class HeelingArm {
 public:
  /// lambda = 0.
  HeelingArm();
  /// lambda(phi) = arm [m] at every heel.
  static HeelingArm constant(double arm);
  /// lambda(phi) = transverse cos phi + vertical sin phi; both arms [m].
  static HeelingArm cosine(double transverse, double vertical = 0.0);
  /// From a cargo CoG shift: cargo_mass [kg], shift_y, shift_z [m] (hull frame, ship scale),
  /// displacement Delta [kg]. lambda = (m / Delta)(-shift_y cos phi + shift_z sin phi).
  static HeelingArm from_cargo_shift(double cargo_mass, double shift_y, double shift_z,
                                     double displacement);
  /// Grain Code: volumetric heeling moment vhm [m^4], stowage factor [m^3/kg] (1 m^3/t =
  /// 1e-3 m^3/kg), displacement [kg]. lambda_0 = vhm / (SF Delta), lambda_40 = 0.8 lambda_0.
  static HeelingArm grain_code(double vhm, double stowage_factor, double displacement);
  /// From a table of heeling moments [N m] at heel angles [rad] (ascending, in [0, pi]),
  /// linear between entries and held constant outside; displacement [kg].
  static HeelingArm from_moment_table(const std::vector<double>& heel,
                                      const std::vector<double>& moment, double displacement);

  /// lambda [m] at heel phi [rad] in [0, pi] (clamped). O(1).
  double arm(double phi) const { return grid_value(arm_, phi); }
  /// The arm seen from the side it heels to: -lambda if lambda(0) < 0 (the mirror image, so a
  /// port-heeling arm can be assessed against the odd GZ curve on the positive side).
  HeelingArm toward_positive() const;

  const GridArray& samples() const { return arm_; }  ///< (kGridCount x 1) [m]

 private:
  GridArray arm_{};
};

}  // namespace holdwatch::stability
