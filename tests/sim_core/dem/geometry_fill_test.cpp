// Hold polygons, wall features, seeded fills and layers.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sim_core/dem/cargo_model.hpp"
#include "sim_core/dem/hold_geometry.hpp"
#include "tests/support/dem_scenes.hpp"

namespace holdwatch::dem {
namespace {

TEST(HoldGeometry, RectangleHasFourSegmentsAndNoReflexVertex) {
  const HoldGeometry g = make_hold_geometry(rectangle_polygon(0.5, 0.5, 0.0, 0.0));
  EXPECT_EQ(g.features.size(), 4u);
  EXPECT_NEAR(g.area, 0.25, 1e-12);
  EXPECT_TRUE(g.contains({0.0, 0.25}));
  EXPECT_FALSE(g.contains({0.3, 0.25}));
}

TEST(HoldGeometry, ClockwiseInputIsReoriented) {
  std::vector<Vec2> cw = rectangle_polygon(1, 1, 0, 0);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(make_hold_geometry(cw).area, 1.0, 1e-12);
}

TEST(HoldGeometry, BulkCarrierSectionHasReflexCornersAtTheCoaming) {
  const BulkCarrierSectionDef d;
  const HoldGeometry g = make_hold_geometry(bulk_carrier_section_polygon(d));
  int points = 0;
  for (const WallFeature& f : g.features) {
    if (f.is_point) {
      ++points;
      EXPECT_NEAR(std::abs(f.a.y), d.hatch_half_width, 1e-9);
      EXPECT_NEAR(f.a.z, d.keel_z + d.depth, 1e-9);
    }
  }
  EXPECT_EQ(points, 2);
  EXPECT_TRUE(g.contains({0.0, d.keel_z + d.double_bottom + 0.1}));
  EXPECT_FALSE(g.contains({0.5 * d.breadth - 0.2, d.keel_z + d.double_bottom + 0.1}))
      << "inside the hopper tank";
}

TEST(HoldGeometry, BadPolygonsAreRefusedWithTheReason) {
  EXPECT_THROW(make_hold_geometry({{0, 0}, {1, 0}}), std::invalid_argument);
  try {
    make_hold_geometry({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cross"), std::string::npos);
  }
  EXPECT_THROW(make_hold_geometry({{0, 0}, {0, 0}, {1, 0}, {0, 1}}), std::invalid_argument);
}

TEST(Fill, ParticlesThatDoNotFitAreRefused) {
  CargoSceneDef s = testing::box_scene(5000, 0.005);
  try {
    CargoModel m(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("do not fit"), std::string::npos);
  }
}

TEST(Fill, FillsABulkCarrierHoldAndSettlesInsideIt) {
  CargoSceneDef s;
  BulkCarrierSectionDef d;
  s.hold_polygon = bulk_carrier_section_polygon(d);
  s.particles.count = 600;
  s.particles.radius_min = 0.25;
  s.particles.radius_max = 0.35;
  s.particles.density = 3500;
  s.fill.settle_time = 1.0;
  s.contact.effective_modulus = 5e6;
  CargoModel m(s);
  const CargoObservables o = m.observe();
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.particles_outside, 0);
  EXPECT_NEAR(o.centre_of_gravity.y, 0.0, 0.3);
  EXPECT_LT(o.centre_of_gravity.z, d.keel_z + 0.5 * d.depth);
}

TEST(Fill, PeakPileStandsHigherInTheMiddleThanAFlatOne) {
  CargoSceneDef s = testing::box_scene(500, 0.006);
  s.hold_polygon = rectangle_polygon(1.0, 0.5, 0.0, 0.0);
  s.fill.settle_time = 0;
  s.fill.repose_angle = 0.6;
  const CargoModel flat(s);
  s.fill.shape = FillShape::kPeak;
  const CargoModel peak(s);
  EXPECT_GT(peak.observe().centre_of_gravity.z, 1.5 * flat.observe().centre_of_gravity.z);
}

TEST(Fill, LayersAreCountedFromTheBottomByMass) {
  CargoSceneDef s = testing::box_scene(400, 0.008);
  s.fill.settle_time = 0;
  s.layers = {LayerDef{0.25, 0.49, std::nullopt, std::nullopt},
              LayerDef{0.75, 0.24, std::nullopt, std::nullopt}};
  const CargoModel m(s);
  const ParticleArrays& p = m.particles();
  int wet = 0;
  double wet_top = -1, dry_bottom = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.moisture[i] > 0.4) {
      ++wet;
      wet_top = std::max(wet_top, p.z[i]);
      EXPECT_LT(p.friction[i], 0.1);
    } else {
      dry_bottom = std::min(dry_bottom, p.z[i]);
      EXPECT_GT(p.friction[i], 0.8);
    }
  }
  EXPECT_EQ(wet, 100);
  EXPECT_LE(wet_top, dry_bottom + 2 * 0.008 * 1.02);
}

}  // namespace
}  // namespace holdwatch::dem
