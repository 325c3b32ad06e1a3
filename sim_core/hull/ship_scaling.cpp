#include "sim_core/hull/ship_scaling.hpp"

#include <stdexcept>

#include "sim_core/common/constants.hpp"

namespace holdwatch::hull {

ShipScaling ShipScaling::uniform_holds(double hold_length, int count, double displacement) {
  if (count < 0 || !(hold_length >= 0.0)) {
    throw std::invalid_argument("ShipScaling: hold length and count must be >= 0");
  }
  return {hold_length * count, displacement};
}

ShipScaling ShipScaling::holds(const std::vector<double>& hold_lengths, double displacement) {
  double total = 0.0;
  for (double l : hold_lengths) {
    if (!(l >= 0.0)) throw std::invalid_argument("ShipScaling: hold lengths must be >= 0");
    total += l;
  }
  return {total, displacement};
}

double ShipScaling::heeling_arm(double moment_per_metre) const {
  if (!(displacement > 0.0)) throw std::invalid_argument("ShipScaling: displacement <= 0");
  return moment(moment_per_metre) / (displacement * kGravity);
}

RigidCargo ShipScaling::cargo(double mass_per_metre, double cog_y, double cog_z,
                              double inertia_about_cog_per_metre) const {
  return {mass(mass_per_metre), cog_y, cog_z, inertia(inertia_about_cog_per_metre)};
}

}  // namespace holdwatch::hull
