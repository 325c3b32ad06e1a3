// Stable time step of the explicit integrator.
//
// For one contact spring of stiffness k on an effective mass m the central-difference scheme is
// stable for dt < 2/omega (omega = sqrt(k/m)), reduced to (2/omega)(sqrt(1+beta^2) - beta) by a
// dashpot of damping ratio beta. Four single-contact modes are checked, for the lightest disk:
//   pair normal      k_n (1/m1 + 1/m2)
//   pair tangential  k_s (1/m1 + 1/m2 + r1^2/I1 + r2^2/I2) = 6 k_s/m for equal disks: a disk
//                    slides and spins at once, so this mode is the stiffest (LAMMPS sees it too)
//   wall normal      k_w / m          (PFC: a ball-wall contact is twice as stiff, L = r)
//   wall tangential  3 k_sw / m
// A disk in a packing is held by several springs at once; like a chain of equal springs, whose
// highest mode is sqrt(2) times that of one pair, the limit is taken as 1/sqrt(2) of the single-
// contact bound. On the V1 scene this accepts 1e-3 s for 256 disks and 5e-4 s for 2844 disks and
// refuses 1e-3 s for 1024 and 2844 disks, as the LAMMPS runs on this machine require.
#include <algorithm>
#include <cmath>

#include "sim_core/common/constants.hpp"
#include "sim_core/dem/cargo_scene.hpp"

namespace holdwatch::dem {

TimeStepLimits time_step_limits(const ContactDef& contact, const ParticlesDef& particles,
                                double thickness, double auto_dt_fraction) {
  const double r = particles.radius_min;
  const double m = particles.density * kPi * r * r * thickness;
  // k_n = 2 rbar t E* / L is largest for equal radii (rbar / L = 1/2): k_n = t E*.
  const double k_pair = thickness * contact.effective_modulus;
  const double k_wall = 2.0 * thickness * contact.effective_modulus;
  const double ks_pair = k_pair / contact.normal_to_shear_ratio;
  const double ks_wall = k_wall / contact.normal_to_shear_ratio;
  struct Mode {
    const char* name;
    double omega;
  };
  const Mode modes[] = {
      {"pair normal", std::sqrt(2.0 * k_pair / m)},
      {"pair tangential", std::sqrt(6.0 * ks_pair / m)},
      {"wall normal", std::sqrt(k_wall / m)},
      {"wall tangential", std::sqrt(3.0 * ks_wall / m)},
  };
  const Mode* stiffest = &modes[0];
  for (const Mode& mode : modes) {
    if (mode.omega > stiffest->omega) stiffest = &mode;
  }
  const double beta = std::max(contact.damping_normal, contact.damping_shear);
  const double damping_factor = std::sqrt(1.0 + beta * beta) - beta;
  const double packing_factor = 1.0 / std::sqrt(2.0);
  TimeStepLimits limits;
  limits.stiffest_mode_frequency = stiffest->omega;
  limits.stiffest_mode = stiffest->name;
  limits.contact_duration = kPi / stiffest->omega;
  limits.stable_limit = packing_factor * damping_factor * 2.0 / stiffest->omega;
  limits.automatic = std::min(auto_dt_fraction * limits.contact_duration, limits.stable_limit);
  return limits;
}

}  // namespace holdwatch::dem
