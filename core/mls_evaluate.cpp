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
//
// Departure from the paper, where the normals cancel or the samples spread about h along n
// (mls_evaluate.hpp, "Thin sheets"):
//   a = |m| / W, W = Σ θ_i,  u = (Σ θ_i d_i²) / (W h²) (the weighted sum above with F = d²),
//   g_s = Σ 2 θ_i (r_i·v_i),  α = S((a − a_lo)/(a_hi − a_lo)) · (1 − S((u − u_lo)/(u_hi − u_lo)))
//   g = α g_AK + (1 − α) g_s, S the quintic smoothstep, so g stays C²; the derivatives of u
//   and α follow by the quotient and product rules (Jet below).
//   ∇g_s = 2m + Σ 4 θ'_i (r_i·v_i) r_i
//   H(g_s) = 2 (J_m + J_mᵀ) + Σ 2 (r_i·v_i) H(θ_i)
//   ∇|m| = J_mᵀ n,  H(|m|) = (Σ_k m_k H(m_k) + J_mᵀ J_m) / |m| − ∇|m| ∇|m|ᵀ / |m|
//   ∇a = ∇|m| / W − a ∇W / W
//   H(a) = (H(|m|) − ∇a ∇Wᵀ − ∇W ∇aᵀ − a H(W)) / W
//   ∇g = α ∇g_AK + (1 − α) ∇g_s + (g_AK − g_s) ∇α
//   H(g) = α H_AK + (1 − α) H_s + Δ∇ ∇αᵀ + ∇α Δ∇ᵀ + (g_AK − g_s) H(α),  Δ∇ = ∇g_AK − ∇g_s
#include "core/mls_evaluate.hpp"

#include <algorithm>
#include <limits>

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

// Hessian of |m(x)|, with H(m_k) = K[k] + kd[k] I (see hessian_of_projection).
template <class T>
Mat3<T> hessian_of_norm(const Vec3<T>& m, const Mat3<T>& jm, const Mat3<T> (&kk)[3], const Vec3<T>& kd) {
  const T mu = m.norm();
  const Vec3<T> grad_mu = jm.transpose() * (m / mu);
  Mat3<T> sum_m_hm = m[0] * kk[0] + m[1] * kk[1] + m[2] * kk[2];
  sum_m_hm.diagonal().array() += m.dot(kd);
  return (sum_m_hm + jm.transpose() * jm) / mu - grad_mu * grad_mu.transpose() / mu;
}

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
  const Mat3<T> h_mu = hessian_of_norm<T>(m, jm, kk, kd);
  return h_alpha / mu - (grad_alpha * grad_mu.transpose() + grad_mu * grad_alpha.transpose()) / (mu * mu) +
         T(2) * alpha * grad_mu * grad_mu.transpose() / (mu * mu * mu) - alpha * h_mu / (mu * mu);
}

// One neighbour's share: r = x − q, its kernel values and r·v.
template <class T>
struct Term {
  Vec3<T> r;
  KernelValue<T> k;
  T rv;
};

// A function's value with the derivatives asked for.
template <class T>
struct Jet {
  T value = 0;
  Vec3<T> grad = Vec3<T>::Zero();
  Mat3<T> hess = Mat3<T>::Zero();
};

// The sums of pass 1: m (Eq. 3), W = Σ θ_i, their derivatives, and the centroid.
template <class T>
struct NormalSums {
  Vec3<T> m = Vec3<T>::Zero();
  Vec3<T> weighted_q = Vec3<T>::Zero();
  Mat3<T> jm = Mat3<T>::Zero();  // J_m = Σ v_i ∇θ_iᵀ
  Mat3<T> kk[3] = {Mat3<T>::Zero(), Mat3<T>::Zero(), Mat3<T>::Zero()};
  Vec3<T> kd = Vec3<T>::Zero();
  Jet<T> weight;  // W, ∇W, H(W)
};

// f(d) of Eq. (2) reduced, 2d (1 − d²/h²), with f' and f''.
template <class T>
struct ReducedEnergy {
  T inv_h2;
  void operator()(T d, T& f, T& f1, T& f2) const {
    f = T(2) * d * (T(1) - d * d * inv_h2);
    f1 = T(2) - T(6) * d * d * inv_h2;
    f2 = -T(12) * d * inv_h2;
  }
};

// d², for the weighted mean square distance to the plane through x along n.
template <class T>
struct Squared {
  void operator()(T d, T& f, T& f1, T& f2) const {
    f = d * d;
    f1 = T(2) * d;
    f2 = T(2);
  }
};

// Σ θ_i F(d_i), d_i = r_i·n(x), and its derivatives, with n = m/|m| and J_n; F gives
// F(d), F'(d), F''(d). With the reduced energy this is g of Eq. (2). Σ θ_i d_i² is added
// to *sum_d2 when given (the same pass, for needs_blend).
template <class T, class F>
Jet<T> weighted_sum(const std::vector<Term<T>>& terms, const NormalSums<T>& sums, const Vec3<T>& n, const Mat3<T>& jn,
                    const F& fun, bool want_grad, bool want_hess, T* sum_d2 = nullptr) {
  T g = 0, b = 0, rho = 0, c = 0;
  Vec3<T> a = Vec3<T>::Zero(), w = Vec3<T>::Zero(), p = Vec3<T>::Zero(), qv = Vec3<T>::Zero();
  Mat3<T> pm = Mat3<T>::Zero(), qm = Mat3<T>::Zero(), rm = Mat3<T>::Zero();
  for (const Term<T>& term : terms) {
    const Vec3<T>& r = term.r;
    const KernelValue<T>& k = term.k;
    T f, f1, f2;
    const T d = r.dot(n);
    fun(d, f, f1, f2);
    g += k.theta * f;
    if (sum_d2) *sum_d2 += k.theta * d * d;
    if (!want_grad) continue;
    a += (k.dtheta * f) * r;
    b += k.theta * f1;
    w += (k.theta * f1) * r;
    if (!want_hess) continue;
    const Mat3<T> rr = r * r.transpose();
    rho += k.dtheta * f;
    rm += (k.d2theta * f) * rr;
    p += (k.dtheta * f1) * r;
    pm += (k.dtheta * f1) * rr;
    c += k.theta * f2;
    qv += (k.theta * f2) * r;
    qm += (k.theta * f2) * rr;
  }
  Jet<T> out;
  out.value = g;
  if (want_grad) out.grad = T(2) * a + b * n + jn.transpose() * w;
  if (want_hess) {
    Mat3<T> hs = T(4) * rm;
    hs.diagonal().array() += T(2) * rho;
    const Mat3<T> cross = p * n.transpose() + pm * jn;  // Σ θ' F' r ∇dᵀ
    hs += T(2) * (cross + cross.transpose());
    const Vec3<T> jq = jn.transpose() * qv;
    hs += c * n * n.transpose() + n * jq.transpose() + jq * n.transpose() + jn.transpose() * qm * jn;
    hs += b * (jn + jn.transpose()) + hessian_of_projection<T>(w, sums.m, sums.jm, sums.kk, sums.kd);
    out.hess = T(0.5) * (hs + hs.transpose());  // symmetric up to rounding
  }
  return out;
}

// g_s = Σ 2 θ_i (r_i·v_i), each sample's own signed distance weighted: it needs no n(x),
// so it does not flip where the normals cancel.
template <class T>
Jet<T> signed_distances(const std::vector<Term<T>>& terms, const NormalSums<T>& sums, bool want_grad, bool want_hess) {
  Jet<T> out;
  Vec3<T> sum_r = Vec3<T>::Zero();
  T sum_d = 0;
  Mat3<T> sum_rr = Mat3<T>::Zero();
  for (const Term<T>& term : terms) {
    out.value += T(2) * term.k.theta * term.rv;
    if (want_grad) sum_r += (T(4) * term.k.dtheta * term.rv) * term.r;
    if (want_hess) {
      sum_rr += (T(8) * term.k.d2theta * term.rv) * term.r * term.r.transpose();
      sum_d += T(4) * term.k.dtheta * term.rv;
    }
  }
  if (want_grad) out.grad = T(2) * sums.m + sum_r;
  if (want_hess) {
    out.hess = T(2) * (sums.jm + sums.jm.transpose()) + sum_rr;
    out.hess.diagonal().array() += sum_d;
  }
  return out;
}

// Jet arithmetic: p / q, p q, and S((p − lo)/(hi − lo)) with S the quintic smoothstep.
template <class T>
Jet<T> quotient(const Jet<T>& p, const Jet<T>& q) {
  Jet<T> out;
  out.value = p.value / q.value;
  out.grad = (p.grad - out.value * q.grad) / q.value;
  out.hess = (p.hess - out.grad * q.grad.transpose() - q.grad * out.grad.transpose() - out.value * q.hess) / q.value;
  return out;
}

template <class T>
Jet<T> product(const Jet<T>& p, const Jet<T>& q) {
  Jet<T> out;
  out.value = p.value * q.value;
  out.grad = p.value * q.grad + q.value * p.grad;
  out.hess = p.value * q.hess + q.value * p.hess + p.grad * q.grad.transpose() + q.grad * p.grad.transpose();
  return out;
}

template <class T>
Jet<T> smoothstep(const Jet<T>& p, double lo, double hi) {
  const T width = T(hi - lo);
  const T t = std::clamp((p.value - T(lo)) / width, T(0), T(1));
  Jet<T> out;
  out.value = t * t * t * (T(10) - T(15) * t + T(6) * t * t);
  if (t == T(0) || t == T(1)) return out;  // flat: zero derivatives
  const T ds = T(30) * t * t * (T(1) - t) * (T(1) - t) / width;
  const T d2s = T(60) * t * (T(1) - t) * (T(1) - T(2) * t) / (width * width);
  out.grad = ds * p.grad;
  out.hess = d2s * p.grad * p.grad.transpose() + ds * p.hess;
  return out;
}

// Whether α may be below 1: a and u from sums at hand, so that the paper's g is returned
// bit for bit wherever both lie in its range.
template <class T>
bool needs_blend(const NormalSums<T>& sums, T mu, T sum_d2, T inv_h2) {
  return mu < T(kAgreementFull) * sums.weight.value || sum_d2 * inv_h2 > T(kSpreadFull) * sums.weight.value;
}

// α f + (1 − α) s.
template <class T>
Jet<T> blend(const Jet<T>& alpha, const Jet<T>& f, const Jet<T>& s) {
  const T al = alpha.value;
  const T diff = f.value - s.value;
  const Vec3<T> dgrad = f.grad - s.grad;
  Jet<T> out;
  out.value = al * f.value + (T(1) - al) * s.value;
  out.grad = al * f.grad + (T(1) - al) * s.grad + diff * alpha.grad;
  out.hess = al * f.hess + (T(1) - al) * s.hess + dgrad * alpha.grad.transpose() + alpha.grad * dgrad.transpose() +
             diff * alpha.hess;
  return out;
}

// The share α of the paper's g (1 where it is kept, 0 where g_s replaces it): the
// agreement a = |m| / W ramped up from kAgreementNone to kAgreementFull, times the mean
// square distance u = Σ θ_i d_i² / (W h²) ramped down from kSpreadFull to kSpreadNone.
template <class T>
Jet<T> paper_share(const std::vector<Term<T>>& terms, const NormalSums<T>& sums, const Vec3<T>& n, const Mat3<T>& jn,
                   T h2, bool want_grad, bool want_hess) {
  const T mu = sums.m.norm();
  Jet<T> norm;
  norm.value = mu;
  if (want_grad) norm.grad = sums.jm.transpose() * n;
  if (want_hess) norm.hess = hessian_of_norm<T>(sums.m, sums.jm, sums.kk, sums.kd);
  const Jet<T> agreement = smoothstep<T>(quotient<T>(norm, sums.weight), kAgreementNone, kAgreementFull);
  Jet<T> spread = quotient<T>(weighted_sum<T>(terms, sums, n, jn, Squared<T>{}, want_grad, want_hess), sums.weight);
  spread.value /= h2;
  spread.grad /= h2;
  spread.hess /= h2;
  Jet<T> near = smoothstep<T>(spread, kSpreadFull, kSpreadNone);
  near.value = T(1) - near.value;
  near.grad = -near.grad;
  near.hess = -near.hess;
  return product<T>(agreement, near);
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

  // Pass 1: m (Eq. 3), W, their Jacobians and (for the Hessian) second derivatives. The
  // kernel values are kept for pass 2, so each neighbour costs one exponential.
  thread_local std::vector<Term<T>> terms;
  terms.clear();
  NormalSums<T> sums;
  for (std::uint32_t i : neighbours) {
    const Vec3<T> q = points[i].cast<T>();
    const Vec3<T> r = x - q;
    const KernelValue<T> k = theta(r.squaredNorm());
    if (k.theta == T(0)) continue;
    const Vec3<T> v = normals[i].cast<T>();
    terms.push_back({r, k, r.dot(v)});
    sums.m += k.theta * v;
    sums.weighted_q += k.theta * q;
    sums.weight.value += k.theta;
    if (want_grad) {
      sums.jm.noalias() += (T(2) * k.dtheta) * v * r.transpose();
      sums.weight.grad += (T(2) * k.dtheta) * r;
    }
    if (want_hess) {
      const Mat3<T> rr = (T(4) * k.d2theta) * r * r.transpose();
      for (int c = 0; c < 3; ++c) sums.kk[c] += v[c] * rr;
      sums.kd += (T(2) * k.dtheta) * v;
      sums.weight.hess += rr;
      sums.weight.hess.diagonal().array() += T(2) * k.dtheta;
    }
  }
  const int count = static_cast<int>(terms.size());
  out.neighbours = count;
  if (count == 0) {
    out.status = MlsStatus::NoNeighbours;
    return out;
  }
  const T wsum = sums.weight.value;
  out.weight_sum = wsum;
  out.centroid = sums.weighted_q / wsum;
  const T mu = sums.m.norm();
  out.normal_sum = mu;
  out.status = MlsStatus::Ok;
  // |m| can vanish only where neighbouring normals cancel; compare with the weight mass.
  // There g is the samples' signed distances alone, and n their gradient's direction.
  if (!(mu > T(1e-12) * wsum)) {
    const Jet<T> s = signed_distances<T>(terms, sums, want_grad, want_hess);
    out.g = s.value;
    out.grad = s.grad;
    out.hess = s.hess;
    if (want_grad && s.grad.norm() > T(0)) out.n = s.grad.normalized();
    // No n(x) to measure the samples' spread along: a zero here is not taken for the
    // surface (on_true_sheet).
    out.spread = std::numeric_limits<T>::infinity();
    return out;
  }
  const Vec3<T> n = sums.m / mu;  // Eq. (3)
  out.n = n;
  Mat3<T> jn = Mat3<T>::Zero();
  if (want_grad) jn = (Mat3<T>::Identity() - n * n.transpose()) * sums.jm / mu;

  // Pass 2: g (Eq. 2) and its derivatives, blended with the signed distances where the
  // normals cancel or the samples lie about h off the plane along n (the false sheets).
  T sum_d2 = 0;
  const Jet<T> paper =
      weighted_sum<T>(terms, sums, n, jn, ReducedEnergy<T>{theta.inv_h2}, want_grad, want_hess, &sum_d2);
  Jet<T> g = paper;
  out.spread = sum_d2 * theta.inv_h2 / wsum;
  if (needs_blend<T>(sums, mu, sum_d2, theta.inv_h2)) {
    const T h2 = T(1) / theta.inv_h2;
    const Jet<T> alpha = paper_share<T>(terms, sums, n, jn, h2, want_grad, want_hess);
    if (alpha.value < T(1)) g = blend<T>(alpha, paper, signed_distances<T>(terms, sums, want_grad, want_hess));
  }
  out.g = g.value;
  out.grad = g.grad;
  out.hess = g.hess;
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
