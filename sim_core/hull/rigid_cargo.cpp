#include "sim_core/hull/rigid_cargo.hpp"

#include <cmath>
#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::hull {

double roll_inertia_about_axis(const RigidCargo& c) {
  return c.inertia_about_cog + c.mass * (c.cog_y * c.cog_y + c.cog_z * c.cog_z);
}

double rigid_cargo_moment(const RigidCargo& c, const RollKinematics& k) {
  const double weight = c.mass * kGravity;
  return weight * (-c.cog_y * std::cos(k.roll) + c.cog_z * std::sin(k.roll)) -
         roll_inertia_about_axis(c) * k.roll_accel -
         c.mass * (c.cog_y * k.heave_accel - c.cog_z * k.sway_accel);
}

RigidShip with_rigid_cargo(const RigidShip& hull_part, const RigidCargo& cargo) {
  const double ratio = cargo.mass / hull_part.coefficients.displacement;
  RigidShip ship{hull_part.coefficients, hull_part.gz.with_kg_shift(ratio * cargo.cog_z)};
  ship.coefficients.roll_inertia += roll_inertia_about_axis(cargo);
  ship.coefficients.cog_offset_y += ratio * cargo.cog_y;
  return ship;
}

RigidShip without_rigid_cargo(const RigidShip& loaded, const RigidCargo& cargo) {
  const double inertia = roll_inertia_about_axis(cargo);
  if (inertia > loaded.coefficients.roll_inertia) {
    throw std::invalid_argument("without_rigid_cargo: cargo roll inertia exceeds the ship's");
  }
  const double ratio = cargo.mass / loaded.coefficients.displacement;
  RigidShip hull{loaded.coefficients, loaded.gz.with_kg_shift(-ratio * cargo.cog_z)};
  hull.coefficients.roll_inertia -= inertia;
  hull.coefficients.cog_offset_y -= ratio * cargo.cog_y;
  return hull;
}

}  // namespace holdwatch::hull
