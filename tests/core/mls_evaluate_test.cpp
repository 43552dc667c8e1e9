// Exact ∇g and H(g) against central differences in long double, with the neighbour set
// held fixed, at random points near the samples of several surfaces.
#include "core/mls_evaluate.hpp"

#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace mlslice;
using Vec3L = Eigen::Matrix<long double, 3, 1>;
using Mat3L = Eigen::Matrix<long double, 3, 3>;

namespace {

std::vector<std::uint32_t> all_within(const PointCloud& c, const Eigen::Vector3d& x, double r) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < c.size(); ++i)
    if ((c.points[i] - x).norm() <= r) out.push_back(i);
  return out;
}

struct DerivativeErrors {
  double grad = 0, hess = 0;
  int points = 0;
};

DerivativeErrors check_derivatives(ShapeKind kind, std::size_t n, double noise) {
  auto s = test::sampled_surface(kind, n, noise, 11);
  Random rng(5);
  DerivativeErrors worst;
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(n));
    Eigen::Vector3d dir(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Vector3d x = s.cloud.points[i] + rng.uniform(0, 0.5) * s.h * dir.normalized();
    const auto nb = all_within(s.cloud, x, 3.2 * s.h);  // superset: fixed for all the differences
    const Vec3L xl = x.cast<long double>();
    const auto e =
        evaluate_mls<long double>(xl, nb, s.cloud.points, s.cloud.normals, s.surface->kernel(), MlsOrder::Hessian);
    REQUIRE(e.status == MlsStatus::Ok);
    const long double step = 1e-5L * s.h;
    Vec3L fd_grad;
    Mat3L fd_hess;
    for (int c = 0; c < 3; ++c) {
      Vec3L xp = xl, xm = xl;
      xp[c] += step;
      xm[c] -= step;
      const auto ep =
          evaluate_mls<long double>(xp, nb, s.cloud.points, s.cloud.normals, s.surface->kernel(), MlsOrder::Gradient);
      const auto em =
          evaluate_mls<long double>(xm, nb, s.cloud.points, s.cloud.normals, s.surface->kernel(), MlsOrder::Gradient);
      fd_grad[c] = (ep.g - em.g) / (2 * step);
      fd_hess.col(c) = (ep.grad - em.grad) / (2 * step);
    }
    const double eg = static_cast<double>((fd_grad - e.grad).norm() / e.grad.norm());
    const double eh = static_cast<double>((fd_hess - e.hess).norm() / e.hess.norm());
    worst.grad = std::max(worst.grad, eg);
    worst.hess = std::max(worst.hess, eh);
    ++worst.points;
    // The double-precision path agrees with the long double one.
    const auto ed =
        evaluate_mls<double>(x, nb, s.cloud.points, s.cloud.normals, s.surface->kernel(), MlsOrder::Hessian);
    CHECK(std::abs(ed.g - static_cast<double>(e.g)) <= 1e-12 * (1 + std::abs(static_cast<double>(e.g))));
  }
  return worst;
}

}  // namespace

TEST_CASE("gradient and Hessian of g match central differences", "[mls][derivatives]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusTilted, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube,
                             ShapeKind::Box);
  const double noise = GENERATE(0.0, 0.05);
  CAPTURE(shape_name(kind), noise);
  const DerivativeErrors e = check_derivatives(kind, 6000, noise);
  CAPTURE(e.grad, e.hess);
  CHECK(e.grad <= 1e-6);
  CHECK(e.hess <= 1e-6);
}

TEST_CASE("the reduced g equals Eq. 2, n(x)ᵀ ∂e/∂y, for the Gaussian weight", "[mls]") {
  // A kernel whose taper starts beyond every sample: the paper's plain Gaussian.
  auto s = test::sampled_surface(ShapeKind::TorusStanding, 4000, 0.0, 3);
  MlsKernel gauss{s.h, 40.0, 41.0};
  Random rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t i = static_cast<std::size_t>(rng.uniform() * 4000.0);
    const Vec3L x = (s.cloud.points[i] + 0.3 * s.h * s.cloud.normals[i]).cast<long double>();
    std::vector<std::uint32_t> nb(s.cloud.size());
    for (std::uint32_t k = 0; k < nb.size(); ++k) nb[k] = k;
    const auto e = evaluate_mls<long double>(x, nb, s.cloud.points, s.cloud.normals, gauss, MlsOrder::Value);
    // e(y, n) of Eq. (4) with n = n(x) fixed; Eq. (2) is n·∂e/∂y at y = x.
    auto energy = [&](const Vec3L& y) {
      long double sum = 0;
      for (std::uint32_t k : nb) {
        const Vec3L r = y - s.cloud.points[k].cast<long double>();
        sum += (r.dot(e.n)) * (r.dot(e.n)) * std::exp(-r.squaredNorm() / (s.h * s.h));
      }
      return sum;
    };
    const long double step = 1e-6L * s.h;
    const long double eq2 = (energy(x + step * e.n) - energy(x - step * e.n)) / (2 * step);
    CHECK(static_cast<double>(std::abs(eq2 - e.g)) <= 1e-8 * static_cast<double>(e.weight_sum));
  }
}

TEST_CASE("g reports its failures as statuses", "[mls]") {
  PointCloud c;
  c.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0)};
  c.normals = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)};
  MlsKernel k{1.0};
  const std::vector<std::uint32_t> nb = {0, 1};
  const auto far = evaluate_mls<double>(Eigen::Vector3d(10, 0, 0), nb, c.points, c.normals, k, MlsOrder::Gradient);
  CHECK(far.status == MlsStatus::NoNeighbours);
  const auto cancel = evaluate_mls<double>(Eigen::Vector3d(0.05, 0, 0), nb, c.points, c.normals, k, MlsOrder::Value);
  CHECK(cancel.status == MlsStatus::NoNormal);
}
