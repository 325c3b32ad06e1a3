// A step allocates nothing on the heap: this binary counts every operator new while armed.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sim_core/dem/cargo_model.hpp"
#include "tests/support/dem_scenes.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace holdwatch::dem {
namespace {

TEST(NoAllocation, StepsWithRebuildsAllocateNothing) {
  CargoSceneDef s = testing::box_scene(500, 0.006);
  s.fill.settle_time = 0.2;
  s.motion.sway = {0.3, 0.5, 0.0, Waveform::kOneMinusCosine};
  s.motion.roll = {0.3, 1.0, 0.0, Waveform::kSine};
  CargoModel m(s);
  m.set_profiling(true);
  const long rebuilds = m.neighbour_rebuilds();
  g_allocations = 0;
  g_counting = true;
  m.advance(5000);
  const CargoObservables o = m.observe();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(m.neighbour_rebuilds(), rebuilds) << "the run must include list rebuilds";
  EXPECT_TRUE(o.finite);
}

}  // namespace
}  // namespace holdwatch::dem
