#pragma once
// The Morse function of the paper: a height function f(x) = d·x along a unit direction d
// (f(x) = z for the default d = +z). ∇f = d and H(f) = 0, which the Lagrange system
// (Eq. 5-8) and the bordered Hessian (Eq. 9) use directly.
#include <Eigen/Core>

namespace mlslice {

struct HeightFunction {
  Eigen::Vector3d d{0, 0, 1};  // unit
  double operator()(const Eigen::Vector3d& x) const { return d.dot(x); }
  // x moved along d onto the level f = height.
  Eigen::Vector3d onto(const Eigen::Vector3d& x, double height) const { return x + (height - d.dot(x)) * d; }
  // Two unit vectors completing d to a right-handed frame (u, v, d).
  void frame(Eigen::Vector3d& u, Eigen::Vector3d& v) const;
};

}  // namespace mlslice
