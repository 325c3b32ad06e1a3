// Stiff and extreme cases (mission request 2): nothing blows up, nothing leaves the hold,
// energy stays bounded.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_core/common/constants.hpp"
#include "sim_core/dem/cargo_model.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::dem {
namespace {

// Kinetic energy bound: every disk at the speed of a fall through the hold plus the hold's
// own peak speed, i.e. no energy from nowhere.
double energy_bound(const CargoModel& m, double extra_speed) {
  const double height = m.geometry().box_max.z - m.geometry().box_min.z;
  const double v = std::sqrt(2 * m.scene().gravity * height) + extra_speed;
  return 0.5 * m.total_mass() * v * v;
}

void expect_sane(const CargoModel& m, double extra_speed) {
  const CargoObservables o = m.observe();
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.particles_outside, 0);
  EXPECT_LT(o.kinetic_energy, energy_bound(m, extra_speed));
  EXPECT_LT(o.max_overlap, 0.5);
}

TEST(Extreme, NearZeroFriction) {
  CargoSceneDef s = testing::box_scene(500, 0.006, 0.001, 0.001);
  s.motion.sway = {0.2, 0.5, 0.0, Waveform::kSine};
  CargoModel m(s);
  for (int k = 0; k < 10; ++k) {
    m.advance(2000);
    expect_sane(m, 0.2 * 2 * kPi * 0.5);
  }
}

TEST(Extreme, TiltFromZeroTo89Degrees) {
  CargoSceneDef s = testing::box_scene(400, 0.007);
  s.hold_polygon = rectangle_polygon(0.5, 0.5, 0.0, -0.25);
  s.motion.tilt = {89.0 * kPi / 180.0, 2.0, 0.0};
  CargoModel m(s);
  const long steps = static_cast<long>(2.5 / m.dt());
  for (int k = 0; k < 5; ++k) {
    m.advance(steps / 5);
    expect_sane(m, 0.5);
  }
  // Tilted nearly onto its side, the cargo lies against the starboard (-y) wall.
  EXPECT_LT(m.observe().centre_of_gravity.y, -0.1);
}

TEST(Extreme, ViolentRoll60DegreesAt2Hz) {
  CargoSceneDef s = testing::box_scene(400, 0.007);
  s.hold_polygon = rectangle_polygon(0.5, 0.5, 0.0, -0.25);
  s.motion.roll = {60.0 * kPi / 180.0, 2.0, 0.0, Waveform::kSine};
  CargoModel m(s);
  // Hold wall speed at its farthest corner: omega_max * r_corner.
  const double wall_speed = (60.0 * kPi / 180.0) * 2 * kPi * 2.0 * std::sqrt(2 * 0.25 * 0.25);
  for (int k = 0; k < 10; ++k) {
    m.advance(static_cast<long>(0.2 / m.dt()));
    expect_sane(m, 2 * wall_speed);
  }
}

TEST(Extreme, SixteenThousandParticles) {
  CargoSceneDef s = testing::box_scene(16384, 0.0015);
  s.fill.settle_time = 0.2;
  s.motion.sway = {0.05, 1.0, 0.0, Waveform::kSine};
  CargoModel m(s);
  m.advance(static_cast<long>(0.1 / m.dt()));
  expect_sane(m, 0.5);
  EXPECT_EQ(m.particles().size(), 16384u);
}

TEST(Extreme, ParticlesTouchingAtStart) {
  CargoSceneDef s = testing::box_scene(600, 0.006);
  s.fill.spacing_factor = 1.0;
  s.fill.jitter = 0.0;
  s.fill.settle_time = 0.0;
  CargoModel m(s);
  m.advance(static_cast<long>(0.5 / m.dt()));
  expect_sane(m, 0.0);
}

TEST(Extreme, OverlappingAtStartIsPushedApartWithoutBlowingUp) {
  CargoSceneDef s = testing::box_scene(600, 0.006);
  s.fill.spacing_factor = 0.95;  // 5 % overlap on every lattice neighbour
  s.fill.jitter = 0.0;
  s.fill.settle_time = 0.0;
  CargoModel m(s);
  m.advance(static_cast<long>(0.5 / m.dt()));
  expect_sane(m, 1.0);
}

}  // namespace
}  // namespace holdwatch::dem
