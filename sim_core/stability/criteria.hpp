// Intact-stability criteria: 2008 IS Code Part A 2.2 and the International Grain Code A 7
// cargo-shift criteria, the Grain Code's assumed heeling arm replaced by any HeelingArm
// (e.g. the model's predicted moment). Every check scans the fixed GzCurve grid once:
// O(kGridCount), no allocation, results as small PODs.
//
// Choices: the angle of maximum GZ is the first global maximum on (0, 180 deg]; "GZ at 30 deg
// or more" is the largest GZ on [30 deg, 180 deg]; the flooding angle theta_f cuts the 0-40
// and 30-40 areas (30-40 is 0 when theta_f <= 30 deg). The residual area runs from the static
// heel to min(40 deg, theta_f, angle of maximum GZ - lambda). Without a static equilibrium
// the ship capsizes under the arm: heel is reported as 180 deg and the residual area as 0.
#pragma once

#include "sim_core/stability/gz_curve.hpp"
#include "sim_core/stability/heeling_arm.hpp"

namespace holdwatch::stability {

/// One criterion: pass = value >= limit (or value <= limit for an upper limit).
struct Criterion {
  double value = 0.0;  ///< achieved value [unit of the criterion]
  double limit = 0.0;  ///< required value [same unit]
  bool pass = false;
};

/// 2008 IS Code Part A 2.2 general intact criteria.
struct IsCodeResult {
  Criterion area_0_30;        ///< area under GZ 0-30 deg [m rad], >= 0.055
  Criterion area_0_40;        ///< 0-min(40 deg, theta_f) [m rad], >= 0.090
  Criterion area_30_40;       ///< 30-min(40 deg, theta_f) [m rad], >= 0.030
  Criterion gz_30_or_more;    ///< max GZ at heel >= 30 deg [m], >= 0.20
  Criterion angle_of_max_gz;  ///< [rad], >= 25 deg
  Criterion gm0;              ///< initial GM [m], >= 0.15
  bool all_pass = false;
};

/// Static equilibrium under a heeling arm.
struct StaticHeel {
  double angle = 0.0;  ///< first heel where GZ >= lambda [rad]; pi if none
  bool found = false;  ///< false: the arm exceeds GZ everywhere (capsize)
};

/// Residual stability between GZ and lambda.
struct ResidualArea {
  double area = 0.0;       ///< integral of GZ - lambda from the static heel to end [m rad]
  double end_angle = 0.0;  ///< min(40 deg, theta_f, angle of max GZ - lambda) [rad]
};

/// International Grain Code A 7.1 cargo-shift criteria.
struct GrainCodeResult {
  Criterion heel_angle;             ///< static heel from the shift [rad], <= min(12 deg, deck edge)
  Criterion residual_area;          ///< [m rad], >= 0.075
  Criterion gm0;                    ///< initial GM [m], >= 0.30
  double residual_end_angle = 0.0;  ///< upper limit of the residual area [rad]
  bool capsizes = false;            ///< no static equilibrium
  bool all_pass = false;
};

/// IS Code 2.2; flooding_angle theta_f [rad] (pi: no openings).
IsCodeResult assess_is_code(const GzCurve& gz, double flooding_angle = kPi);

/// First intersection of GZ and lambda on [0, pi]; not found (capsize) for a non-finite arm.
StaticHeel static_heel_angle(const GzCurve& gz, const HeelingArm& arm);

/// Angle of vanishing stability [rad] under the arm lambda = transverse cos phi + vertical sin
/// phi [m]: the upper end of the range of positive stability that starts at the static heel,
/// i.e. the first heel above the first positive GZ - lambda where it falls to <= 0 again
/// (pi if it never does). 0 if GZ - lambda has no positive part on (0, pi); pi/2 if its first
/// positive part begins at or beyond 90 deg (no equilibrium short of the beam ends: passing
/// 90 deg the ship does not come back). Unlike GzCurve::vanishing_angle (the end of the range
/// that holds the largest GZ) this follows the range the ship is in, which matters once the arm
/// makes GZ - lambda positive again near 180 deg (a shifted cargo: lambda(pi) = -transverse).
/// O(kGridCount) at most, no allocation.
double vanishing_angle_under_arm(const GzCurve& gz, double transverse, double vertical = 0.0);

/// Residual area from the static heel; flooding_angle [rad].
ResidualArea residual_area(const GzCurve& gz, const HeelingArm& arm, double flooding_angle = kPi);

/// Grain Code criteria; the arm is assessed toward the side it heels to; flooding_angle and
/// deck_edge_angle (angle of deck-edge immersion, 2008 Grain Code A 7.1.1) [rad].
GrainCodeResult assess_grain_code(const GzCurve& gz, const HeelingArm& arm,
                                  double flooding_angle = kPi, double deck_edge_angle = kPi);

}  // namespace holdwatch::stability
