#include "sim_core/dem/hold_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdwatch::dem {
namespace {

double signed_area(const std::vector<Vec2>& poly) {
  double twice = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    twice += cross(p, q);
  }
  return 0.5 * twice;
}

// Proper intersection of segments p1p2 and q1q2 (touching at shared endpoints is allowed).
bool segments_cross(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  const double d1 = cross(p2 - p1, q1 - p1);
  const double d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1);
  const double d4 = cross(q2 - q1, p2 - q1);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

}  // namespace

bool HoldGeometry::contains(Vec2 p) const {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.z > p.z) != (b.z > p.z)) {
      const double y_cross = a.y + (p.z - a.z) * (b.y - a.y) / (b.z - a.z);
      if (p.y < y_cross) inside = !inside;
    }
  }
  return inside;
}

double HoldGeometry::distance_to_walls(Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, distance_to_segment(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return best;
}

HoldGeometry make_hold_geometry(std::vector<Vec2> polygon) {
  if (polygon.size() < 3) {
    throw std::invalid_argument("hold polygon needs at least 3 vertices, got " +
                                std::to_string(polygon.size()));
  }
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (!std::isfinite(polygon[i].y) || !std::isfinite(polygon[i].z)) {
      throw std::invalid_argument("hold polygon vertex " + std::to_string(i) + " is not finite");
    }
  }
  if (signed_area(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (norm(polygon[(i + 1) % n] - polygon[i]) < 1e-9) {
      throw std::invalid_argument("hold polygon edge " + std::to_string(i) + " has zero length");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (segments_cross(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        throw std::invalid_argument("hold polygon edges " + std::to_string(i) + " and " +
                                    std::to_string(j) + " cross (the polygon must be simple)");
      }
    }
  }
  const double area = signed_area(polygon);
  if (!(area > 0)) throw std::invalid_argument("hold polygon has zero area");

  HoldGeometry geometry;
  geometry.polygon = polygon;
  geometry.area = area;
  geometry.box_min = polygon[0];
  geometry.box_max = polygon[0];
  for (const Vec2& p : polygon) {
    geometry.box_min = {std::min(geometry.box_min.y, p.y), std::min(geometry.box_min.z, p.z)};
    geometry.box_max = {std::max(geometry.box_max.y, p.y), std::max(geometry.box_max.z, p.z)};
  }
  for (std::size_t i = 0; i < n; ++i) {
    WallFeature f;
    f.a = polygon[i];
    f.b = polygon[(i + 1) % n];
    f.length = norm(f.b - f.a);
    f.tangent = (1.0 / f.length) * (f.b - f.a);
    geometry.features.push_back(f);
  }
  // A counter-clockwise polygon turns right at a reflex vertex.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = polygon[i] - polygon[(i + n - 1) % n];
    const Vec2 out = polygon[(i + 1) % n] - polygon[i];
    if (cross(in, out) < -1e-12 * norm(in) * norm(out)) {
      WallFeature f;
      f.a = polygon[i];
      f.b = polygon[i];
      f.is_point = true;
      geometry.features.push_back(f);
    }
  }
  return geometry;
}

std::vector<Vec2> rectangle_polygon(double width, double height, double centre_y,
                                    double bottom_z) {
  const double h = 0.5 * width;
  return {{centre_y - h, bottom_z},
          {centre_y + h, bottom_z},
          {centre_y + h, bottom_z + height},
          {centre_y - h, bottom_z + height}};
}

std::vector<Vec2> bulk_carrier_section_polygon(const BulkCarrierSectionDef& d) {
  const double half_b = 0.5 * d.breadth;
  const double z0 = d.keel_z;
  const double inner_bottom = z0 + d.double_bottom;
  const double deck = z0 + d.depth;
  // Starboard (y < 0) side from the centreline floor, counter-clockwise around the cargo space.
  const std::vector<Vec2> starboard_up = {
      {-(half_b - d.hopper_width), inner_bottom},           // floor meets the hopper slope
      {-half_b, inner_bottom + d.hopper_height},             // hopper top at the side shell
      {-half_b, deck - d.topside_height},                    // side shell meets topside slope
      {-d.hatch_half_width, deck},                           // topside tank meets the coaming
      {-d.hatch_half_width, deck + d.coaming_height},        // coaming top, under hatch cover
  };
  std::vector<Vec2> poly;
  // Walk counter-clockwise: starboard floor corner, across the floor to port, up the port side,
  // across the hatch cover to starboard, down the starboard side.
  poly.push_back(starboard_up[0]);
  poly.push_back({-starboard_up[0].y, starboard_up[0].z});
  for (std::size_t i = 1; i < starboard_up.size(); ++i) {
    poly.push_back({-starboard_up[i].y, starboard_up[i].z});
  }
  for (std::size_t i = starboard_up.size() - 1; i >= 1; --i) poly.push_back(starboard_up[i]);
  return poly;
}

}  // namespace holdwatch::dem
