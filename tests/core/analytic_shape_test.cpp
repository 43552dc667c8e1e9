#include "core/analytic_shape.hpp"

#include <catch2/catch.hpp>

using namespace mlslice;

// A tube that touched itself would fail here: a sample would be nearer another strand
// than the tube radius, so its distance to the surface would not be 0.
TEST_CASE("samples lie on their shape with unit normals", "[shapes]") {
  const auto kind = GENERATE(from_range(all_shape_kinds()));
  CAPTURE(shape_name(kind));
  const auto shape = make_shape(kind);
  Random rng(17);
  const PointCloud c = sample_shape(*shape, 3000, 0.0, rng);
  const BoundingBox b = shape->bounds();
  for (std::size_t i = 0; i < c.size(); ++i) {
    REQUIRE(shape->distance(c.points[i]) < 1e-9);
    REQUIRE(std::abs(c.normals[i].norm() - 1) < 1e-12);
    // Outward: a small step along the normal leaves the surface by that step.
    CHECK(shape->distance(c.points[i] + 1e-3 * c.normals[i]) == Approx(1e-3).epsilon(1e-3));
    REQUIRE((c.points[i].array() >= b.min.array() - 1e-9).all());
    REQUIRE((c.points[i].array() <= b.max.array() + 1e-9).all());
  }
}

TEST_CASE("samples are uniform by area", "[shapes]") {
  // On the flat torus the fraction of points on the outer half (x² + y² > R²) is
  // (π R + 2 r) / (2 π R) by area; parameter-uniform sampling would give 1/2.
  const auto torus = make_shape(ShapeKind::TorusFlat);
  Random rng(2);
  const PointCloud c = sample_shape(*torus, 40000, 0.0, rng);
  std::size_t outer = 0;
  for (const auto& p : c.points) outer += p.head<2>().norm() > 10.0;
  const double expected = (3.14159265358979 * 10 + 8) / (2 * 3.14159265358979 * 10);
  CHECK(static_cast<double>(outer) / 40000.0 == Approx(expected).margin(0.01));
}

TEST_CASE("shape names round-trip and genus is as documented", "[shapes]") {
  for (ShapeKind k : all_shape_kinds()) CHECK(parse_shape_kind(shape_name(k)) == k);
  CHECK(!parse_shape_kind("teapot"));
  CHECK(make_shape(ShapeKind::DoubleTorus)->genus() == 2);
  CHECK(make_shape(ShapeKind::BoxWithHole)->genus() == 1);
  CHECK(make_shape(ShapeKind::Sphere)->genus() == 0);
}

TEST_CASE("the same seed gives the same sample", "[shapes]") {
  const auto s = make_shape(ShapeKind::TrefoilTube);
  Random a(99), b(99);
  const PointCloud ca = sample_shape(*s, 500, 0.1, a), cb = sample_shape(*s, 500, 0.1, b);
  CHECK(ca.points == cb.points);
}
