#pragma once
// A scalar function of x ∈ R³ with its gradient and Hessian, and the arithmetic the MLS
// evaluation (mls_evaluate.cpp) builds its blends and one-sided weights from: quotient,
// product, 1 − j and a quintic smoothstep of a jet, each computing only the derivatives
// asked for (Want). Units are those of the function and of x (mm in mlslice).
#include <Eigen/Core>
#include <algorithm>

#include "core/quintic_step.hpp"

namespace mlslice {

// A function's value with the derivatives asked for.
template <class T>
struct Jet {
  T value = 0;
  Eigen::Matrix<T, 3, 1> grad = Eigen::Matrix<T, 3, 1>::Zero();
  Eigen::Matrix<T, 3, 3> hess = Eigen::Matrix<T, 3, 3>::Zero();
};

// The derivatives a jet carries: the order asked of evaluate_mls.
struct Want {
  bool grad, hess;
};

// Jet arithmetic: p / q, p q, and S((p − lo)/(hi − lo)) with S the quintic smoothstep,
// each with the derivatives wanted only.
template <class T>
Jet<T> quotient(const Jet<T>& p, const Jet<T>& q, Want want) {
  Jet<T> out;
  out.value = p.value / q.value;
  if (want.grad) out.grad = (p.grad - out.value * q.grad) / q.value;
  if (want.hess)
    out.hess = (p.hess - out.grad * q.grad.transpose() - q.grad * out.grad.transpose() - out.value * q.hess) / q.value;
  return out;
}

template <class T>
Jet<T> product(const Jet<T>& p, const Jet<T>& q, Want want) {
  Jet<T> out;
  out.value = p.value * q.value;
  if (want.grad) out.grad = p.value * q.grad + q.value * p.grad;
  if (want.hess)
    out.hess = p.value * q.hess + q.value * p.hess + p.grad * q.grad.transpose() + q.grad * p.grad.transpose();
  return out;
}

template <class T>
Jet<T> smoothstep(const Jet<T>& p, double lo, double hi, Want want) {
  const T width = T(hi - lo);
  const T t = std::clamp((p.value - T(lo)) / width, T(0), T(1));
  const QuinticStep<T> step = quintic_step(t);
  Jet<T> out;
  out.value = step.s;
  if (t == T(0) || t == T(1)) return out;  // flat: zero derivatives
  const T ds = step.ds / width;
  if (want.grad) out.grad = ds * p.grad;
  if (want.hess) out.hess = (step.d2s / (width * width)) * p.grad * p.grad.transpose() + ds * p.hess;
  return out;
}

// 1 − j.
template <class T>
Jet<T> complement(Jet<T> j) {
  j.value = T(1) - j.value;
  j.grad = -j.grad;
  j.hess = -j.hess;
  return j;
}

}  // namespace mlslice
