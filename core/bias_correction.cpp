#include "core/bias_correction.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace mlslice {

namespace {
// The correction fades out as the linear model of the normals explains less (R²) than
// kFitFull, and is off below kFitZero. Measured: a step in the normals (a sharp edge)
// under the Gaussian window is explained ~64 % at its centre; noisy smooth samples stay
// mostly above 0.75; with 0.6-0.75 the boxes' contours keep the zero set's extent while the
// smooth fixtures keep the full correction (tests/core/bias_correction_test.cpp).
constexpr double kFitZero = 0.6, kFitFull = 0.75;
}  // namespace

BiasEstimate mls_bias(const MlsSurface& surface, const Eigen::Vector3d& x, double max_offset_factor) {
  BiasEstimate b;
  // One neighbour query serves both g's gradient and the moments below.
  const std::vector<std::uint32_t>& nb = surface.neighbours_near(x);  // a superset: θ = 0 beyond the cutoff
  const MlsSample e = evaluate_mls<double>(x, nb, surface.cloud().points, surface.cloud().normals, surface.kernel(),
                                           MlsOrder::Gradient);
  const double gn = e.grad.norm();
  if (e.status != MlsStatus::Ok || !(gn > 0.0)) return b;
  b.normal = e.grad / gn;
  // Tangent frame (e1, e2) at x; the sample normals are turned to agree with b.normal.
  const Eigen::Vector3d e1 = b.normal.unitOrthogonal(), e2 = b.normal.cross(e1);
  const double orient = e.n.dot(b.normal) < 0 ? -1.0 : 1.0;
  const auto kc = surface.kernel().constants<double>();
  const auto& pts = surface.cloud().points;
  const auto& nrm = surface.cloud().normals;
  // Weighted moments (θ of Eq. (3)-(4)) of the tangential offsets u_i and of the sample
  // normals' tangential parts t_i.
  double W = 0.0;
  Eigen::Vector2d su = Eigen::Vector2d::Zero(), st = Eigen::Vector2d::Zero();
  Eigen::Matrix2d suu = Eigen::Matrix2d::Zero(), stu = Eigen::Matrix2d::Zero();
  double stt = 0.0;
  for (std::uint32_t i : nb) {
    const Eigen::Vector3d r = pts[i] - x;
    const double th = kc(r.squaredNorm()).theta;
    if (th <= 0.0) continue;
    const Eigen::Vector2d u(r.dot(e1), r.dot(e2));
    const Eigen::Vector2d t(orient * nrm[i].dot(e1), orient * nrm[i].dot(e2));
    W += th;
    su += th * u;
    st += th * t;
    suu.noalias() += th * u * u.transpose();
    stu.noalias() += th * t * u.transpose();
    stt += th * t.squaredNorm();
  }
  if (!(W > 0.0)) return b;
  const Eigen::Matrix2d M = suu / W;  // second moments about x
  const Eigen::Vector2d mu = su / W, mt = st / W;
  const Eigen::Matrix2d Cuu = M - mu * mu.transpose();
  const Eigen::Matrix2d Ctu = stu / W - mt * mu.transpose();
  if (!(Cuu.determinant() > 1e-12 * std::pow(surface.h(), 4))) return b;
  // The sampled surface over the tangent plane: w(u) = w0 + aᵀu + ½ uᵀ S u, its normal's
  // tangential part -(a + S u); S by weighted least squares on the sample normals (a
  // regression, so uneven sampling density does not bias it).
  const Eigen::Matrix2d G = Ctu * Cuu.inverse();
  const Eigen::Matrix2d S = -0.5 * (G + G.transpose());
  // g = 0 where the θ-weighted mean height of the samples vanishes (the leading term of
  // Eq. (2) with n fixed): 0 = w0 + aᵀ⟨u⟩ + ½ tr(S M). The linear term is the tilt of
  // the sample normals' mean against ∇g, which Eq. (3) makes vanish to first order.
  double w0 = -0.5 * (S.cwiseProduct(M)).sum();
  // Where the normals do not vary linearly, the quadratic model does not hold: next to a
  // sharp edge the normal field is a step, which a line explains only ~64 % of. The
  // correction fades out with the explained share R² (kFitFull to kFitZero; on a smooth
  // surface with good normals R² ≈ 1; with no variation at all, S = 0 and so is w0).
  const double total = stt / W - mt.squaredNorm();
  const double explained = (G * Cuu * G.transpose()).trace();
  b.fit = total > 1e-14 ? std::min(1.0, explained / total) : 1.0;
  const double r = std::clamp((b.fit - kFitZero) / (kFitFull - kFitZero), 0.0, 1.0);
  w0 *= r * r * (3.0 - 2.0 * r);
  const double cap = max_offset_factor * surface.h();
  b.status = BiasStatus::Ok;
  if (std::abs(w0) > cap) {
    w0 = std::copysign(cap, w0);
    b.status = BiasStatus::Clamped;
  }
  b.offset = w0;
  return b;
}

BiasCorrectionStats correct_bias(const MlsSurface& surface, const SlicePlane& plane, std::vector<Contour>& contours) {
  BiasCorrectionStats s;
  const Eigen::Vector3d d = plane.f.d;
  const double pi = 3.14159265358979323846;
  const double min_sin = std::sin(6.0 * pi / 180.0), max_sin = std::sin(12.0 * pi / 180.0);
  for (Contour& c : contours)
    for (Eigen::Vector3d& p : c.points) {
      const BiasEstimate b = mls_bias(surface, p);
      if (b.status == BiasStatus::NoSurface) {
        ++s.skipped;
        continue;
      }
      // In the plane, along m = the normal's projection: a move t m changes the distance
      // along the normal by t |P_d n|.
      const Eigen::Vector3d m = b.normal - b.normal.dot(d) * d;
      const double sin_angle = m.norm();
      if (sin_angle < min_sin) {
        ++s.skipped;
        continue;
      }
      // Faded out smoothly between 12° and 6° from parallel, so that the contour does not
      // step where the correction stops; the move is capped at h/2.
      const double r = std::min(1.0, (sin_angle - min_sin) / (max_sin - min_sin));
      double t = b.offset / sin_angle * r * r * (3.0 - 2.0 * r);
      t = std::clamp(t, -0.5 * surface.h(), 0.5 * surface.h());
      p += t * (m / sin_angle);
      ++s.corrected;
      if (b.status == BiasStatus::Clamped) ++s.clamped;
      s.max_shift = std::max(s.max_shift, std::abs(t));
    }
  return s;
}

}  // namespace mlslice
