#include "core/sample_coverage.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

Contour circle(const Eigen::Vector3d& centre, double radius, int count = 400) {
  Contour c;
  c.status = ContourStatus::Closed;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / count;
    c.points.push_back(centre + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  return c;
}

// The box with a hole's outline (30 x 24 mm) at height z, 200 points a side.
Contour box_outline(double z) {
  Contour c;
  c.status = ContourStatus::Closed;
  const Eigen::Vector2d corner[5] = {{-15, -12}, {15, -12}, {15, 12}, {-15, 12}, {-15, -12}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector2d p = corner[side] + (k / 200.0) * (corner[side + 1] - corner[side]);
      c.points.emplace_back(p.x(), p.y(), z);
    }
  return c;
}

}  // namespace

TEST_CASE("the sphere's equator covers the samples at its height and has samples beside it", "[coverage]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10
  const HeightFunction f;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  const std::vector<Contour> equator{circle(Eigen::Vector3d::Zero(), 10.0)};
  CHECK(uncovered_samples(s.cloud, f, 0.0, s.h, equator, where) == 0);
  CHECK(unsupported_contours(s.cloud, f, 0.0, s.h, equator, where) == 0);
}

TEST_CASE("a lost contour leaves its samples uncovered", "[coverage]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const HeightFunction f;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  const std::size_t lost = uncovered_samples(s.cloud, f, 0.0, s.h, {}, where);
  CHECK(lost >= kMinUncovered);
  CHECK(std::abs(where.z()) < kCoverSlab * s.h);
  CHECK(std::abs(where.norm() - 10.0) < 1e-6);
}

TEST_CASE("a contour with no sample at its height is unsupported: off the part, or past a face", "[coverage]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const HeightFunction f;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  // Beside the part, farther than the kernel's reach from it.
  const std::vector<Contour> beside{circle(Eigen::Vector3d::Zero(), 10.0),
                                    circle(Eigen::Vector3d(10.0 + 4.0 * s.h + 2.0, 0.0, 0.0), 2.0)};
  CHECK(unsupported_contours(s.cloud, f, 0.0, s.h, beside, where) == 1);
  CHECK(where.x() > 10.0 + 4.0 * s.h);
  // Just over the north pole, where a bulge of the surface would be: no sample at all
  // lies within the slab there.
  const double z = 10.0 + 0.3 * s.h;
  const std::vector<Contour> over{circle(Eigen::Vector3d(0.0, 0.0, z), 1.0)};
  CHECK(unsupported_contours(s.cloud, f, z, s.h, over, where) == 1);
  // Just under it the cap's samples, nearly parallel to the plane, support the small
  // circle there, whatever their slope (uncovered_samples leaves such samples out).
  const double z_cap = 10.0 - 0.1 * s.h;
  const std::vector<Contour> cap{circle(Eigen::Vector3d(0.0, 0.0, z_cap), std::sqrt(100.0 - z_cap * z_cap))};
  CHECK(unsupported_contours(s.cloud, f, z_cap, s.h, cap, where) == 0);
  // A contour is supported where half its probes have samples beside it, not fewer.
  Contour half = circle(Eigen::Vector3d::Zero(), 10.0);
  const Contour away = circle(Eigen::Vector3d(40.0, 0.0, 0.0), 2.0);
  half.points.insert(half.points.end(), away.points.begin(), away.points.end());
  CHECK(unsupported_contours(s.cloud, f, 0.0, s.h, {half}, where) == 0);
  Contour less = circle(Eigen::Vector3d::Zero(), 10.0);
  const Contour farther = circle(Eigen::Vector3d(40.0, 0.0, 0.0), 2.0, 700);  // 6 of the 16 probes on the equator
  less.points.insert(less.points.end(), farther.points.begin(), farther.points.end());
  CHECK(unsupported_contours(s.cloud, f, 0.0, s.h, {less}, where) == 1);
}

TEST_CASE("a hole the contours close buries its wall's samples and the hole's own contour uncovers them", "[coverage]") {
  // The box with a hole (30 x 24 x 12 mm, a vertical hole of radius 6 through its middle),
  // sliced at mid-height: its wall's samples lie 6 mm (many h) inside the outline, nearer
  // it than the kernel's reach of 3 h only where the outline is near.
  const auto s = test::sampled_surface(ShapeKind::BoxWithHole, 20000);
  const HeightFunction f;
  Contour outline;
  outline.status = ContourStatus::Closed;
  const double hx = 15.0, hy = 12.0;
  const int per_side = 200;
  for (const auto& [a, b] : {std::pair{Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy)},
                             std::pair{Eigen::Vector2d(hx, -hy), Eigen::Vector2d(hx, hy)},
                             std::pair{Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)},
                             std::pair{Eigen::Vector2d(-hx, hy), Eigen::Vector2d(-hx, -hy)}})
    for (int k = 0; k < per_side; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / per_side);
      outline.points.emplace_back(p.x(), p.y(), 0.0);
    }
  const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, 0.0, s.h);
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  const std::size_t buried = buried_samples(s.cloud, slab, f, 0.0, s.h, {outline}, where);
  CHECK(buried >= kMinUncovered);
  CHECK(where.head<2>().norm() == Approx(6.0).margin(1e-6));  // a sample of the hole's wall
  // With the hole's own contour nothing is buried, and nothing is left out.
  const std::vector<Contour> both{outline, circle(Eigen::Vector3d::Zero(), 6.0)};
  CHECK(buried_samples(s.cloud, slab, f, 0.0, s.h, both, where) == 0);
  CHECK(uncovered_samples(s.cloud, slab, f, 0.0, s.h, both, where) == 0);
  // Outside the outline (the box's own walls, when the outline is drawn smaller than the
  // part) a sample is left out, not buried.
  Contour inner = outline;
  for (Eigen::Vector3d& p : inner.points) p.head<2>() *= 0.5;
  CHECK(buried_samples(s.cloud, slab, f, 0.0, s.h, {inner, circle(Eigen::Vector3d::Zero(), 6.0)}, where) == 0);
}

TEST_CASE("samples straddle a plane through the part, not one past its top or bottom", "[coverage]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10
  const HeightFunction f;
  CHECK(samples_straddle(s.cloud, slab_samples(s.cloud, f, 0.0, s.h), f, 0.0));
  // 0.8 mm under the top the cap is 50 mm² (about 800 samples), many within the slab above.
  CHECK(samples_straddle(s.cloud, slab_samples(s.cloud, f, 9.2, s.h), f, 9.2));
  // Past the top and the bottom by 0.1 h the slab holds samples on one side only.
  for (const double z : {10.0 + 0.1 * s.h, -10.0 - 0.1 * s.h}) {
    CAPTURE(z);
    const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, z, s.h);
    CHECK(slab.size() >= kMinUncovered);
    CHECK_FALSE(samples_straddle(s.cloud, slab, f, z));
  }
}

TEST_CASE("a wall ending at a face between its samples and the plane leaves nothing uncovered", "[coverage]") {
  // The box with a hole (z from -6 to 6 mm), 0.1 h over its top face: the slab holds the
  // top of its walls and of the hole's wall, steep samples under the plane, and no
  // contour is there to cover them. The walls end at the top face under the plane, so they
  // stand for nothing the plane should cut.
  const auto s = test::sampled_surface(ShapeKind::BoxWithHole, 20000);
  const HeightFunction f;
  const double z = 6.0 + 0.1 * s.h;
  const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, z, s.h);
  std::size_t steep = 0;
  for (const std::uint32_t i : slab) steep += std::abs(s.cloud.normals[i].z()) < kFaceParallel;
  CHECK(steep >= 10 * kMinUncovered);
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  CHECK(uncovered_samples(s.cloud, slab, f, z, s.h, {}, where) == 0);
  CHECK(uncovered_sample_indices(s.cloud, slab, f, z, s.h, {}).empty());
  // 0.1 h under the top face the walls cross the plane, the face in the slab above it: with
  // no contour the walls' samples are left out (the face is beyond the plane, not between).
  const double under = 6.0 - 0.1 * s.h;
  const std::vector<std::uint32_t> near_top = slab_samples(s.cloud, f, under, s.h);
  CHECK(uncovered_samples(s.cloud, near_top, f, under, s.h, {}, where) >= 10 * kMinUncovered);
  // At mid-height no face is near: all of the walls' samples are left out.
  const std::vector<std::uint32_t> mid = slab_samples(s.cloud, f, 0.0, s.h);
  CHECK(uncovered_samples(s.cloud, mid, f, 0.0, s.h, {}, where) >= 10 * kMinUncovered);
}

TEST_CASE("samples agree with contours only with no sample left out, buried or missing", "[coverage]") {
  auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10
  const HeightFunction f;
  const std::vector<Contour> equator{circle(Eigen::Vector3d::Zero(), 10.0)};
  CHECK(samples_agree(s.cloud, slab_samples(s.cloud, f, 0.0, s.h), f, 0.0, s.h, equator));
  // No contour where the sphere is cut; a contour beside the part, with none of its samples.
  CHECK_FALSE(samples_agree(s.cloud, slab_samples(s.cloud, f, 0.0, s.h), f, 0.0, s.h, {}));
  const std::vector<Contour> beside{equator.front(), circle(Eigen::Vector3d(10.0 + 4.0 * s.h + 2.0, 0.0, 0.0), 2.0)};
  CHECK_FALSE(samples_agree(s.cloud, slab_samples(s.cloud, f, 0.0, s.h), f, 0.0, s.h, beside));
  // Past the top nothing is cut and no contour is needed.
  const double over = 10.0 + 0.5 * s.h;
  CHECK(samples_agree(s.cloud, slab_samples(s.cloud, f, over, s.h), f, over, s.h, {}));
  // One steep sample far from the equator: fewer than kMinUncovered, which the Uncovered
  // test lets through, and enough to keep the samples from agreeing.
  s.cloud.points.push_back(Eigen::Vector3d(30.0, 0.0, 0.0));
  s.cloud.normals.push_back(Eigen::Vector3d(1.0, 0.0, 0.0));
  const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, 0.0, s.h);
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  CHECK(uncovered_samples(s.cloud, slab, f, 0.0, s.h, equator, where) == 1);
  CHECK(where.x() == 30.0);
  CHECK_FALSE(samples_agree(s.cloud, slab, f, 0.0, s.h, equator));
}

TEST_CASE("samples of a hole the contours close keep them from agreeing", "[coverage]") {
  // The box with a hole (30 x 24 x 12 mm, a hole of radius 6 through it), at mid-height.
  const auto s = test::sampled_surface(ShapeKind::BoxWithHole, 20000);
  const HeightFunction f;
  const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, 0.0, s.h);
  CHECK_FALSE(samples_agree(s.cloud, slab, f, 0.0, s.h, {box_outline(0.0)}));
  Contour hole = circle(Eigen::Vector3d::Zero(), 6.0);
  std::reverse(hole.points.begin(), hole.points.end());  // clockwise round a hole
  CHECK(samples_agree(s.cloud, slab, f, 0.0, s.h, {box_outline(0.0), hole}));
}

TEST_CASE("samples of a face by the plane lie on its side of the contours", "[coverage]") {
  // The box with a hole's top face (z = 6) faces up: 0.1 h under it the plane cuts
  // material under its samples, 0.1 h over it air.
  const auto s = test::sampled_surface(ShapeKind::BoxWithHole, 20000);
  const HeightFunction f;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  const double under = 6.0 - 0.1 * s.h, over = 6.0 + 0.1 * s.h;
  const std::vector<std::uint32_t> below = slab_samples(s.cloud, f, under, s.h);
  Contour hole = circle(Eigen::Vector3d(0.0, 0.0, under), 6.0);
  std::reverse(hole.points.begin(), hole.points.end());
  const std::vector<Contour> cut{box_outline(under), hole};
  CHECK(wrong_side_samples(s.cloud, below, f, under, s.h, cut, where) == 0);
  CHECK(wrong_side_samples(s.cloud, below, f, under, s.h, {}, where) > 0);  // the part's top lost
  CHECK(where.z() == Approx(6.0));
  const std::vector<std::uint32_t> above = slab_samples(s.cloud, f, over, s.h);
  CHECK(wrong_side_samples(s.cloud, above, f, over, s.h, {}, where) == 0);
  // An outline over the face, as where the surface would bulge past it: the face's samples
  // farther than kBuriedRadius h inside it are on the wrong side.
  CHECK(wrong_side_samples(s.cloud, above, f, over, s.h, {box_outline(over)}, where) > 0);
  CHECK(where.z() == Approx(6.0));
  CHECK_FALSE(samples_agree(s.cloud, above, f, over, s.h, {box_outline(over)}));
}

TEST_CASE("samples facing against the contour nearest them: a thin ring merged into one contour", "[coverage]") {
  // A ring 1 mm wide (0.5 h), walls of radius 10 and 11 sampled every 0.2 mm around and
  // 0.1 mm up, normals outward from the material: towards the axis inside, away outside.
  const double h = 2.0;
  PointCloud ring;
  for (int k = -5; k <= 5; ++k)
    for (const double r : {10.0, 11.0})
      for (int a = 0; a < static_cast<int>(2.0 * 3.14159265358979323846 * r / 0.2); ++a) {
        const double t = a * 0.2 / r;
        const Eigen::Vector3d radial(std::cos(t), std::sin(t), 0.0);
        ring.points.push_back(r * radial + Eigen::Vector3d(0.0, 0.0, 0.1 * k));
        ring.normals.push_back(r < 10.5 ? Eigen::Vector3d(-radial) : radial);
      }
  const HeightFunction f;
  const std::vector<std::uint32_t> slab = slab_samples(ring, f, 0.0, h);
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  // Its two contours, the hole's clockwise: every sample faces with the contour beside it.
  Contour hole = circle(Eigen::Vector3d::Zero(), 10.0);
  std::reverse(hole.points.begin(), hole.points.end());
  const std::vector<Contour> both{circle(Eigen::Vector3d::Zero(), 11.0), hole};
  CHECK(misfacing_samples(ring, slab, f, 0.0, h, both, where) == 0);
  CHECK(samples_agree(ring, slab, f, 0.0, h, both));
  // One contour between the walls: every sample lies within 0.25 h of it, and the inner
  // wall's face against it.
  const std::vector<Contour> merged{circle(Eigen::Vector3d::Zero(), 10.5)};
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  CHECK(uncovered_samples(ring, slab, f, 0.0, h, merged, left) == 0);
  CHECK(buried_samples(ring, slab, f, 0.0, h, merged, left) == 0);
  CHECK(misfacing_samples(ring, slab, f, 0.0, h, merged, where) > 0);
  CHECK(where.head<2>().norm() == Approx(10.0));
  CHECK_FALSE(samples_agree(ring, slab, f, 0.0, h, merged));
}

TEST_CASE("samples facing against a contour run the wrong way round", "[coverage]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10
  const HeightFunction f;
  const std::vector<std::uint32_t> slab = slab_samples(s.cloud, f, 0.0, s.h);
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  Contour equator = circle(Eigen::Vector3d::Zero(), 10.0);
  CHECK(misfacing_samples(s.cloud, slab, f, 0.0, s.h, {equator}, where) == 0);
  std::reverse(equator.points.begin(), equator.points.end());  // clockwise: a hole
  CHECK(misfacing_samples(s.cloud, slab, f, 0.0, s.h, {equator}, where) == slab.size());
}
