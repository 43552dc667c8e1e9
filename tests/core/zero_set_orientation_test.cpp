#include "core/zero_set_orientation.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A loop of `count` points around the z axis in the plane z = 0, each at the radius where g
// changes sign between r0 and r1 along its ray (bisection to 1e-9 h).
std::vector<Eigen::Vector3d> zero_loop(const MlsSurface& surface, double r0, double r1, int count) {
  std::vector<Eigen::Vector3d> loop;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
    double lo = r0, hi = r1;
    const double g_lo = surface.evaluate(lo * dir, MlsOrder::Value).g;
    REQUIRE(g_lo * surface.evaluate(hi * dir, MlsOrder::Value).g < 0);
    while (hi - lo > 1e-9 * surface.h()) {
      const double mid = 0.5 * (lo + hi);
      (surface.evaluate(mid * dir, MlsOrder::Value).g * g_lo > 0 ? lo : hi) = mid;
    }
    loop.push_back(0.5 * (lo + hi) * dir);
  }
  return loop;
}

}  // namespace

TEST_CASE("the sphere's equator on the MLS surface is an energy minimum along n all round", "[orientation]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const double h = s.h;
  const std::vector<Eigen::Vector3d> equator = zero_loop(*s.surface, 10.0 - 0.5 * h, 10.0 + 0.5 * h, 200);
  CHECK(energy_minimum_fraction(*s.surface, equator) == 1.0);
  CHECK(is_surface_loop(*s.surface, equator));
}

TEST_CASE("outside the sphere g has no false zero sheet about h out", "[orientation]") {
  // The paper's g = Σ 2 θ_i d_i (1 − d_i²/h²) vanishes again near d = h; blended towards the
  // samples' signed distances where their spread along n is that large (mls_evaluate.hpp),
  // it stays positive from 0.3 h to 2 h out along every ray.
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const double h = s.h;
  for (int k = 0; k < 200; ++k) {
    const double a = 2.0 * kPi * k / 200;
    const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);
    for (double t = 0.3; t <= 2.0; t += 0.01) {
      const MlsSample e = s.surface->evaluate((10.0 + t * h) * dir, MlsOrder::Value);
      REQUIRE(e.status == MlsStatus::Ok);
      CHECK(e.g > 0);
    }
  }
}

TEST_CASE("the orientation test does not depend on which way the normals point", "[orientation]") {
  auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  PointCloud flipped = s.cloud;
  for (Eigen::Vector3d& n : flipped.normals) n = -n;
  const MlsSurface inward(flipped, *s.index, s.h);
  const std::vector<Eigen::Vector3d> equator = zero_loop(inward, 10.0 - 0.5 * s.h, 10.0 + 0.5 * s.h, 200);
  CHECK(energy_minimum_fraction(inward, equator) == 1.0);
}

TEST_CASE("a loop where the MLS does not evaluate is no surface loop", "[orientation]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  std::vector<Eigen::Vector3d> far;
  for (int k = 0; k < 40; ++k) far.emplace_back(100.0 + k, 0.0, 0.0);
  CHECK(energy_minimum_fraction(*s.surface, far) == 0.0);
  CHECK(energy_minimum_fraction(*s.surface, {}) == 0.0);
}

TEST_CASE("the sphere's combinatorial surface has no pocket area", "[orientation]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const auto c = analyse_combinatorial(*s.surface, HeightFunction{}, CombinatorialOptions{});
  REQUIRE(c);
  REQUIRE(c->topology.counted == 1);
  CHECK(pocket_area(*s.surface, *c).area == 0.0);
}

TEST_CASE("pocket area is the area of triangles whose vertices are all energy maxima", "[orientation]") {
  // The sphere's combinatorial mesh (r ≈ 10) asked of a surface whose samples lie 1.2 h
  // further out along their normals: the mesh is then 1.2 h inside that surface, where
  // g's profile 2d(1 − d²/h²) falls along n (beyond h/√3), so every vertex is an energy
  // maximum and the whole mesh is pocket.
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const auto c = analyse_combinatorial(*s.surface, HeightFunction{}, CombinatorialOptions{});
  REQUIRE(c);
  PointCloud shifted = s.cloud;
  for (std::size_t i = 0; i < shifted.size(); ++i) shifted.points[i] += 1.2 * s.h * shifted.normals[i];
  const UniformGridIndex index(shifted.points, 3.0 * s.h);
  const MlsSurface outer(shifted, index, s.h);
  const PocketArea p = pocket_area(outer, *c);
  double total = 0.0;
  for (const auto& t : c->surface.triangles)
    total += 0.5 * (c->surface.vertices[t[1]] - c->surface.vertices[t[0]])
                       .cross(c->surface.vertices[t[2]] - c->surface.vertices[t[0]])
                       .norm();
  CAPTURE(p.area, total);
  CHECK(p.area > 0.9 * total);
  CHECK(std::abs(p.at.norm() - 10.0) < 0.5 * s.h);
}
