#pragma once
// g(x) of Eq. (2), with n(x) of Eq. (3), and its exact gradient and Hessian, evaluated
// over a given neighbour set. This is the arithmetic kernel of MlsSurface; it is a
// template so that the derivative tests can run it in long double.
//
// Thin sheets (departure from the paper; docs/mls-surface.md, "Thin sheets").
// Inside a fin or a gap thinner than the kernel the two faces' opposite normals cancel
// in Eq. (3): n(x) flips on the mid-plane and g, odd in n, flips with it, so the paper's
// g has a zero sheet there that is no surface, and a fin thinner than about 0.6 h has
// no zeros on its faces at all. Across a gap 2–3 h wide the faces' false sheets meet
// (f(d) of Eq. 2 is negative beyond d = h) where the centroid lies on the mid-plane, so
// on_true_sheet accepts them: a pocket of "inside" in the air. Where the normals'
// agreement a = |Σ θ_i v_i| / Σ θ_i falls below kAgreementFull, or the samples' mean
// square distance along n, u = Σ θ_i d_i² / (Σ θ_i h²), rises above kSpreadFull, g is
// blended (quintic smoothsteps, so g stays C² and its derivatives exact) towards
// g_s = Σ 2 θ_i (x − q_i)·v_i, each sample's own signed distance weighted: it needs no
// n(x), is negative inside a fin and positive inside a gap, has no false sheet, and
// equals the paper's g to first order on a flat face.
// Where a ≥ kAgreementFull and u ≤ kSpreadFull (on the surface of smooth parts, flat
// faces, edges and corners) g is the paper's, bit for bit.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mls_kernel.hpp"

namespace mlslice {

enum class MlsOrder { Value, Gradient, Hessian };

// The blend's ends, in a = |Σ θ_i v_i| / Σ θ_i. A 90° edge has a = 0.71 and a cube's corner
// 0.58 (the mean of two or three orthogonal unit normals), so the paper's g is kept there;
// on the mid-plane of the corpus heat sink's fins a is 0.01–0.1 (measured,
// docs/mls-surface.md), where g is g_s alone.
constexpr double kAgreementNone = 0.1;
constexpr double kAgreementFull = 0.3;
// The blend's ends in u. On a flat face u ≈ 0; at 400 samples of each of four corpus
// parts (chamfers, stairs, a cube less a sphere, the heat sink) u was at most 0.44; on a
// false sheet (every sample about h off along n) and across a gap 2 h wide or more u ≥ 1.
// With the blend from 0.5 to 0.9 instead, a contour of the box fixture ran 2.9 h off its
// side (tests/core/slicer_test.cpp, sharp-edged shapes).
constexpr double kSpreadFull = 0.7;
constexpr double kSpreadNone = 1.0;

enum class MlsStatus {
  Ok,
  NoNeighbours,  // no sample within the cutoff radius: g is undefined there
  NoNormal,      // Σ θ_i v_i vanishes: n(x) undefined (no longer returned by evaluate_mls, which uses g_s there)
};

const char* to_string(MlsStatus status);

template <class T>
struct MlsLocal {
  using Vec3 = Eigen::Matrix<T, 3, 1>;
  using Mat3 = Eigen::Matrix<T, 3, 3>;
  MlsStatus status = MlsStatus::NoNeighbours;
  T g = 0;                       // Eq. (2)
  Vec3 grad = Vec3::Zero();      // ∇g       (order >= Gradient)
  Mat3 hess = Mat3::Zero();      // H(g)     (order == Hessian)
  Vec3 n = Vec3::Zero();         // n(x), Eq. (3)
  Vec3 centroid = Vec3::Zero();  // Σ θ_i q_i / Σ θ_i
  T weight_sum = 0;              // Σ θ_i
  T normal_sum = 0;              // |Σ θ_i v_i|: weight_sum where all normals agree, ~0 where they cancel
  T spread = 0;                  // u = Σ θ_i d_i² / (Σ θ_i h²): ≈ 0 on a face, ≥ 1 on a false sheet
  int neighbours = 0;            // samples with θ_i > 0
};

// True for a zero of g on the surface, false for the false zero sheet about h away
// (f(d) = 2d(1 - d²/h²) also vanishes at d = ±h). The test is the distance to the
// weighted-centroid plane, which is ~h on the false sheet and ~κh² on the surface. (The
// sign of n·∇g, an energy minimum along n, tells the same on smooth parts but fails next
// to sharp edges, where n(x) and ∇g part: measured on the box's vertical edges.)
//
// The blend towards g_s (above) can move the false sheet to where the paper's g turns
// negative before the blend is complete (outside convex edges, where the samples' mean
// distance along n is below 0.5 h but their spread is not): a zero where u > kSpreadFull
// is not taken for the surface either.
template <class T>
bool on_true_sheet(const MlsLocal<T>& e, const Eigen::Matrix<T, 3, 1>& x, double h) {
  return e.status == MlsStatus::Ok && std::abs((x - e.centroid).dot(e.n)) < T(0.5 * h) && e.spread <= T(kSpreadFull);
}

// Evaluates at x using the samples `neighbours` (indices into points/normals). Samples
// beyond the kernel's cutoff contribute nothing, so any superset of the true neighbour
// set gives the same value.
template <class T>
MlsLocal<T> evaluate_mls(const Eigen::Matrix<T, 3, 1>& x, const std::vector<std::uint32_t>& neighbours,
                         const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                         const MlsKernel& kernel, MlsOrder order);

}  // namespace mlslice
