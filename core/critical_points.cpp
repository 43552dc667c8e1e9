#include "core/critical_points.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/mls_projection.hpp"
#include "core/parallel_for.hpp"

namespace mlslice {

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool up;
  bool operator==(const CellKey& o) const { return i == o.i && j == o.j && k == o.k && up == o.up; }
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& c) const {
    std::uint64_t v = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
    v ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (v << 6) + (v >> 2);
    v ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (v << 6) + (v >> 2);
    return static_cast<std::size_t>(v ^ (c.up ? 1u : 0u));
  }
};

}  // namespace

std::string to_string(CriticalType type) {
  switch (type) {
    case CriticalType::Max:
      return "max";
    case CriticalType::TopSaddle:
      return "top_saddle";
    case CriticalType::BottomSaddle:
      return "bottom_saddle";
    case CriticalType::Min:
      return "min";
  }
  return "unknown";
}

int delta_contours(CriticalType type) {
  switch (type) {
    case CriticalType::Max:
      return -1;
    case CriticalType::TopSaddle:
      return -1;
    case CriticalType::BottomSaddle:
      return +1;
    case CriticalType::Min:
      return +1;
  }
  return 0;
}

int euler_index(CriticalType type) { return type == CriticalType::Max || type == CriticalType::Min ? 1 : -1; }

RefinedPoint refine_critical_point(const MlsSurface& surface, const HeightFunction& f, const Eigen::Vector3d& start) {
  RefinedPoint out;
  const double h = surface.h();
  Eigen::Vector3d x = start;
  MlsSample e = surface.evaluate(x, MlsOrder::Hessian);
  if (e.status != MlsStatus::Ok || !(e.grad.norm() > 0)) {
    out.status = RefineStatus::LeftSurface;
    return out;
  }
  // Scale g by |∇g| at the start so that the four equations have comparable size: the
  // zero set and the critical points are unchanged, λ is then dimensionless.
  const double sg = e.grad.norm();
  double lambda = -f.d.dot(e.grad / sg);  // least-squares λ of ∇f + λ∇g = 0
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d grad = e.grad / sg;
    const Eigen::Matrix3d hess = e.hess / sg;
    Eigen::Vector4d F;
    F.head<3>() = f.d + lambda * grad;            // Eq. (6), first row (H(f) = 0 for a height function)
    F[3] = e.g / sg;                              // Eq. (6), second row
    Eigen::Matrix4d J = Eigen::Matrix4d::Zero();  // Eq. (8)
    J.topLeftCorner<3, 3>() = lambda * hess;
    J.topRightCorner<3, 1>() = grad;
    J.bottomLeftCorner<1, 3>() = grad.transpose();
    // Gauss-Newton step (JᵀJ)⁻¹ Jᵀ F as in the paper, with a tiny Levenberg-Marquardt
    // damping: at degenerate critical points (flat faces, circles of maxima) J is
    // singular and the damped step moves to the nearest point of the critical set.
    const Eigen::Matrix4d JtJ = J.transpose() * J;
    const double mu = 1e-10 * (1.0 + JtJ.trace());
    const Eigen::Vector4d step = -(JtJ + mu * Eigen::Matrix4d::Identity()).ldlt().solve(J.transpose() * F);
    Eigen::Vector3d dx = step.head<3>();
    const double len = dx.norm();
    if (len > 0.5 * h) dx *= 0.5 * h / len;
    x += dx;
    lambda += step[3] * (len > 0.5 * h ? 0.5 * h / len : 1.0);
    e = surface.evaluate(x, MlsOrder::Hessian);
    out.iterations = it + 1;
    if (e.status != MlsStatus::Ok || (x - start).norm() > 6 * h) {
      out.status = RefineStatus::LeftSurface;
      out.x = x;
      return out;
    }
    const double residual_dir = (f.d + lambda * e.grad / sg).norm();
    const double residual_g = std::abs(e.g) / e.grad.norm();
    if ((len < 1e-9 * h || residual_dir < 1e-9) && residual_dir < 1e-6 && residual_g < 1e-8 * h) {
      out.status = on_true_sheet(e, x, h) ? RefineStatus::Converged : RefineStatus::LeftSurface;
      out.x = x;
      out.lambda = lambda * sg / e.grad.norm();  // λ for the unit-length ∇g at x
      return out;
    }
  }
  out.x = x;
  return out;
}

CriticalPoint classify_critical_point(const MlsSurface& surface, const HeightFunction& f, const RefinedPoint& p) {
  CriticalPoint c;
  const MlsSample e = surface.evaluate(p.x, MlsOrder::Hessian);
  const double sg = e.grad.norm();
  const Eigen::Vector3d grad = e.grad / sg;
  const Eigen::Matrix3d hess = e.hess / sg;
  c.position = p.x;
  c.height = f(p.x);
  c.lambda = p.lambda;
  c.normal = grad;
  // Bordered Hessian, Eq. (9): same signature as the restricted Hessian (Table 1).
  Eigen::Matrix4d hl = Eigen::Matrix4d::Zero();
  hl.topLeftCorner<3, 3>() = p.lambda * hess;
  hl.topRightCorner<3, 1>() = grad;
  hl.bottomLeftCorner<1, 3>() = grad.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> bordered(hl);
  // Restricted Hessian λ Tᵀ H(g) T in a tangent basis T (the paper's H(f_M) =
  // -(f_w/g_w)[g_uu g_uv; g_uv g_vv], since λ = -f_w/g_w); it gives the eigenvectors
  // that start the integral lines.
  const Eigen::Vector3d a = std::abs(grad.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = (a - a.dot(grad) * grad).normalized();
  const Eigen::Vector3d t2 = grad.cross(t1);
  Eigen::Matrix<double, 3, 2> T;
  T << t1, t2;
  const Eigen::Matrix2d restricted = p.lambda * T.transpose() * hess * T;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(restricted);
  c.eigenvalues = eig.eigenvalues();
  for (int k = 0; k < 2; ++k) c.eigenvectors[k] = (T * eig.eigenvectors().col(k)).normalized();
  const double scale = std::max(c.eigenvalues.cwiseAbs().maxCoeff(), 1e-300);
  // Signature of Eq. (9) from the eigenvalues that are clearly non-zero; the border
  // always contributes one positive and one negative eigenvalue.
  int pos = 0, neg = 0;
  for (int k = 0; k < 4; ++k) {
    if (bordered.eigenvalues()[k] > 1e-9 * std::max(1.0, scale))
      ++pos;
    else if (bordered.eigenvalues()[k] < -1e-9 * std::max(1.0, scale))
      ++neg;
  }
  c.signature = pos - neg;
  const double small = c.eigenvalues.cwiseAbs().minCoeff();
  // Degenerate: one curvature of the height function is below 1 % of the other, or both
  // below 1/(1000 h) (a flat face). (5 % flagged real saddles at the bottom of a knot tube,
  // where the tube runs nearly level: eigenvalues -1.14 and 0.049.)
  c.degenerate = small < 0.01 * scale || scale < 1e-3 / surface.h();
  if (c.eigenvalues[0] > 0)
    c.type = CriticalType::Min;
  else if (c.eigenvalues[1] < 0)
    c.type = CriticalType::Max;
  else
    c.type = p.lambda > 0 ? CriticalType::TopSaddle : CriticalType::BottomSaddle;  // Table 2
  c.delta_contours = delta_contours(c.type);
  c.euler = euler_index(c.type);
  c.contours_below = c.type == CriticalType::Min ? 0 : c.type == CriticalType::TopSaddle ? 2 : 1;
  c.contours_above = c.type == CriticalType::Max ? 0 : c.type == CriticalType::BottomSaddle ? 2 : 1;
  return c;
}

namespace {

// One candidate per cube of side `cell` and facing (CandidateOptions::thin_cell_factor):
// the one of smallest φ, the lowest index on a tie, so the choice does not depend on the
// thread count. cell <= 0 keeps every candidate.
std::vector<char> thin_candidates(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& phi,
                                  const std::vector<char>& up, const std::vector<char>& candidate, double cell) {
  if (!(cell > 0)) return candidate;
  std::unordered_map<CellKey, std::size_t, CellKeyHash> best;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!candidate[k]) continue;
    const CellKey key{static_cast<std::int64_t>(std::floor(x[k].x() / cell)),
                      static_cast<std::int64_t>(std::floor(x[k].y() / cell)),
                      static_cast<std::int64_t>(std::floor(x[k].z() / cell)), up[k] != 0};
    const auto [it, inserted] = best.emplace(key, k);
    if (!inserted && phi[k] < phi[it->second]) it->second = k;
  }
  std::vector<char> chosen(x.size(), 0);
  for (const auto& kv : best) chosen[kv.second] = 1;
  return chosen;
}

}  // namespace

std::vector<RefinedPoint> find_critical_candidates(const MlsSurface& surface, const HeightFunction& f,
                                                   const CandidateOptions& options, CandidateReport& report) {
  const PointCloud& cloud = surface.cloud();
  const double cos_pre = std::cos(options.prefilter_degrees * 3.14159265358979323846 / 180.0);
  std::vector<std::size_t> pre;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (std::abs(cloud.normals[i].dot(f.d)) >= cos_pre) pre.push_back(i);
  report.samples = cloud.size();
  report.prefiltered = pre.size();

  enum class Outcome : unsigned char { NotCandidate, Converged, Failed };
  std::vector<Outcome> outcome(pre.size(), Outcome::NotCandidate);
  std::vector<RefinedPoint> refined(pre.size());
  // Step 1, candidates: project, keep φ < ε (Eq. 7).
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::Vector3d> projected(pre.size());
  std::vector<double> phi_of(pre.size(), 0.0);
  std::vector<char> facing_up(pre.size(), 0);
  parallel_for(pre.size(), options.threads, [&](std::size_t k) {
    const Projection p = project_to_surface(surface, cloud.points[pre[k]]);
    if (p.status != ProjectionStatus::Converged) return;
    const double c = f.d.dot(p.normal);
    const double phi = 1.0 - c * c;  // Eq. (7), with |∇f| = 1
    if (phi >= options.phi_epsilon) return;
    projected[k] = p.point;
    phi_of[k] = phi;
    facing_up[k] = c > 0;
    outcome[k] = Outcome::Failed;  // a candidate; refined below
  });
  std::vector<char> is_candidate(pre.size(), 0);
  for (std::size_t k = 0; k < pre.size(); ++k) is_candidate[k] = outcome[k] != Outcome::NotCandidate;
  const std::vector<char> chosen =
      thin_candidates(projected, phi_of, facing_up, is_candidate, options.thin_cell_factor * surface.h());
  const auto t1 = std::chrono::steady_clock::now();
  // Step 2, refinement of Eq. (6).
  parallel_for(pre.size(), options.threads, [&](std::size_t k) {
    if (!chosen[k]) return;
    refined[k] = refine_critical_point(surface, f, projected[k]);
    outcome[k] = refined[k].status == RefineStatus::Converged ? Outcome::Converged : Outcome::Failed;
    if (outcome[k] == Outcome::Failed) refined[k].x = projected[k];
  });
  const auto t2 = std::chrono::steady_clock::now();
  report.seconds_candidates = std::chrono::duration<double>(t1 - t0).count();
  report.seconds_refine = std::chrono::duration<double>(t2 - t1).count();
  std::vector<RefinedPoint> out;
  for (std::size_t k = 0; k < pre.size(); ++k) {
    if (outcome[k] == Outcome::NotCandidate) continue;
    ++report.candidates;
    if (!chosen[k]) continue;
    ++report.refined;
    if (outcome[k] == Outcome::Converged) {
      ++report.converged;
      out.push_back(refined[k]);
    } else {
      report.not_converged.push_back(refined[k].x);
    }
  }
  return out;
}

}  // namespace mlslice
