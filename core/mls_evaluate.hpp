#pragma once
// g(x) of Eq. (2), with n(x) of Eq. (3), and its exact gradient and Hessian, evaluated
// over a given neighbour set. This is the arithmetic kernel of MlsSurface; it is a
// template so that the derivative tests can run it in long double.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mls_kernel.hpp"

namespace mlslice {

enum class MlsOrder { Value, Gradient, Hessian };

enum class MlsStatus {
  Ok,
  NoNeighbours,  // no sample within the cutoff radius: g is undefined there
  NoNormal,      // Σ θ_i v_i vanishes (opposite normals cancel): n(x) of Eq. (3) undefined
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
  int neighbours = 0;            // samples with θ_i > 0
};

// True for a zero of g on the surface, false for the false zero sheet about h away
// (f(d) = 2d(1 - d²/h²) also vanishes at d = ±h). The test is the distance to the
// weighted-centroid plane, which is ~h on the false sheet and ~κh² on the surface. (The
// sign of n·∇g, an energy minimum along n, tells the same on smooth parts but fails next
// to sharp edges, where n(x) and ∇g part: measured on the box's vertical edges.)
template <class T>
bool on_true_sheet(const MlsLocal<T>& e, const Eigen::Matrix<T, 3, 1>& x, double h) {
  return e.status == MlsStatus::Ok && std::abs((x - e.centroid).dot(e.n)) < T(0.5 * h);
}

// Evaluates at x using the samples `neighbours` (indices into points/normals). Samples
// beyond the kernel's cutoff contribute nothing, so any superset of the true neighbour
// set gives the same value.
template <class T>
MlsLocal<T> evaluate_mls(const Eigen::Matrix<T, 3, 1>& x, const std::vector<std::uint32_t>& neighbours,
                         const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                         const MlsKernel& kernel, MlsOrder order);

}  // namespace mlslice
