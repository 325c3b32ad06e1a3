// Stable time step of the explicit integrator.
//
// A linear mode of frequency omega and damping ratio beta, integrated by velocity Verlet with the
// dashpot on the half-step velocity, is stable for dt < (2/omega)(sqrt(1+beta^2) - beta). The
// scene's limit is the smallest such bound over the modes of the lightest disk:
//   pair normal        omega^2 = 2 k_n/m,        beta_n           (one contact, m_c = m/2)
//   packing normal     omega^2 = 4 k_n/m,        sqrt(2) beta_n   (a chain, neighbours opposite)
//   pair tangential    omega^2 = 6 k_s/m,        sqrt(3) beta_s   (slide + spin of both disks)
//   packing spin       omega^2 = 16 k_s/m,       2 sqrt(2) beta_s (square packing, neighbours
//                                                                  spinning the other way)
//   wall normal        omega^2 = k_w/m,          beta_n           (PFC: L = r, twice as stiff)
//   wall tangential    omega^2 = 3 k_sw/m,       sqrt(3) beta_s
// The shear dashpot damps the fast spin modes hard (beta_eff = 2.8 beta_s), which lowers their
// bound: that is why, with beta_s = 0.2, 2844 disks at 5e-4 s heat up here while the LAMMPS peer
// scripts (no shear dashpot) run them. Measured on V1-like beds (1024 disks, r = 5 mm): stable at
// 4.7e-4 s, heating at 6.5e-4 s; this bound gives 5.8e-4 s. A 10 % margin is kept below it.
#include <algorithm>
#include <cmath>

#include "sim_core/common/constants.hpp"
#include "sim_core/dem/cargo_scene.hpp"

namespace holdwatch::dem {

TimeStepLimits time_step_limits(const ContactDef& contact, const ParticlesDef& particles,
                                double thickness, double auto_dt_fraction) {
  const double r = particles.radius_min;
  return time_step_limits_for_mass(contact, particles.density * kPi * r * r * thickness, thickness,
                                   auto_dt_fraction);
}

TimeStepLimits time_step_limits_for_mass(const ContactDef& contact, double m, double thickness,
                                         double auto_dt_fraction) {
  // k_n = 2 rbar t E* / L is largest for equal radii (rbar / L = 1/2): k_n = t E*, whatever the
  // radius, so a disk that shrinks while keeping its mass does not change the limit.
  const double kn = thickness * contact.effective_modulus;
  const double kw = 2.0 * thickness * contact.effective_modulus;
  const double ks = kn / contact.normal_to_shear_ratio;
  const double ksw = kw / contact.normal_to_shear_ratio;
  const double bn = contact.damping_normal, bs = contact.damping_shear;
  struct Mode {
    const char* name;
    double omega;
    double beta;
  };
  const Mode modes[] = {
      {"pair normal", std::sqrt(2.0 * kn / m), bn},
      {"packing normal", std::sqrt(4.0 * kn / m), std::sqrt(2.0) * bn},
      {"pair tangential", std::sqrt(6.0 * ks / m), std::sqrt(3.0) * bs},
      {"packing spin", std::sqrt(16.0 * ks / m), 2.0 * std::sqrt(2.0) * bs},
      {"wall normal", std::sqrt(kw / m), bn},
      {"wall tangential", std::sqrt(3.0 * ksw / m), std::sqrt(3.0) * bs},
  };
  constexpr double kMargin = 0.9;
  TimeStepLimits limits;
  limits.stable_limit = 1e300;
  for (const Mode& mode : modes) {
    const double bound = 2.0 / mode.omega * (std::sqrt(1.0 + mode.beta * mode.beta) - mode.beta);
    if (kMargin * bound < limits.stable_limit) {
      limits.stable_limit = kMargin * bound;
      limits.stiffest_mode = mode.name;
    }
    limits.stiffest_mode_frequency = std::max(limits.stiffest_mode_frequency, mode.omega);
  }
  limits.contact_duration = kPi / limits.stiffest_mode_frequency;
  limits.automatic = std::min(auto_dt_fraction * limits.contact_duration, limits.stable_limit);
  return limits;
}

}  // namespace holdwatch::dem
