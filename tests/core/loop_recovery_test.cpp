// The loop rungs of a layer's recovery (core/loop_recovery.hpp) on two sampled spheres side
// by side: a contour that follows both spheres' loops is replaced by the two, each on the
// MLS zero set and turned as marching turns it; the rung declines where its count would
// not be ζ, where no contour follows two loops, and on a loop too short to bridge unless
// the caller allows it.
#include "core/loop_recovery.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/signed_area.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kSecond(25.0, 0.0, 0.0);  // the second sphere's centre (radius 10 both)

// Two spheres of radius 10, 25 mm apart centre to centre, 5000 samples each (h 0.84 mm).
struct TwoSpheres {
  TwoSpheres() : one(test::sampled_surface(ShapeKind::Sphere, 5000)) {
    cloud = one.cloud;
    for (std::size_t i = 0; i < one.cloud.size(); ++i) {
      cloud.points.push_back(one.cloud.points[i] + kSecond);
      cloud.normals.push_back(one.cloud.normals[i]);
    }
    index = std::make_unique<UniformGridIndex>(cloud.points, 3.0 * one.h);
    surface = std::make_unique<MlsSurface>(cloud, *index, one.h);
  }
  test::SampledSurface one;
  PointCloud cloud;
  std::unique_ptr<UniformGridIndex> index;
  std::unique_ptr<MlsSurface> surface;
};

// A circle in the plane z = 0, `n` points, turning clockwise seen from +z if `clockwise`
// (a loop's turn is the grid's), as a loop of the combinatorial surface.
LevelLoop circle_loop(const Eigen::Vector3d& centre, double radius, std::size_t n, bool clockwise) {
  LevelLoop l;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = (clockwise ? -2.0 : 2.0) * kPi * static_cast<double>(i) / static_cast<double>(n);
    l.points.push_back(centre + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  l.length = 2.0 * kPi * radius;
  return l;
}

// One contour around both loops: the first circle, then the second, as a march that
// leapt across the gap between them would give.
Contour joined(const LevelLoop& a, const LevelLoop& b) {
  Contour c;
  c.status = ContourStatus::Closed;
  c.points = a.points;
  c.points.insert(c.points.end(), b.points.begin(), b.points.end());
  return c;
}

Contour as_contour(const LevelLoop& l) {
  Contour c;
  c.status = ContourStatus::Closed;
  c.points = l.points;
  return c;
}

double area_seen_from_z(const Contour& c) {
  std::vector<Eigen::Vector2d> q;
  for (const Eigen::Vector3d& p : c.points) q.emplace_back(p.x(), p.y());
  return signed_area(q);
}

}  // namespace

TEST_CASE("a contour following two loops is replaced by the two, on the zero set and counter-clockwise",
          "[loop_recovery]") {
  const TwoSpheres s;
  const SlicePlane plane(HeightFunction{}, 0.0);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d::Zero(), 10.0, 200, true),
                                     circle_loop(kSecond, 10.0, 200, false)};
  std::vector<Contour> contours{joined(loops[0], loops[1])};
  const SplitCount n = split_merged_contours(*s.surface, plane, loops, 2, contours, false);
  CHECK(n.split == 1);
  CHECK(n.loops_taken == 2);
  CHECK(n.as_loop == 0);
  REQUIRE(contours.size() == 2);
  for (const Contour& c : contours) {
    REQUIRE(c.points.size() > 100);
    CHECK(c.status == ContourStatus::Closed);
    // Outer boundaries run counter-clockwise seen from +z, as marching turns them, whatever
    // the loop's turn.
    CHECK(area_seen_from_z(c) > 0);
    const Eigen::Vector3d centre = c.points.front().x() < 12.5 ? Eigen::Vector3d::Zero() : kSecond;
    double worst = 0.0;
    for (const Eigen::Vector3d& p : c.points) {
      CHECK(std::abs(p.z()) < 1e-12);
      worst = std::max(worst, std::abs((p - centre).norm() - 10.0));
    }
    // On the zero set: the MLS shrinkage on a sphere is about h²/2r (0.035 mm here).
    CHECK(worst < 0.1);
  }
}

TEST_CASE("splitting declines where its count is not zeta or no contour follows two loops", "[loop_recovery]") {
  const TwoSpheres s;
  const SlicePlane plane(HeightFunction{}, 0.0);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d::Zero(), 10.0, 200, false),
                                     circle_loop(kSecond, 10.0, 200, false)};
  std::vector<Contour> contours{joined(loops[0], loops[1])};
  CHECK(split_merged_contours(*s.surface, plane, loops, 3, contours, true).split == 0);
  CHECK(contours.size() == 1);
  CHECK(contours.front().points.size() == 400);
  std::vector<Contour> own{as_contour(loops[0])};
  CHECK(split_merged_contours(*s.surface, plane, loops, 2, own, true).split == 0);
  CHECK(own.size() == 1);
}

TEST_CASE("a loop too short to bridge is taken as itself only where the caller allows it", "[loop_recovery]") {
  const TwoSpheres s;
  // A plane 9.95 mm up: the first sphere's circle there is 2 mm across, shorter than 8 h.
  const double z = 9.95;
  const SlicePlane plane(HeightFunction{}, z);
  const double r = std::sqrt(100.0 - z * z);
  REQUIRE(2.0 * kPi * r < 8.0 * s.one.h);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d(0, 0, z), r, 24, true),
                                     circle_loop(kSecond + Eigen::Vector3d(0, 0, z), r, 24, true)};
  std::vector<Contour> contours{joined(loops[0], loops[1])};
  CHECK(split_merged_contours(*s.surface, plane, loops, 2, contours, false).split == 0);
  CHECK(contours.size() == 1);
  const SplitCount n = split_merged_contours(*s.surface, plane, loops, 2, contours, true);
  CHECK(n.split == 1);
  CHECK(n.as_loop == 2);
  REQUIRE(contours.size() == 2);
  for (const Contour& c : contours) CHECK(area_seen_from_z(c) > 0);
}

TEST_CASE("a loop no contour passes near is bridged onto the zero set", "[loop_recovery]") {
  const TwoSpheres s;
  const SlicePlane plane(HeightFunction{}, 0.0);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d::Zero(), 10.3, 200, false),
                                     circle_loop(kSecond, 10.0, 200, true)};
  std::vector<Contour> contours{as_contour(loops[0])};
  const BridgeCount n = bridge_unfollowed_loops(*s.surface, plane, loops, contours, false);
  CHECK(n.bridged == 1);
  CHECK(n.as_loop == 0);
  REQUIRE(contours.size() == 2);
  CHECK(area_seen_from_z(contours[1]) > 0);
  for (const Eigen::Vector3d& p : contours[1].points) CHECK(std::abs((p - kSecond).norm() - 10.0) < 0.1);
}

TEST_CASE("a loop too short to bridge that no contour passes near is taken only where the caller allows it",
          "[loop_recovery]") {
  const TwoSpheres s;
  const double z = 9.95;  // the circles there are 2 mm across, shorter than 8 h
  const SlicePlane plane(HeightFunction{}, z);
  const double r = std::sqrt(100.0 - z * z);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d(0, 0, z), r, 24, true),
                                     circle_loop(kSecond + Eigen::Vector3d(0, 0, z), r, 24, true)};
  std::vector<Contour> contours{as_contour(loops[0])};
  CHECK(bridge_unfollowed_loops(*s.surface, plane, loops, contours, false).bridged == 0);
  CHECK(contours.size() == 1);
  const BridgeCount n = bridge_unfollowed_loops(*s.surface, plane, loops, contours, true);
  CHECK(n.bridged == 1);
  CHECK(n.as_loop == 1);
  REQUIRE(contours.size() == 2);
  CHECK(area_seen_from_z(contours[1]) > 0);
  CHECK(contours[1].points.front().x() > 12.5);
}

TEST_CASE("splitting declines where the loops one contour follows run alongside each other", "[loop_recovery]") {
  // A loop 0.3 mm outside the sphere's circle (well within h = 0.84 mm) is a pocket's
  // beside the wall's own, not a second piece: one contour following both is not split.
  const TwoSpheres s;
  const SlicePlane plane(HeightFunction{}, 0.0);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d::Zero(), 10.0, 200, false),
                                     circle_loop(Eigen::Vector3d::Zero(), 10.3, 200, false)};
  std::vector<Contour> contours{as_contour(circle_loop(Eigen::Vector3d::Zero(), 10.15, 200, false))};
  CHECK(split_merged_contours(*s.surface, plane, loops, 2, contours, true).split == 0);
  CHECK(contours.size() == 1);
}

TEST_CASE("a contour following a torus's outer and inner circles is split into an outline and a hole",
          "[loop_recovery]") {
  // The flat torus (R 10, r 4) at z = 0: its outline (radius 14) runs counter-clockwise seen
  // from +z and its hole (radius 6) clockwise, as marching turns them, whatever the loops'
  // turns.
  const test::SampledSurface t = test::sampled_surface(ShapeKind::TorusFlat, 5000);
  const SlicePlane plane(HeightFunction{}, 0.0);
  const std::vector<LevelLoop> loops{circle_loop(Eigen::Vector3d::Zero(), 14.0, 200, true),
                                     circle_loop(Eigen::Vector3d::Zero(), 6.0, 120, false)};
  std::vector<Contour> contours{joined(loops[0], loops[1])};
  const SplitCount n = split_merged_contours(*t.surface, plane, loops, 2, contours, false);
  CHECK(n.split == 1);
  REQUIRE(contours.size() == 2);
  for (const Contour& c : contours) {
    const bool outer = c.points.front().norm() > 10.0;
    CAPTURE(outer);
    CHECK((area_seen_from_z(c) > 0) == outer);
    for (const Eigen::Vector3d& p : c.points) CHECK(std::abs(p.norm() - (outer ? 14.0 : 6.0)) < 0.15);
  }
}
