#include "io/point_cloud_normals.hpp"

#include <catch2/catch.hpp>

#include "core/analytic_shape.hpp"

using namespace mlslice;

namespace {
// Fraction of estimated normals within `degrees` of the exact outward normal.
double agreement(ShapeKind kind, std::size_t n, NormalFit fit, double degrees) {
  Random rng(12);
  PointCloud c = sample_shape(*make_shape(kind), n, 0.0, rng);
  const std::vector<Eigen::Vector3d> exact = c.normals;
  c.normals.clear();
  const NormalEstimate report = estimate_normals(c, 18, fit);
  CHECK(report.unoriented == 0);
  std::size_t good = 0;
  const double cosine = std::cos(degrees * 3.14159265358979 / 180);
  for (std::size_t i = 0; i < n; ++i) good += c.normals[i].dot(exact[i]) > cosine;
  return static_cast<double>(good) / static_cast<double>(n);
}
}  // namespace

TEST_CASE("estimated normals are oriented outward on closed shapes", "[normals]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusStanding, ShapeKind::DoubleTorus);
  CAPTURE(shape_name(kind));
  CHECK(agreement(kind, 8000, NormalFit::Jet, 10.0) > 0.99);
  CHECK(agreement(kind, 8000, NormalFit::Pca, 10.0) > 0.99);
}

TEST_CASE("two separate spheres are each oriented outward", "[normals]") {
  Random rng(5);
  const auto sphere = make_shape(ShapeKind::Sphere);
  PointCloud a = sample_shape(*sphere, 3000, 0.0, rng);
  PointCloud b = sample_shape(*sphere, 3000, 0.0, rng);
  PointCloud both;
  for (const auto& p : a.points) both.points.push_back(p);
  for (const auto& p : b.points) both.points.push_back(p + Eigen::Vector3d(40, 0, -5));
  const NormalEstimate report = estimate_normals(both, 18, NormalFit::Jet);
  CHECK(report.components == 2);
  CHECK(report.unoriented == 0);
  std::size_t outward = 0;
  for (std::size_t i = 0; i < both.size(); ++i) {
    const Eigen::Vector3d centre = i < 3000 ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(40, 0, -5);
    outward += both.normals[i].dot(both.points[i] - centre) > 0;
  }
  CHECK(outward == both.size());
}

TEST_CASE("average spacing of a uniform sample", "[normals]") {
  Random rng(1);
  const auto sphere = make_shape(ShapeKind::Sphere);
  const PointCloud c = sample_shape(*sphere, 20000, 0.0, rng);
  const double s = average_spacing(c, 6);
  // The constant the core/ fixtures use for h (tests/support/fixtures.hpp).
  CHECK(s == Approx(0.84 * std::sqrt(sphere->area() / 20000)).epsilon(0.03));
}
