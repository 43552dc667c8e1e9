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

// Relative errors of e's gradient and Hessian against central differences at x (step
// 1e-5 h), the neighbour set held fixed.
DerivativeErrors relative_errors(const MlsLocal<long double>& e, const Vec3L& x, const std::vector<std::uint32_t>& nb,
                                 const PointCloud& c, const MlsKernel& kernel) {
  const long double step = 1e-5L * kernel.h;
  Vec3L fd_grad;
  Mat3L fd_hess;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3L xp = x, xm = x;
    xp[axis] += step;
    xm[axis] -= step;
    const auto ep = evaluate_mls<long double>(xp, nb, c.points, c.normals, kernel, MlsOrder::Gradient);
    const auto em = evaluate_mls<long double>(xm, nb, c.points, c.normals, kernel, MlsOrder::Gradient);
    fd_grad[axis] = (ep.g - em.g) / (2 * step);
    fd_hess.col(axis) = (ep.grad - em.grad) / (2 * step);
  }
  DerivativeErrors out;
  out.grad = static_cast<double>((fd_grad - e.grad).norm() / e.grad.norm());
  out.hess = static_cast<double>((fd_hess - e.hess).norm() / e.hess.norm());
  out.points = 1;
  return out;
}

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
    const DerivativeErrors here = relative_errors(e, xl, nb, s.cloud, s.surface->kernel());
    const double eg = here.grad, eh = here.hess;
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
}

TEST_CASE("where the normals cancel exactly g is the samples' signed distances", "[mls][sheets]") {
  // A fin 0.1 thick: at its mid-plane the two normals cancel and n(x) of Eq. (3) is
  // undefined; g_s says inside (both samples see the point 0.05 behind their planes).
  PointCloud c;
  c.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.1)};
  c.normals = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)};
  MlsKernel k{1.0};
  const std::vector<std::uint32_t> nb = {0, 1};
  const auto mid = evaluate_mls<double>(Eigen::Vector3d(0, 0, -0.05), nb, c.points, c.normals, k, MlsOrder::Gradient);
  REQUIRE(mid.status == MlsStatus::Ok);
  const double theta = std::exp(-0.05 * 0.05);
  CHECK(mid.g == Approx(2 * theta * (-0.05) * 2).epsilon(1e-12));
  CHECK(mid.g < 0);
  CHECK_FALSE(on_true_sheet(mid, Eigen::Vector3d(0, 0, -0.05), k.h));  // no n(x) there: no surface
}

namespace {

// Two faces of a slab, z = 0 and z = −t, sampled at random (about 1 sample per s² with
// s = h/2, the command line's density), each face's normal pointing away from the other
// (a fin) or towards it (the gap between two parts).
// Samples of face z = 0 within `hole` of the z axis through (0.1, −0.2) are left out (a
// gap in the random sampling of one face).
PointCloud sampled_slab(double t, double h, bool gap, std::uint64_t seed, double hole = 0.0) {
  const double s = 0.5 * h, half = 8.0 * h;
  const std::size_t per_face = static_cast<std::size_t>((2 * half / s) * (2 * half / s));
  Random rng(seed);
  PointCloud c;
  for (int face = 0; face < 2; ++face) {
    const double z = face == 0 ? 0.0 : -t;
    const double up = (face == 0) != gap ? 1.0 : -1.0;
    for (std::size_t i = 0; i < per_face; ++i) {
      const Eigen::Vector3d q(rng.uniform(-half, half), rng.uniform(-half, half), z);
      if (face == 0 && std::hypot(q.x() - 0.1, q.y() + 0.2) < hole) continue;
      c.points.push_back(q);
      c.normals.emplace_back(0.0, 0.0, up);
    }
  }
  return c;
}

std::vector<double> zeros_along_z(const PointCloud& c, const MlsKernel& k, double lo, double hi) {
  std::vector<std::uint32_t> nb(c.size());
  for (std::uint32_t i = 0; i < nb.size(); ++i) nb[i] = i;
  std::vector<double> zeros;
  const int steps = 2000;
  double prev_z = lo, prev_g = 0;
  for (int i = 0; i <= steps; ++i) {
    const double z = lo + (hi - lo) * i / steps;
    const auto e = evaluate_mls<double>(Eigen::Vector3d(0.1, -0.2, z), nb, c.points, c.normals, k, MlsOrder::Value);
    REQUIRE(e.status == MlsStatus::Ok);
    const bool on_sheet = on_true_sheet(e, Eigen::Vector3d(0.1, -0.2, z), k.h);
    if (i > 0 && (prev_g < 0) != (e.g < 0) && on_sheet) zeros.push_back(0.5 * (prev_z + z));
    prev_z = z;
    prev_g = e.g;
  }
  return zeros;
}

}  // namespace

TEST_CASE("across a slab thinner than the kernel g has one zero on each face and none between", "[mls][sheets]") {
  const double h = 1.0;
  const MlsKernel k{h};
  // Tolerances: over continuous faces (docs/mls-surface.md, "Thin sheets") g_s thickens a
  // fin 0.5 h thick by 0.14 h a side (0.26 h measured on this random sampling, hence
  // 0.3 h), and the paper's g itself puts the faces of a wall or gap 1.2–1.5 h thick
  // 0.21 h out (f(d) < 0 beyond d = h: the far face pushes the zero away), plus 0.06 h
  // for the sampling (the one-sided weights bring a wall's faces back to within 0.001 h,
  // a gap's stay out).
  const double t = GENERATE(0.5, 0.8, 1.2, 2.5);
  const bool gap = GENERATE(false, true);
  CAPTURE(t, gap);
  const double tolerance = (t < 1.0 ? 0.3 : 0.27) * h;
  const PointCloud c = sampled_slab(t, h, gap, 17);
  const auto zeros = zeros_along_z(c, k, -t - 0.6 * h, 0.6 * h);
  REQUIRE(zeros.size() == 2);
  CHECK(std::abs(zeros[0] + t) <= tolerance);
  CHECK(std::abs(zeros[1]) <= tolerance);
  std::vector<std::uint32_t> nb(c.size());
  for (std::uint32_t i = 0; i < nb.size(); ++i) nb[i] = i;
  const auto mid =
      evaluate_mls<double>(Eigen::Vector3d(0.1, -0.2, -0.5 * t), nb, c.points, c.normals, k, MlsOrder::Value);
  REQUIRE(mid.status == MlsStatus::Ok);
  CHECK((mid.g > 0) == gap);  // inside a fin, outside across a gap
}

TEST_CASE("beside a wall h to 2 h thick each face has its own zero with a hole in its sampling", "[mls][sheets]") {
  // Without the one-sided weights the far face's "inside" pushes the near face's zero out
  // (0.08–0.58 h here) or removes it (1 h thick, the hole 2 h across); with them both faces'
  // zeros lie within 0.001 h of the faces (measured), 0.02 h allowed for the sampling.
  const double h = 1.0;
  const MlsKernel k{h};
  const double t = GENERATE(1.0, 1.5, 2.0);
  const double hole = GENERATE(0.0, 1.0);
  CAPTURE(t, hole);
  const PointCloud c = sampled_slab(t, h, false, 17, hole);
  const auto zeros = zeros_along_z(c, k, -t - 0.6 * h, 0.6 * h);
  REQUIRE(zeros.size() == 2);
  CHECK(std::abs(zeros[0] + t) <= 0.02 * h);
  CHECK(std::abs(zeros[1]) <= 0.02 * h);
}

TEST_CASE("gradient and Hessian of g match central differences where the normals cancel",
          "[mls][derivatives][sheets]") {
  const double h = 1.0;
  const MlsKernel k{h};
  const PointCloud c = sampled_slab(0.6, h, false, 23);
  std::vector<std::uint32_t> nb(c.size());
  for (std::uint32_t i = 0; i < nb.size(); ++i) nb[i] = i;
  Random rng(31);
  int blended = 0, one_sided = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Inside the slab (the blend) and up to 0.8 h off it (the false sheets' blend).
    const Vec3L x(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1.4, 0.8));
    const auto e = evaluate_mls<long double>(x, nb, c.points, c.normals, k, MlsOrder::Hessian);
    REQUIRE(e.status == MlsStatus::Ok);
    const long double a = e.normal_sum / e.weight_sum;
    if (a < kAgreementFull) ++blended;
    if (e.one_sided) ++one_sided;
    const DerivativeErrors here = relative_errors(e, x, nb, c, k);
    CAPTURE(static_cast<double>(a));
    CHECK(here.grad <= 1e-6);
    CHECK(here.hess <= 1e-6);
  }
  CHECK(blended >= 10);    // the blend is at work at many of the points
  CHECK(one_sided >= 10);  // and so are the one-sided weights
}
