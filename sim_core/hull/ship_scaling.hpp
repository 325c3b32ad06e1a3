// From a 2D hold section (per metre of hold length) to the ship.
//
// The cargo model simulates one transverse section of unit thickness; every hold represented
// by that section is assumed to carry the same cargo in the same state, so section moments,
// masses and inertias scale with the summed length of those holds. Holds with different cargo
// states need one section each and their ship moments added.
#pragma once

#include <vector>

#include "sim_core/hull/rigid_cargo.hpp"

namespace holdwatch::hull {

struct ShipScaling {
  double cargo_length = 0.0;  ///< summed length of the holds the section stands for [m]
  double displacement = 0.0;  ///< Delta of the whole ship [kg]

  /// count holds of equal length [m]. Throws std::invalid_argument for count < 0 or length < 0.
  static ShipScaling uniform_holds(double hold_length, int count, double displacement);
  /// Holds of the given lengths [m].
  static ShipScaling holds(const std::vector<double>& hold_lengths, double displacement);

  /// Section moment [N m / m] -> ship moment [N m].
  double moment(double moment_per_metre) const { return moment_per_metre * cargo_length; }
  /// Section mass [kg / m] -> ship cargo mass [kg].
  double mass(double mass_per_metre) const { return mass_per_metre * cargo_length; }
  /// Section roll inertia [kg m^2 / m] -> ship [kg m^2].
  double inertia(double inertia_per_metre) const { return inertia_per_metre * cargo_length; }
  /// Heeling arm of a section moment, M L / (Delta g) [m].
  double heeling_arm(double moment_per_metre) const;
  /// A section's cargo (mass and inertia per metre, CoG [m]) as ship-scale rigid cargo.
  RigidCargo cargo(double mass_per_metre, double cog_y, double cog_z,
                   double inertia_about_cog_per_metre) const;
};

}  // namespace holdwatch::hull
