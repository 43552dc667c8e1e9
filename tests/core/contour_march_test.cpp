#include "core/contour_march.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "core/uniform_grid_index.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {
// Signed area seen from +z (positive: counter-clockwise).
double signed_area(const Contour& c) {
  double a = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& p = c.points[i];
    const auto& q = c.points[(i + 1) % c.points.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}
}  // namespace

TEST_CASE("a sphere slice closes, runs counter-clockwise and lies on the circle", "[march]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const SlicePlane plane{HeightFunction{}, 3.0};
  const Contour c = march_contour(*s.surface, plane, Eigen::Vector3d(9.5, 0, 3));
  REQUIRE(c.status == ContourStatus::Closed);
  const double radius = std::sqrt(100.0 - 9.0);
  CHECK(signed_area(c) == Approx(3.14159265 * radius * radius).epsilon(0.01));
  CHECK(c.length == Approx(2 * 3.14159265 * radius).epsilon(0.01));
  for (const auto& p : c.points) {
    REQUIRE(std::abs(p.z() - 3.0) < 1e-9);
    REQUIRE(std::abs(p.head<2>().norm() - radius) < s.h * s.h / 10.0 + 0.005);
  }
}

TEST_CASE("a flat torus slice: outer counter-clockwise, hole clockwise", "[march]") {
  const auto s = test::sampled_surface(ShapeKind::TorusFlat, 20000);
  const SlicePlane plane{HeightFunction{}, 1.0};
  const Contour outer = march_contour(*s.surface, plane, Eigen::Vector3d(13.8, 0, 1));
  const Contour inner = march_contour(*s.surface, plane, Eigen::Vector3d(6.2, 0, 1));
  REQUIRE(outer.status == ContourStatus::Closed);
  REQUIRE(inner.status == ContourStatus::Closed);
  const double w = std::sqrt(16.0 - 1.0);
  CHECK(signed_area(outer) == Approx(3.14159265 * (10 + w) * (10 + w)).epsilon(0.01));
  CHECK(signed_area(inner) == Approx(-3.14159265 * (10 - w) * (10 - w)).epsilon(0.02));
}

namespace {
// A prism over the convex polygon `corners` (counter-clockwise, mm), extruded over
// |z| <= 6 h, its side faces sampled at random at `density` samples per mm² with their
// normals (no caps: the plane z = 0 is 6 h from either end).
PointCloud sampled_prism(const std::vector<Eigen::Vector2d>& corners, double h, double density, std::uint64_t seed) {
  const double z = 6.0 * h;
  Random rng(seed);
  PointCloud c;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], e = corners[(k + 1) % corners.size()] - a;
    const Eigen::Vector3d n = Eigen::Vector3d(e.y(), -e.x(), 0).normalized();  // outward
    const auto count = static_cast<std::size_t>(density * e.norm() * 2 * z);
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector2d p = a + rng.uniform() * e;
      c.points.emplace_back(p.x(), p.y(), rng.uniform(-z, z));
      c.normals.push_back(n);
    }
  }
  return c;
}

double distance_to_sides(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& corners) {
  double best = INFINITY;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], ab = corners[(k + 1) % corners.size()] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}
}  // namespace

TEST_CASE("a contour lost at two acute tips is joined across both gaps", "[march][wedge]") {
  // The corpus LetterBlock's "M" pocket has wedges of material of 18-19 degrees between its
  // strokes. With its density (1.8 samples per mm², h = 3 x 0.64 mm) every march along the
  // pocket was lost at two wedges' tips, and the contour dropped on 41 of 100 layers. Here
  // a rhombus 60 mm long with 18-degree tips at both ends: a march from either long side
  // is lost at both tips.
  const double h = 1.9, half_length = 30.0, half_width = half_length * std::tan(9.0 * 3.14159265358979 / 180.0);
  const std::vector<Eigen::Vector2d> corners{{0, -half_length}, {half_width, 0}, {0, half_length}, {-half_width, 0}};
  const PointCloud c = sampled_prism(corners, h, 1.8, 5);
  const UniformGridIndex index(c.points, 3.0 * h);
  const MlsSurface surface(c, index, h);
  const SlicePlane plane{HeightFunction{}, 0.0};
  for (const Eigen::Vector3d& seed : {Eigen::Vector3d(-2.5, 10, 0), Eigen::Vector3d(2.5, -10, 0)})
    CHECK(march_contour(surface, plane, seed).status == ContourStatus::Open);
  int open = 0;
  MarchOptions join;
  join.join_gap_factor = kJoinGapFactor;
  const std::vector<Contour> found = march_from_seeds(
      surface, plane, {Eigen::Vector3d(-2.5, 10, 0), Eigen::Vector3d(2.5, -10, 0), Eigen::Vector3d(2.5, 10, 0)}, join,
      open);
  REQUIRE(found.size() == 1);
  CHECK(open == 0);
  const Contour& contour = found.front();
  CHECK(contour.gap > 0.0);
  CHECK(contour.gap < 2.0 * h);
  // Each tip is thinner than h over its last h / (2 tan 9°) = 6 mm, where the MLS surface
  // rounds it off and the gap's chord cuts it: 2 x 6 mm x 1.9 mm / 2 of the rhombus's
  // 285 mm² at most, 4 %; allow 8 %. Where the part is 1-3 h thick the far face pushes
  // each face's zero out by up to 0.2 h (docs/mls-surface.md, "Thin sheets"): 4 % more
  // area measured, allow 6 %.
  const double area = 2.0 * half_length * half_width;
  CHECK(signed_area(contour) > 0.92 * area);
  CHECK(signed_area(contour) < 1.06 * area);
  for (const Eigen::Vector3d& p : contour.points) REQUIRE(distance_to_sides(p.head<2>(), corners) < 0.5 * h);
}
