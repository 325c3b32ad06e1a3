#include "sim_core/dem/neighbour_skin.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace holdwatch::dem {
namespace {

struct Disks {
  std::vector<double> y, z, y0, z0, r, r0;
  explicit Disks(std::size_t n) : y(n), z(n), y0(n), z0(n), r(n, 0.01), r0(n, 0.01) {}
  bool moved(double limit2) const {
    return any_moved(y.size(), y.data(), z.data(), y0.data(), z0.data(), limit2);
  }
  bool moved_or_grown(double half_skin) const {
    return any_moved_or_grown(y.size(), y.data(), z.data(), y0.data(), z0.data(), r.data(),
                              r0.data(), half_skin);
  }
};

// The test a disk at a time, with an early exit: what the vector passes must answer.
bool expected_moved(const Disks& d, double limit2) {
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    const double dy = d.y[i] - d.y0[i], dz = d.z[i] - d.z0[i];
    if (dy * dy + dz * dz > limit2) return true;
  }
  return false;
}

bool expected_moved_or_grown(const Disks& d, double half_skin) {
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    const double dy = d.y[i] - d.y0[i], dz = d.z[i] - d.z0[i];
    const double room = half_skin - std::max(d.r[i] - d.r0[i], 0.0);
    if (room < 0.0 || dy * dy + dz * dz > room * room) return true;
  }
  return false;
}

TEST(NeighbourSkin, OneDiskPastTheLimitAtEveryPositionAndLength) {
  const double skin = 0.004, half = 0.5 * skin, limit2 = 0.25 * skin * skin;
  for (std::size_t n = 1; n <= 40; ++n) {
    for (std::size_t at = 0; at < n; ++at) {
      Disks d(n);
      EXPECT_FALSE(d.moved(limit2));
      EXPECT_FALSE(d.moved_or_grown(half));
      d.y[at] = 0.6 * skin;  // past half the skin
      EXPECT_TRUE(d.moved(limit2)) << "n " << n << " disk " << at;
      EXPECT_TRUE(d.moved_or_grown(half)) << "n " << n << " disk " << at;
      d.y[at] = 0.3 * skin;  // inside on its own, out with a growth of 0.3 skin
      EXPECT_FALSE(d.moved(limit2));
      EXPECT_FALSE(d.moved_or_grown(half));
      d.r[at] = d.r0[at] + 0.3 * skin;
      EXPECT_TRUE(d.moved_or_grown(half)) << "n " << n << " disk " << at;
      d.y[at] = 0;  // a growth beyond half the skin alone
      d.r[at] = d.r0[at] + 0.6 * skin;
      EXPECT_TRUE(d.moved_or_grown(half)) << "n " << n << " disk " << at;
      d.r[at] = d.r0[at] - 0.9 * skin;  // shrinking gives no room
      d.y[at] = 0.45 * skin;
      EXPECT_FALSE(d.moved_or_grown(half)) << "n " << n << " disk " << at;
    }
  }
}

TEST(NeighbourSkin, RandomBedsAgreeWithTheTestADiskAtATime) {
  std::mt19937 rng(11);
  const double skin = 0.004, half = 0.5 * skin, limit2 = 0.25 * skin * skin;
  std::uniform_real_distribution<double> step(-0.72 * half, 0.72 * half);
  std::uniform_real_distribution<double> growth(-0.3 * half, 0.3 * half);
  int moved = 0, grown = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Disks d(1 + static_cast<std::size_t>(trial % 300));
    for (std::size_t i = 0; i < d.y.size(); ++i) {
      d.y0[i] = 0.02 * static_cast<double>(i);
      d.y[i] = d.y0[i] + step(rng);
      d.z[i] = d.z0[i] + step(rng);
      d.r[i] = d.r0[i] + growth(rng);
    }
    const bool m = d.moved(limit2), g = d.moved_or_grown(half);
    EXPECT_EQ(m, expected_moved(d, limit2)) << "trial " << trial;
    EXPECT_EQ(g, expected_moved_or_grown(d, half)) << "trial " << trial;
    moved += m;
    grown += g;
  }
  // Both answers occur (the draws straddle the limits).
  EXPECT_GT(moved, 100);
  EXPECT_LT(moved, 1900);
  EXPECT_GT(grown, moved);
}

TEST(NeighbourSkin, EmptyBedAndNonFiniteDisplacement) {
  Disks empty(0);
  EXPECT_FALSE(empty.moved(1.0));
  EXPECT_FALSE(empty.moved_or_grown(1.0));
  // A NaN displacement is no evidence of motion here: the DEM's own finite-state check reports
  // it. The vector passes answer as the test a disk at a time does.
  Disks d(9);
  d.y[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(d.moved(1e-6), expected_moved(d, 1e-6));
  EXPECT_EQ(d.moved_or_grown(1e-3), expected_moved_or_grown(d, 1e-3));
  d.y[5] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(d.moved(1e-6));
  EXPECT_TRUE(d.moved_or_grown(1e-3));
}

}  // namespace
}  // namespace holdwatch::dem
