// Derivation (θ_i = θ(s_i), s_i = |r_i|², r_i = x − q_i, θ' = dθ/ds):
//
//   m = Σ θ_i v_i,  n = m / |m|                                        Eq. (3)
//   Eq. (2) with Eq. (4): ∂e/∂y|_{y=x} = Σ 2 d_i θ_i n + d_i² ∇θ_i, d_i = r_i·n.
//   For the Gaussian ∇θ_i = −2 r_i θ_i / h², so with |n| = 1
//   g = nᵀ ∂e/∂y = Σ θ_i f(d_i),  f(d) = 2d (1 − d²/h²).                 Eq. (2)
//   We keep this reduced form with the tapered θ (mls_kernel.hpp); it equals Eq. (2)
//   wherever all samples lie inside 2.5 h.
//
//   ∇θ_i = 2 θ'_i r_i,  H(θ_i) = 4 θ''_i r_i r_iᵀ + 2 θ'_i I
//   J_m = Σ v_i ∇θ_iᵀ,  J_n = (I − n nᵀ) J_m / |m|
//   ∇d_i = n + J_nᵀ r_i,  H(d_i) = J_n + J_nᵀ + T(r_i),  T(u)_ab = Σ_k u_k ∂_a∂_b n_k
//   ∇g = Σ f_i ∇θ_i + θ_i f'_i ∇d_i = 2a + b n + J_nᵀ w
//        a = Σ θ'_i f_i r_i,  b = Σ θ_i f'_i,  w = Σ θ_i f'_i r_i
//   H(g) = Σ f_i H(θ_i) + f'_i (∇θ_i ∇d_iᵀ + ∇d_i ∇θ_iᵀ) + θ_i f''_i ∇d_i ∇d_iᵀ
//          + θ_i f'_i H(d_i)
//   and T(w) = H(w·n) with w held fixed, from n = m/|m| (see hessian_of_projection).
#include "core/mls_evaluate.hpp"

namespace mlslice {

const char* to_string(MlsStatus status) {
  switch (status) {
    case MlsStatus::Ok:
      return "ok";
    case MlsStatus::NoNeighbours:
      return "no sample within the cutoff radius";
    case MlsStatus::NoNormal:
      return "the weighted normals cancel (Eq. 3 undefined)";
  }
  return "unknown";
}

namespace {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// Hessian of φ(x) = u·n(x) for a fixed vector u, with n = m/|m|.
// K[k] = Σ_i v_ik (4 θ''_i r_i r_iᵀ) and kd[k] = Σ_i 2 θ'_i v_ik, so that
// H(m_k) = K[k] + kd[k] I.
template <class T>
Mat3<T> hessian_of_projection(const Vec3<T>& u, const Vec3<T>& m, const Mat3<T>& jm, const Mat3<T> (&kk)[3],
                              const Vec3<T>& kd) {
  const T mu = m.norm();
  const T alpha = u.dot(m);
  const Vec3<T> n = m / mu;
  const Vec3<T> grad_alpha = jm.transpose() * u;
  const Vec3<T> grad_mu = jm.transpose() * n;
  Mat3<T> h_alpha = u[0] * kk[0] + u[1] * kk[1] + u[2] * kk[2];
  h_alpha.diagonal().array() += u.dot(kd);
  Mat3<T> sum_m_hm = m[0] * kk[0] + m[1] * kk[1] + m[2] * kk[2];
  sum_m_hm.diagonal().array() += m.dot(kd);
  const Mat3<T> h_mu = (sum_m_hm + jm.transpose() * jm) / mu - grad_mu * grad_mu.transpose() / mu;
  return h_alpha / mu - (grad_alpha * grad_mu.transpose() + grad_mu * grad_alpha.transpose()) / (mu * mu) +
         T(2) * alpha * grad_mu * grad_mu.transpose() / (mu * mu * mu) - alpha * h_mu / (mu * mu);
}

}  // namespace

template <class T>
MlsLocal<T> evaluate_mls(const Vec3<T>& x, const std::vector<std::uint32_t>& neighbours,
                         const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                         const MlsKernel& kernel, MlsOrder order) {
  MlsLocal<T> out;
  const bool want_grad = order != MlsOrder::Value;
  const bool want_hess = order == MlsOrder::Hessian;
  const KernelConstants<T> theta = kernel.constants<T>();
  const T inv_h2 = theta.inv_h2;

  // Pass 1: m (Eq. 3), its Jacobian and (for the Hessian) its second derivatives. The
  // kernel values are kept for pass 2, so each neighbour costs one exponential.
  struct Term {
    Vec3<T> r;
    KernelValue<T> k;
  };
  thread_local std::vector<Term> terms;
  terms.clear();
  Vec3<T> m = Vec3<T>::Zero();
  Vec3<T> weighted_q = Vec3<T>::Zero();
  Mat3<T> jm = Mat3<T>::Zero();
  Mat3<T> kk[3] = {Mat3<T>::Zero(), Mat3<T>::Zero(), Mat3<T>::Zero()};
  Vec3<T> kd = Vec3<T>::Zero();
  T wsum = 0;
  for (std::uint32_t i : neighbours) {
    const Vec3<T> q = points[i].cast<T>();
    const Vec3<T> r = x - q;
    const KernelValue<T> k = theta(r.squaredNorm());
    if (k.theta == T(0)) continue;
    terms.push_back({r, k});
    const Vec3<T> v = normals[i].cast<T>();
    m += k.theta * v;
    weighted_q += k.theta * q;
    wsum += k.theta;
    if (want_grad) jm.noalias() += (T(2) * k.dtheta) * v * r.transpose();
    if (want_hess) {
      const Mat3<T> rr = (T(4) * k.d2theta) * r * r.transpose();
      for (int c = 0; c < 3; ++c) kk[c] += v[c] * rr;
      kd += (T(2) * k.dtheta) * v;
    }
  }
  const int count = static_cast<int>(terms.size());
  out.neighbours = count;
  if (count == 0) {
    out.status = MlsStatus::NoNeighbours;
    return out;
  }
  out.weight_sum = wsum;
  out.centroid = weighted_q / wsum;
  const T mu = m.norm();
  out.normal_sum = mu;
  // |m| can vanish only where neighbouring normals cancel; compare with the weight mass.
  if (!(mu > T(1e-12) * wsum)) {
    out.status = MlsStatus::NoNormal;
    return out;
  }
  const Vec3<T> n = m / mu;  // Eq. (3)
  out.n = n;
  Mat3<T> jn = Mat3<T>::Zero();
  if (want_grad) jn = (Mat3<T>::Identity() - n * n.transpose()) * jm / mu;

  // Pass 2: g (Eq. 2) and its derivatives.
  T g = 0, b = 0, rho = 0, c = 0;
  Vec3<T> a = Vec3<T>::Zero(), w = Vec3<T>::Zero(), p = Vec3<T>::Zero(), qv = Vec3<T>::Zero();
  Mat3<T> pm = Mat3<T>::Zero(), qm = Mat3<T>::Zero(), rm = Mat3<T>::Zero();
  for (const Term& term : terms) {
    const Vec3<T>& r = term.r;
    const KernelValue<T>& k = term.k;
    const T d = r.dot(n);
    const T f = T(2) * d * (T(1) - d * d * inv_h2);  // f(d) of Eq. (2) reduced
    g += k.theta * f;
    if (!want_grad) continue;
    const T f1 = T(2) - T(6) * d * d * inv_h2;  // f'(d)
    a += (k.dtheta * f) * r;
    b += k.theta * f1;
    w += (k.theta * f1) * r;
    if (!want_hess) continue;
    const T f2 = -T(12) * d * inv_h2;  // f''(d)
    const Mat3<T> rr = r * r.transpose();
    rho += k.dtheta * f;
    rm += (k.d2theta * f) * rr;
    p += (k.dtheta * f1) * r;
    pm += (k.dtheta * f1) * rr;
    c += k.theta * f2;
    qv += (k.theta * f2) * r;
    qm += (k.theta * f2) * rr;
  }
  out.g = g;
  if (want_grad) out.grad = T(2) * a + b * n + jn.transpose() * w;
  if (want_hess) {
    Mat3<T> hs = T(4) * rm;
    hs.diagonal().array() += T(2) * rho;
    const Mat3<T> cross = p * n.transpose() + pm * jn;  // Σ θ' f' r ∇dᵀ
    hs += T(2) * (cross + cross.transpose());
    const Vec3<T> jq = jn.transpose() * qv;
    hs += c * n * n.transpose() + n * jq.transpose() + jq * n.transpose() + jn.transpose() * qm * jn;
    hs += b * (jn + jn.transpose()) + hessian_of_projection<T>(w, m, jm, kk, kd);
    out.hess = T(0.5) * (hs + hs.transpose());  // symmetric up to rounding
  }
  out.status = MlsStatus::Ok;
  return out;
}

template MlsLocal<double> evaluate_mls<double>(const Vec3<double>&, const std::vector<std::uint32_t>&,
                                               const std::vector<Eigen::Vector3d>&, const std::vector<Eigen::Vector3d>&,
                                               const MlsKernel&, MlsOrder);
template MlsLocal<long double> evaluate_mls<long double>(const Vec3<long double>&, const std::vector<std::uint32_t>&,
                                                         const std::vector<Eigen::Vector3d>&,
                                                         const std::vector<Eigen::Vector3d>&, const MlsKernel&,
                                                         MlsOrder);

}  // namespace mlslice
