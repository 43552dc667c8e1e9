#include "core/contour_march.hpp"

#include <catch2/catch.hpp>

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
