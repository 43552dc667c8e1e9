#include "core/mls_projection.hpp"

#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

// Projects `count` starts offset from true surface points by up to `max_offset` along
// the exact normal; returns the worst distance to the exact surface, relative to `size`.
double worst_projection(const test::SampledSurface& s, double max_offset, int count, double size) {
  Random rng(21);
  double worst = 0;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector3d p, n;
    s.shape->sample_one(rng, p, n);
    const Eigen::Vector3d start = p + rng.uniform(-max_offset, max_offset) * n;
    const Projection r = project_to_surface(*s.surface, start);
    INFO("start offset " << (start - p).dot(n) / s.h << " h, status " << to_string(r.status));
    REQUIRE(r.status == ProjectionStatus::Converged);
    worst = std::max(worst, s.shape->distance(r.point) / size);
  }
  return worst;
}

}  // namespace

// The Amenta-Kil surface of a curved sample sits inside it by about H h² / 2 (H the
// mean curvature; on a sphere h²/(2r)), the classic MLS shrinkage, plus a fluctuation
// from the random (Poisson) sampling. The tests check that model, and the bound
// distance <= κ_max h² (twice the leading bias at the most curved point).

TEST_CASE("projection onto a 20k-point sphere: shrinkage h²/2r at the automatic h", "[projection]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  double worst = 0, mean = 0;
  for (int k = 0; k < 2000; ++k) {
    const Projection r = project_to_surface(*s.surface, s.cloud.points[static_cast<std::size_t>(k) * 10]);
    REQUIRE(r.status == ProjectionStatus::Converged);
    worst = std::max(worst, s.shape->distance(r.point));
    mean += (r.point.norm() - 10.0) / 2000;
  }
  CAPTURE(worst, mean, s.h);
  CHECK(mean == Approx(-s.h * s.h / 20.0).epsilon(0.2));
  CHECK(worst < 2e-3 * 10.0);  // measured 1.6e-3 r; the 1e-3 r figure needs a smaller h (below)
}

TEST_CASE("projection onto a 20k-point sphere: within 1e-3 r at h = spacing", "[projection]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000, 0.0, 7, 0.5);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const Projection r = project_to_surface(*s.surface, s.cloud.points[static_cast<std::size_t>(k) * 10]);
    REQUIRE(r.status == ProjectionStatus::Converged);
    worst = std::max(worst, s.shape->distance(r.point));
  }
  CAPTURE(worst, s.h);
  CHECK(worst < 1e-3 * 10.0);
}

TEST_CASE("projection onto a 20k-point torus stays within κ_max h²", "[projection]") {
  const auto s = test::sampled_surface(ShapeKind::TorusTilted, 20000);
  const double worst = worst_projection(s, 0.0, 2000, 1.0);
  CAPTURE(worst, s.h);
  CHECK(worst < s.h * s.h / 4.0);  // κ_max = 1 / (tube radius 4)
}

TEST_CASE("projection reaches the true surface from any start within h", "[projection]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const auto s = test::sampled_surface(kind, 20000);
  // Starts anywhere within h of the surface, never ending on the false sheet about h away.
  const double worst = worst_projection(s, s.h, 3000, 1.0);
  const double kappa_max = kind == ShapeKind::Sphere        ? 0.1
                           : kind == ShapeKind::TorusFlat   ? 0.25
                           : kind == ShapeKind::DoubleTorus ? 0.4
                                                            : 1.0 / 3.0;  // 1 / smallest radius
  CAPTURE(worst, s.h);
  CHECK(worst < kappa_max * s.h * s.h);
}

TEST_CASE("projection far from the samples says so", "[projection]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 5000);
  const Projection r = project_to_surface(*s.surface, Eigen::Vector3d(100, 0, 0));
  CHECK(r.status == ProjectionStatus::NoNeighbours);
}

TEST_CASE("the C² taper moves the surface by a negligible amount", "[projection][kernel]") {
  // Against a kernel whose taper starts at 4.5 h (weights there below exp(-20)), i.e. the
  // paper's untruncated Gaussian to double precision.
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusTilted, ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const auto s = test::sampled_surface(kind, 20000);
  const UniformGridIndex wide(s.cloud.points, 5.0 * s.h);
  const MlsSurface gauss(s.cloud, wide, MlsKernel{s.h, 4.5, 5.0});
  double worst = 0;
  for (std::size_t k = 0; k < 1000; ++k) {
    const Eigen::Vector3d start = s.cloud.points[k * 20];
    const Projection a = project_to_surface(*s.surface, start), b = project_to_surface(gauss, start);
    REQUIRE(a.status == ProjectionStatus::Converged);
    REQUIRE(b.status == ProjectionStatus::Converged);
    worst = std::max(worst, std::abs(s.shape->distance(a.point) - s.shape->distance(b.point)));
  }
  CAPTURE(worst, s.h);
  CHECK(worst < 1e-3 * s.h);
}
