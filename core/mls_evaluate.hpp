#pragma once
// g(x) of Eq. (2), with n(x) of Eq. (3), and its exact gradient and Hessian, evaluated
// over a given neighbour set. This is the arithmetic kernel of MlsSurface; it is a
// template so that the derivative tests can run it in long double.
//
// Thin sheets (departures from the paper; docs/mls-surface.md, "Thin sheets").
// - Inside a fin or a gap thinner than the kernel the two faces' opposite normals cancel
//   in Eq. (3): n(x) flips on the mid-plane and g, odd in n, flips with it, so the paper's
//   g has a zero sheet there that is no surface, and a fin thinner than about 0.6 h has
//   no zeros on its faces at all. Across a gap 2–3 h wide the faces' false sheets meet
//   (f(d) of Eq. 2 is negative beyond d = h) where the centroid lies on the mid-plane, so
//   on_true_sheet accepts them: a pocket of "inside" in the air. Where the normals'
//   agreement a = |Σ w_i v_i| / Σ w_i falls below kAgreementFull, or the samples' mean
//   square distance along n, u = Σ w_i d_i² / (Σ w_i h²), rises above kSpreadFull, g is
//   blended (quintic smoothsteps, so g stays C² and its derivatives exact) towards
//   g_s = Σ 2 w_i (x − q_i)·v_i, each sample's own signed distance weighted: it needs no
//   n(x), is negative inside a fin and positive inside a gap, has no false sheet, and
//   equals the paper's g to first order on a flat face.
// - One-sided weights: w_i = θ_i ψ_i. A sample whose tangent plane x lies more than
//   kBehindFull h behind (falling to 0 at kBehindNone h), and whose normal opposes those of
//   the samples x lies in front of, weighs less: just outside one face of a wall about
//   h thick or more, the other face's samples then weigh nothing, so the face's zero set
//   is its own and a gap in its sampling is not filled by the far face's "inside"
//   (measured on the corpus heat sink's fins: a sliver of inside 1 mm off a face where
//   4 samples lay within 2 mm). The opposition matters: beyond a concave edge, inside the
//   solid, a face's plane extended calls x outside while the other faces, x deep behind
//   them, are right; without it the stairs' analysis failed 10 checks.
// Where every ψ_i = 1 (no sample x lies that far behind has an opposed normal: on a flat
// face, an edge seen from outside, a convex surface, whose normals never oppose within the
// kernel's reach unless its radius is under about 1.5 h), w_i = θ_i, and
// where moreover a ≥ kAgreementFull and u ≤ kSpreadFull (the surface of smooth parts,
// flat faces, edges and corners) g is the paper's.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mls_kernel.hpp"

namespace mlslice {

enum class MlsOrder { Value, Gradient, Hessian };

// The blend's ends, in a = |Σ w_i v_i| / Σ w_i. A 90° edge has a = 0.71 and a cube's corner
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
// The one-sided weight's ends, in h behind the sample's tangent plane: beyond the noise
// (3 deviations at 0.2 % of a 150 mm diagonal are 0.9 mm; the heat sink's h at 100k
// points is 2.46 mm, 0.5 h = 1.23 mm); a sample 2 h along a sphere of radius R sees its tangent plane 2h²/R away,
// under 0.5 h for R > 4 h (and a convex surface's normals do not oppose: ψ = 1 there).
constexpr double kBehindFull = 0.5;
constexpr double kBehindNone = 1.0;
// The samples x lies in front of count from kFrontStart h behind their plane (x on a face
// lies within noise of its samples' planes).
constexpr double kFrontStart = 0.5;
// The opposition o = −v_i·Σ θ_j φ_j v_j / Σ θ_j: 0 for faces at right angles (a concave
// edge); for the far face of a wall h thick seen from its near face, 1/(1 + e⁻¹) = 0.73
// (each face's samples weigh in proportion to e^(−d²/h²), d its distance).
constexpr double kOpposedNone = 0.1;
constexpr double kOpposedFull = 0.4;

enum class MlsStatus {
  Ok,
  NoNeighbours,  // no sample within the cutoff radius: g is undefined there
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
  Vec3 centroid = Vec3::Zero();  // Σ w_i q_i / Σ w_i
  T weight_sum = 0;              // Σ w_i
  T normal_sum = 0;              // |Σ w_i v_i|: weight_sum where all normals agree, ~0 where they cancel
  T spread = 0;                  // u = Σ w_i d_i² / (Σ w_i h²): ≈ 0 on a face, ≥ 1 on a false sheet
  int neighbours = 0;            // samples with w_i > 0
  bool one_sided = false;        // some sample lay over kBehindFull h behind x with an opposed normal: ψ at work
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
