// Physics laws of the contact model: P1 restitution, P2 energy conservation, P3 incline
// (sliding and rolling resistance), and persistence of contact history.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_core/common/constants.hpp"
#include "sim_core/common/random.hpp"
#include "sim_core/dem/cargo_model.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::dem {
namespace {

// Drops one disk onto the floor with no gravity and measures exit / entry normal velocity.
double measured_restitution(double beta, int dashpot_mode, double approach_speed) {
  CargoSceneDef s = testing::single_disk_scene(0.01, 0.2, 0.2);
  s.gravity = 0;
  s.contact.model = ContactModelKind::kLinear;
  s.contact.damping_normal = beta;
  s.contact.damping_shear = beta;
  s.contact.dashpot_mode = dashpot_mode;
  s.time.auto_dt_fraction = 0.02;
  CargoModel m(s);
  ParticleArrays& p = m.mutable_particles();
  p.y[0] = 0.0;
  p.z[0] = 0.05;
  p.vy[0] = 0.0;
  p.vz[0] = -approach_speed;
  // Long enough to reach the floor and leave it again.
  const long steps = static_cast<long>(std::ceil((0.1 / approach_speed) / m.dt()));
  m.advance(steps);
  return m.particles().vz[0] / approach_speed;
}

TEST(ContactLaw, P1RestitutionMatchesTheDampedOscillator) {
  for (double beta : {0.0, 0.05, 0.2, 0.5}) {
    const double expected = std::exp(-beta * kPi / std::sqrt(1 - beta * beta));
    const double e = measured_restitution(beta, 0, 0.5);
    EXPECT_NEAR(e, expected, 0.01 * expected) << "beta = " << beta;
  }
}

TEST(ContactLaw, NoTensionDashpotGivesAtLeastTheLinearRestitution) {
  // Mode 3 lets the disk go when the total force reaches zero, before the overlap closes: the
  // dashpot cannot pull it back, so it leaves faster than the full linear dashpot allows.
  const double beta = 0.2;
  const double linear = std::exp(-beta * kPi / std::sqrt(1 - beta * beta));
  const double e = measured_restitution(beta, 3, 0.5);
  EXPECT_GE(e, linear * 0.999);
  EXPECT_LT(e, 1.0);
}

TEST(ContactLaw, P2EnergyIsConservedInAnElasticGas) {
  CargoSceneDef s = testing::box_scene(120, 0.01, 0.0, 0.0);
  s.gravity = 0;
  s.contact.damping_normal = 0;
  s.contact.damping_shear = 0;
  s.contact.dashpot_mode = 0;
  s.fill.spacing_factor = 2.0;
  s.fill.settle_time = 0;
  s.time.auto_dt_fraction = 0.02;  // t_c / 50, as MercuryDPM
  CargoModel m(s);
  ParticleArrays& p = m.mutable_particles();
  holdwatch::Random rng(5);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vy[i] = rng.uniform(-0.5, 0.5);
    p.vz[i] = rng.uniform(-0.5, 0.5);
  }
  m.advance(1);
  const double e0 = m.observe().kinetic_energy + m.contact_potential_energy();
  ASSERT_GT(e0, 0);
  double worst = 0;
  for (int block = 0; block < 100; ++block) {
    m.advance(1000);
    const double e = m.observe().kinetic_energy + m.contact_potential_energy();
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  EXPECT_LT(worst, 1e-3) << "largest relative energy error over 1e5 steps";
  EXPECT_GT(m.neighbour_rebuilds(), 10) << "the gas must actually move and collide";
}

struct InclineResult {
  double displacement;  ///< along the floor after the tilt has been reached [m]
  double acceleration;  ///< mean acceleration along the floor over that time [m/s^2]
  double spin;          ///< final spin [rad/s]
};

// One disk resting on the floor of a wide box tilted gently (0.5 s ramp) to theta, then held.
InclineResult run_incline(double theta, double mu, double mu_r, double seconds) {
  CargoSceneDef s = testing::single_disk_scene(0.01, 2.0, 0.2);
  s.layers[0].friction = mu;
  s.layers[0].rolling_friction = mu_r;
  s.fill.settle_time = 0.3;
  s.motion.tilt = {theta, 0.5, 0.0};
  CargoModel m(s);
  m.advance(static_cast<long>(0.6 / m.dt()));
  const double y0 = m.particles().y[0], v0 = m.particles().vy[0];
  const long steps = static_cast<long>(seconds / m.dt());
  m.advance(steps);
  const ParticleArrays& p = m.particles();
  const double t = static_cast<double>(steps) * m.dt();
  return {p.y[0] - y0, (p.vy[0] - v0) / t, p.spin[0]};
}

TEST(ContactLaw, P3DiskWithRollingLockedSticksBelowAndSlidesAboveTheFrictionAngle) {
  const double mu = 0.5;
  const double locked = 1e6;
  const InclineResult stick = run_incline(std::atan(0.8 * mu), mu, locked, 0.5);
  EXPECT_LT(std::abs(stick.displacement), 1e-5);
  const double theta = std::atan(1.2 * mu);
  const InclineResult slide = run_incline(theta, mu, locked, 0.5);
  // Sliding down a floor tilted starboard-down moves the disk to -y at a = g (sin - mu cos).
  const double a = 9.81 * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_LT(slide.displacement, -1e-3);
  EXPECT_NEAR(-slide.acceleration, a, 0.05 * a);
}

TEST(ContactLaw, P3RollingResistanceHoldsADiskBelowItsLimitOnly) {
  const double mu = 2.0;  // no sliding
  const double mu_r = 0.3;
  const InclineResult held = run_incline(std::atan(0.8 * mu_r), mu, mu_r, 0.5);
  EXPECT_LT(std::abs(held.displacement), 1e-5);
  const InclineResult rolls = run_incline(std::atan(1.3 * mu_r), mu, mu_r, 0.5);
  EXPECT_LT(rolls.displacement, -1e-3);
  EXPECT_GT(std::abs(rolls.spin), 0.1) << "it rolls rather than slides";
}

TEST(ContactLaw, ShearHistorySurvivesNeighbourRebuilds) {
  // A disk held by static friction on an incline stays put only if its shear spring keeps its
  // force from step to step. Forcing a list rebuild at every step makes every contact go
  // through the history merge thousands of times.
  CargoSceneDef s = testing::single_disk_scene(0.01, 2.0, 0.2);
  s.layers[0].friction = 0.5;
  s.layers[0].rolling_friction = 1e6;
  s.fill.settle_time = 0.3;
  s.motion.tilt = {std::atan(0.4), 0.5, 0.0};
  CargoModel m(s);
  m.advance(static_cast<long>(0.6 / m.dt()));
  const double y0 = m.particles().y[0];
  const long rebuilds_before = m.neighbour_rebuilds();
  const long steps = static_cast<long>(0.5 / m.dt());
  for (long k = 0; k < steps; ++k) {
    m.radii_changed();  // forces a rebuild on the next step
    m.step();
  }
  EXPECT_GE(m.neighbour_rebuilds() - rebuilds_before, steps);
  EXPECT_LT(std::abs(m.particles().y[0] - y0), 1e-5);
}

}  // namespace
}  // namespace holdwatch::dem
