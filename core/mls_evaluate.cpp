// Derivation (r_i = x − q_i, s_i = |r_i|², σ_i = r_i·v_i, θ' = dθ/ds):
//
//   w_i, the weight of sample i: the paper's θ_i = θ(s_i) of Eq. (3)–(4), or θ_i ψ_i where
//   the one-sided weights are at work (mls_evaluate.hpp, "Thin sheets"), with
//   ∇θ_i = 2 θ'_i r_i,  H(θ_i) = 4 θ''_i r_i r_iᵀ + 2 θ'_i I, and ψ_i's by the product rule.
//
//   m = Σ w_i v_i,  n = m / |m|                                        Eq. (3)
//   Eq. (2) with Eq. (4): ∂e/∂y|_{y=x} = Σ 2 d_i w_i n + d_i² ∇w_i, d_i = r_i·n.
//   For the Gaussian ∇θ_i = −2 r_i θ_i / h², so with |n| = 1
//   g = nᵀ ∂e/∂y = Σ w_i f(d_i),  f(d) = 2d (1 − d²/h²).                 Eq. (2)
//   We keep this reduced form with the tapered θ (mls_kernel.hpp); with w_i = θ_i it
//   equals Eq. (2) wherever all samples lie inside 2.5 h. Where some ψ_i < 1, ∇w_i is no
//   longer −2 r_i w_i / h², and g is defined as Σ w_i f(d_i), the same form.
//
//   J_m = Σ v_i ∇w_iᵀ,  H(m_k) = Σ v_ik H(w_i),  J_n = (I − n nᵀ) J_m / |m|
//   ∇d_i = n + J_nᵀ r_i,  H(d_i) = J_n + J_nᵀ + T(r_i),  T(u)_ab = Σ_k u_k ∂_a∂_b n_k
//   For F = Σ w_i F(d_i) (F = f gives g):
//   ∇F = Σ F_i ∇w_i + w_i F'_i ∇d_i = a + b n + J_nᵀ c
//        a = Σ F_i ∇w_i,  b = Σ w_i F'_i,  c = Σ w_i F'_i r_i
//   H(F) = Σ F_i H(w_i) + F'_i (∇w_i ∇d_iᵀ + ∇d_i ∇w_iᵀ) + w_i F''_i ∇d_i ∇d_iᵀ
//          + w_i F'_i H(d_i)
//   and T(c) = H(c·n) with c held fixed, from n = m/|m| (see hessian_of_projection).
//
// Departure from the paper, where the normals cancel or the samples spread about h along n
// (mls_evaluate.hpp, "Thin sheets"):
//   a = |m| / W, W = Σ w_i,  u = (Σ w_i d_i²) / (W h²) (the weighted sum above with F = d²),
//   g_s = Σ 2 w_i σ_i,  α = S((a − a_lo)/(a_hi − a_lo)) · (1 − S((u − u_lo)/(u_hi − u_lo)))
//   g = α g_AK + (1 − α) g_s, S the quintic smoothstep, so g stays C²; the derivatives of u
//   and α follow by the quotient and product rules (Jet below).
//   ∇g_s = 2m + Σ 2 σ_i ∇w_i,  H(g_s) = 2 (J_m + J_mᵀ) + Σ 2 σ_i H(w_i)
//   ∇|m| = J_mᵀ n,  H(|m|) = (Σ_k m_k H(m_k) + J_mᵀ J_m) / |m| − ∇|m| ∇|m|ᵀ / |m|
//   ∇a = ∇|m| / W − a ∇W / W
//   H(a) = (H(|m|) − ∇a ∇Wᵀ − ∇W ∇aᵀ − a H(W)) / W
//   ∇g = α ∇g_AK + (1 − α) ∇g_s + (g_AK − g_s) ∇α
//   H(g) = α H_AK + (1 − α) H_s + Δ∇ ∇αᵀ + ∇α Δ∇ᵀ + (g_AK − g_s) H(α),  Δ∇ = ∇g_AK − ∇g_s
//
// One-sided weights (departure, mls_evaluate.hpp): ψ_i = 1 − (1 − b(σ_i)) χ_i, b rising
// from 0 at σ = −kBehindNone h to 1 at σ = −kBehindFull h, χ_i = S of the opposition
// o_i = −v_i·m_f / W₀, m_f = Σ θ_j φ(σ_j) v_j, W₀ = Σ θ_j, φ rising from 0 at
// σ = −kFrontStart h to 1 at σ = 0; for a function s(σ_i): ∇s = s' v_i, H(s) = s'' v_i v_iᵀ.
// Where every χ_i is 0 (o_i ≤ kOpposedNone for each sample x lies that far behind) ψ ≡ 1
// with zero derivatives, and the paper's θ_i are used as they are.
#include "core/mls_evaluate.hpp"

#include <algorithm>
#include <limits>

#include "core/jet.hpp"

namespace mlslice {

const char* to_string(MlsStatus status) {
  switch (status) {
    case MlsStatus::Ok:
      return "ok";
    case MlsStatus::NoNeighbours:
      return "no sample within the cutoff radius";
  }
  return "unknown";
}

namespace {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// One neighbour with the paper's weight θ_i: r = x − q, v, σ = r·v and the kernel's
// values, from which ∇θ_i and H(θ_i) follow (two scalars instead of a 3 × 3 matrix).
template <class T>
struct KernelTerm {
  Vec3<T> r, v;
  T sigma;
  KernelValue<T> k;
  T weight() const { return k.theta; }
  Vec3<T> grad() const { return (T(2) * k.dtheta) * r; }
  // acc += s H(θ_i)
  void add_hess(Mat3<T>& acc, T s) const {
    acc.noalias() += (T(4) * s * k.d2theta) * r * r.transpose();
    acc.diagonal().array() += T(2) * s * k.dtheta;
  }
};

// One neighbour with the one-sided weight θ_i ψ_i and its derivatives.
template <class T>
struct OneSidedTerm {
  Vec3<T> r, v;
  T sigma;
  Jet<T> w;
  T weight() const { return w.value; }
  const Vec3<T>& grad() const { return w.grad; }
  void add_hess(Mat3<T>& acc, T s) const { acc.noalias() += s * w.hess; }
};

// m = Σ w_i v_i (Eq. 3) with J_m and H(m_k), for the weights w_i with ∇w_i and H(w_i);
// the paper's normal sums and the one-sided weights' front sums both accumulate it.
template <class T>
struct WeightedNormals {
  Vec3<T> m = Vec3<T>::Zero();
  Mat3<T> jm = Mat3<T>::Zero();                                         // J_m = Σ v_i ∇w_iᵀ
  Mat3<T> hm[3] = {Mat3<T>::Zero(), Mat3<T>::Zero(), Mat3<T>::Zero()};  // H(m_k)

  // One sample: gw is read only when want_grad, hw only when want_hess.
  void add(const Vec3<T>& v, T w, const Vec3<T>& gw, const Mat3<T>& hw, bool want_grad, bool want_hess) {
    m += w * v;
    if (want_grad) jm.noalias() += v * gw.transpose();
    if (want_hess)
      for (int c = 0; c < 3; ++c) hm[c] += v[c] * hw;
  }
};

// The sums of pass 1: m (Eq. 3), W = Σ w_i, their derivatives, and the centroid.
template <class T>
struct NormalSums : WeightedNormals<T> {
  Vec3<T> weighted_q = Vec3<T>::Zero();
  Jet<T> weight;  // W, ∇W, H(W)
};

template <class T, class Term>
NormalSums<T> normal_sums(const std::vector<Term>& terms, const Vec3<T>& x, bool want_grad, bool want_hess) {
  NormalSums<T> sums;
  for (const Term& term : terms) {
    const T w = term.weight();
    Vec3<T> gw;  // ∇w_i (want_grad)
    Mat3<T> hw;  // H(w_i) (want_hess), once for the four sums
    if (want_grad) gw = term.grad();
    if (want_hess) {
      hw.setZero();
      term.add_hess(hw, T(1));
    }
    sums.add(term.v, w, gw, hw, want_grad, want_hess);
    sums.weighted_q += w * (x - term.r);
    sums.weight.value += w;
    if (want_grad) sums.weight.grad += gw;
    if (want_hess) sums.weight.hess += hw;
  }
  return sums;
}

// Σ_k u_k M_k: the Hessian of u·m for a fixed u, given H(m_k) = M_k.
template <class T>
Mat3<T> contract(const Vec3<T>& u, const Mat3<T> (&hm)[3]) {
  return u[0] * hm[0] + u[1] * hm[1] + u[2] * hm[2];
}

// Hessian of |m(x)|.
template <class T>
Mat3<T> hessian_of_norm(const Vec3<T>& m, const Mat3<T>& jm, const Mat3<T> (&hm)[3]) {
  const T mu = m.norm();
  const Vec3<T> grad_mu = jm.transpose() * (m / mu);
  const Mat3<T> sum_m_hm = contract<T>(m, hm);
  return (sum_m_hm + jm.transpose() * jm) / mu - grad_mu * grad_mu.transpose() / mu;
}

// Hessian of φ(x) = u·n(x) for a fixed vector u, with n = m/|m|.
template <class T>
Mat3<T> hessian_of_projection(const Vec3<T>& u, const Vec3<T>& m, const Mat3<T>& jm, const Mat3<T> (&hm)[3]) {
  const T mu = m.norm();
  const T alpha = u.dot(m);
  const Vec3<T> n = m / mu;
  const Vec3<T> grad_alpha = jm.transpose() * u;
  const Vec3<T> grad_mu = jm.transpose() * n;
  const Mat3<T> h_alpha = contract<T>(u, hm);
  const Mat3<T> h_mu = hessian_of_norm<T>(m, jm, hm);
  return h_alpha / mu - (grad_alpha * grad_mu.transpose() + grad_mu * grad_alpha.transpose()) / (mu * mu) +
         T(2) * alpha * grad_mu * grad_mu.transpose() / (mu * mu * mu) - alpha * h_mu / (mu * mu);
}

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

// Σ w_i F(d_i), d_i = r_i·n(x), and its derivatives, with n = m/|m| and J_n; F gives
// F(d), F'(d), F''(d). With the reduced energy this is g of Eq. (2). Σ w_i d_i² is added
// to *sum_d2 when given (the same pass, for needs_blend).
template <class T, class Term, class F>
Jet<T> weighted_sum(const std::vector<Term>& terms, const NormalSums<T>& sums, const Vec3<T>& n, const Mat3<T>& jn,
                    const F& fun, bool want_grad, bool want_hess, T* sum_d2 = nullptr) {
  T b = 0, c2 = 0;
  Vec3<T> a = Vec3<T>::Zero(), c = Vec3<T>::Zero(), p = Vec3<T>::Zero(), qv = Vec3<T>::Zero();
  Mat3<T> pm = Mat3<T>::Zero(), qm = Mat3<T>::Zero(), fh = Mat3<T>::Zero();
  Jet<T> out;
  for (const Term& term : terms) {
    const Vec3<T>& r = term.r;
    const T w = term.weight();
    T f, f1, f2;
    const T d = r.dot(n);
    fun(d, f, f1, f2);
    out.value += w * f;
    if (sum_d2) *sum_d2 += w * d * d;
    if (!want_grad) continue;
    const Vec3<T> gw = term.grad();
    a += f * gw;
    b += w * f1;
    c += (w * f1) * r;
    if (!want_hess) continue;
    term.add_hess(fh, f);
    p += f1 * gw;
    pm.noalias() += (f1 * gw) * r.transpose();
    c2 += w * f2;
    qv += (w * f2) * r;
    qm.noalias() += ((w * f2) * r) * r.transpose();
  }
  if (want_grad) out.grad = a + b * n + jn.transpose() * c;
  if (want_hess) {
    Mat3<T> hs = fh;
    const Mat3<T> cross = p * n.transpose() + pm * jn;  // Σ F' ∇w ∇dᵀ
    hs += cross + cross.transpose();
    const Vec3<T> jq = jn.transpose() * qv;
    hs += c2 * n * n.transpose() + n * jq.transpose() + jq * n.transpose() + jn.transpose() * qm * jn;
    hs += b * (jn + jn.transpose()) + hessian_of_projection<T>(c, sums.m, sums.jm, sums.hm);
    out.hess = T(0.5) * (hs + hs.transpose());  // symmetric up to rounding
  }
  return out;
}

// g_s = Σ 2 w_i σ_i, each sample's own signed distance weighted: it needs no n(x), so it
// does not flip where the normals cancel.
template <class T, class Term>
Jet<T> signed_distances(const std::vector<Term>& terms, const NormalSums<T>& sums, bool want_grad, bool want_hess) {
  Jet<T> out;
  for (const Term& term : terms) {
    out.value += T(2) * term.weight() * term.sigma;
    if (want_grad) out.grad += (T(2) * term.sigma) * term.grad();
    if (want_hess) term.add_hess(out.hess, T(2) * term.sigma);
  }
  if (want_grad) out.grad += T(2) * sums.m;
  if (want_hess) out.hess += T(2) * (sums.jm + sums.jm.transpose());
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
// square distance u = Σ w_i d_i² / (W h²) ramped down from kSpreadFull to kSpreadNone.
template <class T, class Term>
Jet<T> paper_share(const std::vector<Term>& terms, const NormalSums<T>& sums, const Vec3<T>& n, const Mat3<T>& jn, T h2,
                   bool want_grad, bool want_hess) {
  const T mu = sums.m.norm();
  Jet<T> norm;
  norm.value = mu;
  if (want_grad) norm.grad = sums.jm.transpose() * n;
  if (want_hess) norm.hess = hessian_of_norm<T>(sums.m, sums.jm, sums.hm);
  const Want want{want_grad, want_hess};
  const Jet<T> agreement = smoothstep<T>(quotient<T>(norm, sums.weight, want), kAgreementNone, kAgreementFull, want);
  Jet<T> spread =
      quotient<T>(weighted_sum<T>(terms, sums, n, jn, Squared<T>{}, want_grad, want_hess), sums.weight, want);
  spread.value /= h2;
  spread.grad /= h2;
  spread.hess /= h2;
  return product<T>(agreement, complement<T>(smoothstep<T>(spread, kSpreadFull, kSpreadNone, want)), want);
}

// s(σ), σ = (x − q)·v, as a function of x: ∇ = s' v, H = s'' v vᵀ; s rises from 0 at
// σ = lo to 1 at σ = hi.
template <class T>
Jet<T> sigma_step(T sigma, T lo, T hi, const Vec3<T>& v, bool want_grad, bool want_hess) {
  Jet<T> out;
  if (sigma >= hi) out.value = T(1);
  if (sigma <= lo || sigma >= hi) return out;
  const T width = hi - lo;
  const QuinticStep<T> step = quintic_step((sigma - lo) / width);
  out.value = step.s;
  if (want_grad) out.grad = (step.ds / width) * v;
  if (want_hess) out.hess = (step.d2s / (width * width)) * v * v.transpose();
  return out;
}

// The two tests that lower a sample's weight, shared by needs_one_sided and
// one_sided_weight: x lies over kBehindFull h behind the sample's tangent plane, and the
// sample's normal opposes those of the samples x lies in front of, o = −v·m_f / W₀, by
// more than kOpposedNone. Where either fails ψ = 1 with zero derivatives (the steps' flat
// ends).
template <class T>
bool far_behind(T sigma, T h) {
  return sigma < -T(kBehindFull) * h;
}

template <class T>
bool opposed(const Vec3<T>& v, const Vec3<T>& front, T weight) {
  return -v.dot(front) / weight > T(kOpposedNone);
}

// θ_i as a jet.
template <class T>
Jet<T> kernel_jet(const KernelTerm<T>& term, bool want_grad, bool want_hess) {
  Jet<T> out;
  out.value = term.weight();
  if (want_grad) out.grad = term.grad();
  if (want_hess) term.add_hess(out.hess, T(1));
  return out;
}

// The normals of the samples x lies in front of, m_f = Σ θ_j φ(σ_j) v_j, and W₀ = Σ θ_j.
template <class T>
struct FrontSums : WeightedNormals<T> {
  Jet<T> weight;
};

// thetas[i]: θ_i of terms[i] as a jet.
template <class T>
FrontSums<T> front_sums(const std::vector<KernelTerm<T>>& terms, const std::vector<Jet<T>>& thetas, T h, bool want_grad,
                        bool want_hess) {
  FrontSums<T> out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const KernelTerm<T>& term = terms[i];
    const Jet<T>& theta = thetas[i];
    out.weight.value += theta.value;
    if (want_grad) out.weight.grad += theta.grad;
    if (want_hess) out.weight.hess += theta.hess;
    const Jet<T> phi = sigma_step<T>(term.sigma, -T(kFrontStart) * h, T(0), term.v, want_grad, want_hess);
    if (phi.value == T(0)) continue;
    const Jet<T> w = term.sigma >= T(0) ? theta : product<T>(theta, phi, {want_grad, want_hess});  // φ = 1 at σ ≥ 0
    out.add(term.v, w.value, w.grad, w.hess, want_grad, want_hess);
  }
  return out;
}

// Whether some ψ_i is below 1 at x: a sample x lies more than kBehindFull h behind whose
// normal opposes m_f by more than kOpposedNone. Values only, so that everywhere else the
// paper's θ_i are used at the paper's cost.
template <class T>
bool needs_one_sided(const std::vector<KernelTerm<T>>& terms, T h) {
  if (std::none_of(terms.begin(), terms.end(), [&](const KernelTerm<T>& t) { return far_behind<T>(t.sigma, h); }))
    return false;
  Vec3<T> front = Vec3<T>::Zero();
  T weight = 0;
  for (const KernelTerm<T>& term : terms) {
    weight += term.k.theta;
    if (term.sigma >= T(0)) {
      front += term.k.theta * term.v;  // φ = 1
    } else if (term.sigma > -T(kFrontStart) * h) {
      const T phi = sigma_step<T>(term.sigma, -T(kFrontStart) * h, T(0), term.v, false, false).value;
      front += (term.k.theta * phi) * term.v;
    }
  }
  return std::any_of(terms.begin(), terms.end(), [&](const KernelTerm<T>& t) {
    return far_behind<T>(t.sigma, h) && opposed<T>(t.v, front, weight);
  });
}

// w_i = θ_i ψ_i, ψ_i = 1 − (1 − b(σ_i)) χ_i (the derivation above).
template <class T>
Jet<T> one_sided_weight(const KernelTerm<T>& term, const Jet<T>& theta, const FrontSums<T>& front, T h, bool want_grad,
                        bool want_hess) {
  if (!far_behind<T>(term.sigma, h) || !opposed<T>(term.v, front.m, front.weight.value)) return theta;
  Jet<T> opposition;
  opposition.value = -term.v.dot(front.m);
  if (want_grad) opposition.grad = -(front.jm.transpose() * term.v);
  if (want_hess) opposition.hess = -contract<T>(term.v, front.hm);
  const Want want{want_grad, want_hess};
  const Jet<T> o = quotient<T>(opposition, front.weight, want);
  const Jet<T> b = sigma_step<T>(term.sigma, -T(kBehindNone) * h, -T(kBehindFull) * h, term.v, want_grad, want_hess);
  const Jet<T> chi = smoothstep<T>(o, kOpposedNone, kOpposedFull, want);
  return product<T>(theta, complement<T>(product<T>(complement<T>(b), chi, want)), want);
}

template <class T>
void one_sided_terms(const std::vector<KernelTerm<T>>& terms, T h, bool want_grad, bool want_hess,
                     std::vector<OneSidedTerm<T>>& out) {
  out.clear();
  thread_local std::vector<Jet<T>> thetas;
  thetas.clear();
  for (const KernelTerm<T>& term : terms) thetas.push_back(kernel_jet<T>(term, want_grad, want_hess));
  const FrontSums<T> front = front_sums<T>(terms, thetas, h, want_grad, want_hess);
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Jet<T> w = one_sided_weight<T>(terms[i], thetas[i], front, h, want_grad, want_hess);
    if (w.value > T(0)) out.push_back({terms[i].r, terms[i].v, terms[i].sigma, w});
  }
}

// Passes 1 and 2 over terms with their weights: m, n (Eq. 3), g (Eq. 2) and the blend.
template <class T, class Term>
void evaluate_terms(const std::vector<Term>& terms, const Vec3<T>& x, T inv_h2, bool want_grad, bool want_hess,
                    MlsLocal<T>& out) {
  out.neighbours = static_cast<int>(terms.size());
  if (terms.empty()) {
    out.status = MlsStatus::NoNeighbours;
    return;
  }
  const NormalSums<T> sums = normal_sums<T>(terms, x, want_grad, want_hess);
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
    return;
  }
  const Vec3<T> n = sums.m / mu;  // Eq. (3)
  out.n = n;
  Mat3<T> jn = Mat3<T>::Zero();
  if (want_grad) jn = (Mat3<T>::Identity() - n * n.transpose()) * sums.jm / mu;

  // Pass 2: g (Eq. 2) and its derivatives, blended with the signed distances where the
  // normals cancel or the samples lie about h off the plane along n (the false sheets).
  T sum_d2 = 0;
  const Jet<T> paper = weighted_sum<T>(terms, sums, n, jn, ReducedEnergy<T>{inv_h2}, want_grad, want_hess, &sum_d2);
  Jet<T> g = paper;
  out.spread = sum_d2 * inv_h2 / wsum;
  if (needs_blend<T>(sums, mu, sum_d2, inv_h2)) {
    const Jet<T> alpha = paper_share<T>(terms, sums, n, jn, T(1) / inv_h2, want_grad, want_hess);
    if (alpha.value < T(1)) g = blend<T>(alpha, paper, signed_distances<T>(terms, sums, want_grad, want_hess));
  }
  out.g = g.value;
  out.grad = g.grad;
  out.hess = g.hess;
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

  // Each neighbour's kernel values, kept for the passes, so each costs one exponential.
  thread_local std::vector<KernelTerm<T>> terms;
  terms.clear();
  for (std::uint32_t i : neighbours) {
    const Vec3<T> r = x - points[i].cast<T>();
    const KernelValue<T> k = theta(r.squaredNorm());
    if (k.theta == T(0)) continue;
    const Vec3<T> v = normals[i].cast<T>();
    terms.push_back({r, v, r.dot(v), k});
  }
  const T h = T(kernel.h);
  if (!needs_one_sided<T>(terms, h)) {
    evaluate_terms<T>(terms, x, theta.inv_h2, want_grad, want_hess, out);
    return out;
  }
  thread_local std::vector<OneSidedTerm<T>> weighted;
  one_sided_terms<T>(terms, h, want_grad, want_hess, weighted);
  out.one_sided = true;
  evaluate_terms<T>(weighted, x, theta.inv_h2, want_grad, want_hess, out);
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
