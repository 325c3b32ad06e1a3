// Cargo treated as a rigid body glued to the hold, for checks of the coupled model and for
// moving cargo mass between the hull model and a cargo model.
//
// The moment a glued rigid cargo exerts on the hold walls about the roll axis O (2D, hull
// frame, r = OG = (y, z), gravity in the heeled hull frame g (0, -sin phi, -cos phi)):
//   M = m g (-y cos phi + z sin phi) - (I_G + m |r|^2) phi'' - m (y a_z - z a_y)
// (the weight's moment minus the rate of change of the cargo's angular momentum about the
// accelerating point O, a_O = (a_y, a_z) in hull axes). This is what the DEM must return for
// particles glued to the hold (validation P4).
//
// Equivalence (P4 part 2): a hull model that carries everything except the cargo, plus this
// cargo moment, is the same differential equation as a rigid ship whose inertia includes
// I_G + m |r|^2, whose GZ is lowered by (m / Delta) z sin phi (the KG rise) and whose
// transverse CoG offset is raised by (m / Delta) y. with_rigid_cargo() builds that ship;
// without_rigid_cargo() is its inverse, giving the hull part to couple with a cargo model from
// a loaded ship's data (Delta stays the whole displacement: buoyancy carries the cargo too).
#pragma once

#include "sim_core/hull/roll_model.hpp"
#include "sim_core/stability/gz_curve.hpp"

namespace holdwatch::hull {

struct RigidCargo {
  double mass = 0.0;               ///< m [kg] (ship scale)
  double cog_y = 0.0;              ///< y of its CoG from the roll axis, port positive [m]
  double cog_z = 0.0;              ///< z of its CoG from the roll axis, up positive [m]
  double inertia_about_cog = 0.0;  ///< I_G about an x axis through its CoG [kg m^2]
};

/// A rigid ship's roll data: coefficients and its GZ curve.
struct RigidShip {
  RollCoefficients coefficients;
  stability::GzCurve gz;
};

/// I_G + m (y^2 + z^2) [kg m^2].
double roll_inertia_about_axis(const RigidCargo& cargo);
/// Moment of the glued cargo on the hold walls about the roll axis [N m].
double rigid_cargo_moment(const RigidCargo& cargo, const RollKinematics& motion);
/// The hull part plus the cargo as one rigid ship (same Delta).
RigidShip with_rigid_cargo(const RigidShip& hull_part, const RigidCargo& cargo);
/// Inverse of with_rigid_cargo. Throws std::invalid_argument if the cargo's inertia exceeds
/// the ship's roll inertia.
RigidShip without_rigid_cargo(const RigidShip& loaded, const RigidCargo& cargo);

}  // namespace holdwatch::hull
