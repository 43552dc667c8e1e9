// The samples' winding number (core/winding_number.hpp): inside and outside of a sampled
// sphere, the tree against the plain sum, and a knife edge, where the MLS function's own
// sign is lost, with the combinatorial surface built on it.
#include "core/winding_number.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/combinatorial_topology.hpp"
#include "core/random.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;
using namespace mlslice::test;

namespace {

// The plain sum the tree approximates, with the same mollifier (the header's formula).
double brute_force(const PointCloud& c, const std::vector<double>& areas, const Eigen::Vector3d& x) {
  double w = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3d d = c.points[i] - x;
    const double r2 = d.squaredNorm() + kWindingMollifier * areas[i];
    w += areas[i] * d.dot(c.normals[i]) / (4.0 * M_PI * r2 * std::sqrt(r2));
  }
  return w;
}

// Turned by 0.3 rad about x, so that no face is parallel to a grid plane.
Eigen::Vector3d turned(const Eigen::Vector3d& v) {
  const double s = std::sin(0.3), c = std::cos(0.3);
  return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
}

// The prism over the triangle (0, 0), (l, 0), (l, l tan a) in xy, from z = 0 to w: its
// edge along z at the origin has the angle a. Outward triangles, counter-clockwise seen
// from outside.
std::vector<std::array<Eigen::Vector3d, 3>> wedge_triangles(double l, double a, double w) {
  const Eigen::Vector3d p(0, 0, 0), q(l, 0, 0), r(l, l * std::tan(a), 0), up(0, 0, w);
  return {{p, r, q},      {p + up, q + up, r + up}, {p, q, q + up}, {p, q + up, p + up},
          {q, r, r + up}, {q, r + up, q + up},      {r, p, p + up}, {r, p + up, r + up}};
}

double wedge_area(double l, double a, double w) {
  double area = 0.0;
  for (const auto& t : wedge_triangles(l, a, w)) area += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  return area;
}

// n samples uniform by area with the faces' normals, turned.
PointCloud sampled_wedge(double l, double a, double w, std::size_t n, std::uint64_t seed) {
  const auto tris = wedge_triangles(l, a, w);
  std::vector<double> cumulative;
  double total = 0.0;
  for (const auto& t : tris) cumulative.push_back(total += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm());
  Random rng(seed);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform(0.0, total);
    const auto& t =
        tris[static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin())];
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    c.points.push_back(turned(t[0] + r1 * (1 - r2) * (t[1] - t[0]) + r1 * r2 * (t[2] - t[0])));
    c.normals.push_back(turned((t[1] - t[0]).cross(t[2] - t[0]).normalized()));
  }
  return c;
}

}  // namespace

TEST_CASE("winding number: a sampled sphere is 1 inside, 0 outside, and each side next to its samples", "[winding]") {
  const SampledSurface s = sampled_surface(ShapeKind::Sphere, 20000);
  const std::vector<double> areas = sample_areas(s.cloud, *s.index, s.h, 2);
  double area = 0.0;
  for (double a : areas) area += a;
  CHECK(area == Approx(4.0 * M_PI * 100.0).epsilon(0.1));  // the sphere's 1257 mm², within 10 %
  const WindingNumber w(s.cloud, areas);
  // The areas, from about 9 samples within h each, run about 5 % high (π r² over a count),
  // and w inside with them: 1.046 measured.
  CHECK(w.at(Eigen::Vector3d::Zero()) == Approx(1.0).margin(0.06));
  CHECK(w.at(Eigen::Vector3d(30, 5, -2)) == Approx(0.0).margin(0.02));
  // 0.1 h off the surface on either side, at 500 samples (seeded): the right side each time.
  Random rng(11);
  for (int k = 0; k < 500; ++k) {
    const auto i = static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(s.cloud.size())));
    CAPTURE(i);
    CHECK(w.at(s.cloud.points[i] + 0.1 * s.h * s.cloud.normals[i]) < 0.5);
    CHECK(w.at(s.cloud.points[i] - 0.1 * s.h * s.cloud.normals[i]) > 0.5);
  }
}

TEST_CASE("winding number: the tree is the plain sum within 0.03, near the surface and far", "[winding]") {
  const SampledSurface s = sampled_surface(ShapeKind::TorusStanding, 5000);
  const std::vector<double> areas = sample_areas(s.cloud, *s.index, s.h, 1);
  const WindingNumber w(s.cloud, areas);
  Random rng(5);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d x(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    worst = std::max(worst, std::abs(w.at(x) - brute_force(s.cloud, areas, x)));
  }
  // The expansion's error, (1/3)² of each far node's terms, summed: 0.019 at most here
  // (0.12 to first order only, on the wedge below, where it decides the inside).
  CHECK(worst < 0.03);
}

TEST_CASE("winding number: a 20 degree wedge, a knife edge, is one solid without handles", "[winding][combinatorial]") {
  // Debian's OpenSCAD example004 (a cube less a sphere) is all such edges: with the MLS
  // function's sign the corners past a knife edge, between both faces' tangent planes,
  // came out inside, and its combinatorial surface had genus 105 for 5 (morse-analysis.md).
  // Here the MLS rule's surface has genus 10 and 11 for the two seeds, measured.
  for (std::uint64_t seed : {3u, 4u}) {
    CAPTURE(seed);
    const PointCloud cloud = sampled_wedge(40.0, 20.0 * M_PI / 180.0, 20.0, 20000, seed);
    const double h = 2.0 * 0.84 * std::sqrt(wedge_area(40.0, 20.0 * M_PI / 180.0, 20.0) / 20000.0);
    const UniformGridIndex index(cloud.points, 3.0 * h);
    const MlsSurface surface(cloud, index, h);
    const WindingNumber w(cloud, sample_areas(cloud, index, h, 2));
    // Inside where the wedge is h thick (x = h / tan 20°), at mid-thickness; outside h/2 past its edge.
    const double x = h / std::tan(20.0 * M_PI / 180.0);
    CHECK(w.at(turned(Eigen::Vector3d(x, h / 2.0, 10.0))) > 0.5);
    CHECK(w.at(turned(Eigen::Vector3d(-h / 2.0, 0.0, 10.0))) < 0.5);
    CombinatorialOptions o;
    o.threads = 2;
    const auto a = analyse_combinatorial(surface, HeightFunction{}, o);
    CHECK(a->topology.boundary_edges == 0);
    CHECK(a->topology.counted == 1);
    CHECK(a->topology.genus == 0);
  }
}
