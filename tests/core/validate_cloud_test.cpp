#include "core/validate_cloud.hpp"

#include <catch2/catch.hpp>
#include <limits>

#include "core/analytic_shape.hpp"
#include "core/input_error.hpp"

using namespace mlslice;

namespace {
PointCloud sphere(std::size_t n) {
  Random rng(1);
  return sample_shape(*make_shape(ShapeKind::Sphere), n, 0.0, rng);
}
}  // namespace

TEST_CASE("a good cloud passes", "[validate]") { CHECK_NOTHROW(validate_cloud(sphere(100), "s.ply")); }

TEST_CASE("bad clouds are refused with the record named", "[validate]") {
  PointCloud c = sphere(100);
  c.points[16].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(validate_cloud(c, "s.ply"), "s.ply: point 17 of 100: y = nan, expected a finite number");
  c = sphere(100);
  c.points[0].z() = 1e300;
  CHECK_THROWS_WITH(validate_cloud(c, "s.ply"), "s.ply: point 1 of 100: z = 1e+300, expected |coordinate| <= 1e+09 mm");
  c = sphere(100);
  c.normals[41] = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(validate_cloud(c, "s.ply"),
                    "s.ply: point 42 of 100: normal has zero length, expected a unit vector (use --normals "
                    "estimate to recompute them)");
  CHECK_THROWS_WITH(validate_cloud(sphere(3), "s.ply"), "s.ply: 3 points, expected at least 16 for a surface");
}

TEST_CASE("degenerate shapes of clouds are refused", "[validate]") {
  PointCloud c;
  for (int i = 0; i < 50; ++i) c.points.emplace_back(1, 2, 3);
  CHECK_THROWS_WITH(validate_cloud(c, "d.xyz"), "d.xyz: all 50 points coincide, expected a surface");
  c.points.clear();
  for (int i = 0; i < 50; ++i) c.points.emplace_back(i, 2 * i, 3 * i);
  CHECK_THROWS_WITH(validate_cloud(c, "l.xyz"), "l.xyz: all points lie on a line, expected a closed surface");
  c.points.clear();
  for (int i = 0; i < 50; ++i) c.points.emplace_back(i % 7, i / 7, 5);
  CHECK_THROWS_WITH(validate_cloud(c, "p.xyz"), "p.xyz: all points lie on a plane, expected a closed surface");
}

TEST_CASE("normals far from unit length are refused as swapped columns", "[validate]") {
  mlslice::PointCloud c;
  mlslice::Random rng(5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    c.points.push_back(n);          // positions on a unit sphere ...
    c.normals.push_back(10.0 * n);  // ... and "normals" of length 10: the columns swapped
  }
  CHECK_THROWS_WITH(mlslice::validate_cloud(c, "s.xyz"),
                    "s.xyz: point 1 of 100: normal has length 10, expected a unit vector (columns in the order x y "
                    "z nx ny nz?)");
  for (auto& n : c.normals) n *= 0.12;  // length 1.2: accepted
  CHECK_NOTHROW(mlslice::validate_cloud(c, "s.xyz"));
}
