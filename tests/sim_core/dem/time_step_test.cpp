// The automatic step and the refusal of unstable steps (physics.md 1.2, validation V1 notes).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim_core/dem/cargo_model.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::dem {
namespace {

TimeStepLimits v1_limits(double r) {
  const CargoSceneDef s = testing::box_scene(1, r);
  return time_step_limits(s.contact, s.particles, s.thickness, s.time.auto_dt_fraction);
}

TEST(TimeStep, V1LimitsCatchTheStepsThatHeatUpOrBlowUp) {
  // LAMMPS at k_n = 1e5 N/m: 1e-3 s stable for r = 0.01 only (1024 disks heat up, 2844 blow up).
  EXPECT_GT(v1_limits(0.01).stable_limit, 1e-3);
  EXPECT_LT(v1_limits(0.005).stable_limit, 1e-3);
  EXPECT_LT(v1_limits(0.003).stable_limit, 1e-3);
  EXPECT_GT(v1_limits(0.005).stable_limit, 5e-4);
  // With the shear dashpot of physics.md 2.7 the spin modes of 3 mm disks need < 5e-4 s...
  EXPECT_LT(v1_limits(0.003).stable_limit, 5e-4);
  // ...and without it (as in the LAMMPS scripts) 5e-4 s is accepted for all three.
  CargoSceneDef s = testing::box_scene(1, 0.003);
  s.contact.damping_shear = 0;
  EXPECT_GT(time_step_limits(s.contact, s.particles, 1.0, 0.1).stable_limit, 5e-4);
}

TEST(TimeStep, ContactDurationsAreThoseOfTheLinearSpring) {
  // Normal pair contact of equal disks: t_c = pi sqrt(m / (2 k_n)); the stiffest mode is the
  // tangential one, sqrt(3) times faster for kappa = 2.
  const double m = 2500 * 3.14159265358979 * 0.005 * 0.005;
  const double omega_normal = std::sqrt(2 * 1e5 / m);
  const TimeStepLimits l = v1_limits(0.005);
  // Fastest: the spin mode of a packing, 4 sqrt(k_s/m) = 2 sqrt(2) omega_normal for kappa = 2.
  EXPECT_NEAR(l.stiffest_mode_frequency, 2.0 * omega_normal, 1e-6 * omega_normal);
  EXPECT_STREQ(l.stiffest_mode, "packing spin");
  EXPECT_LE(l.automatic, l.contact_duration / 10 + 1e-15);
}

TEST(TimeStep, UnstableRequestIsRefusedWithTheLimitInTheMessage) {
  CargoSceneDef s = testing::box_scene(1024, 0.005);
  s.time.dt = 1e-3;
  try {
    CargoModel m(s);
    FAIL() << "dt = 1e-3 s must be refused for 1024 disks";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exceeds the stability limit"), std::string::npos) << what;
    EXPECT_NE(what.find("packing spin"), std::string::npos) << what;
  }
}

TEST(TimeStep, StiffContactsGetASmallerAutomaticStepAndStayBounded) {
  for (double modulus : {1e7, 1e9}) {
    CargoSceneDef s = testing::box_scene(100, 0.01);
    s.contact.effective_modulus = modulus;
    s.fill.settle_time = 0.05;
    CargoModel m(s);
    // The step shrinks with 1/sqrt(E*).
    EXPECT_LE(m.dt(), m.limits().contact_duration / 10 * (1 + 1e-12));
    EXPECT_LT(m.dt(), 6e-4 * std::sqrt(1e5 / modulus));
    m.advance(2000);
    const CargoObservables o = m.observe();
    EXPECT_TRUE(o.finite);
    EXPECT_EQ(o.particles_outside, 0);
    EXPECT_LT(o.max_overlap, 0.01) << "stiff contacts overlap little";
  }
}

TEST(TimeStep, StepJustBelowTheLimitStaysBounded) {
  CargoSceneDef s = testing::box_scene(400, 0.005);
  const TimeStepLimits l = time_step_limits(s.contact, s.particles, s.thickness, 0.1);
  s.time.dt = 0.98 * l.stable_limit;
  s.fill.settle_time = 1.0;
  CargoModel m(s);
  m.advance(static_cast<long>(1.0 / m.dt()));
  const CargoObservables o = m.observe();
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.particles_outside, 0);
  // A settled bed: kinetic energy far below the potential energy scale m g h ~ 1e1 J.
  EXPECT_LT(o.kinetic_energy, 0.05);
}

}  // namespace
}  // namespace holdwatch::dem
