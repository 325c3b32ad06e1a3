// P8: the same scene and seed give bit-identical states, run after run; another seed does not.
#include <gtest/gtest.h>

#include "sim_core/dem/cargo_model.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::dem {
namespace {

CargoSceneDef shaken(std::uint64_t seed) {
  CargoSceneDef s = testing::box_scene(300, 0.008);
  s.fill.seed = seed;
  s.fill.settle_time = 0.3;
  s.motion.sway = {0.1, 1.0, 0.0, Waveform::kSine};
  s.motion.roll = {0.2, 0.7, 0.0, Waveform::kSine};
  return s;
}

std::uint64_t run_hash(std::uint64_t seed) {
  CargoModel m(shaken(seed));
  m.advance(3000);
  return testing::state_hash(m);
}

TEST(Determinism, P8SameSeedSameBits) {
  const std::uint64_t a = run_hash(11);
  const std::uint64_t b = run_hash(11);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run_hash(12));
}

TEST(Determinism, FillDependsOnlyOnTheSeed) {
  CargoSceneDef s = shaken(4);
  s.fill.settle_time = 0;
  const CargoModel a(s), b(s);
  EXPECT_EQ(testing::state_hash(a), testing::state_hash(b));
}

}  // namespace
}  // namespace holdwatch::dem
