#pragma once
// The quintic smoothstep S(t) = t³ (10 − 15 t + 6 t²) on [0, 1], with S' and S'' in t:
// 0 → 1 with first and second derivatives 0 at both ends, so anything built from it stays
// C². The kernel's taper (mls_kernel.hpp) and the blends and one-sided weights of
// mls_evaluate.cpp (through jet.hpp) use it. t is dimensionless.
namespace mlslice {

template <class T>
struct QuinticStep {
  T s, ds, d2s;
};

template <class T>
QuinticStep<T> quintic_step(T t) {
  const T t2 = t * t;
  return {t2 * t * (T(10) - T(15) * t + T(6) * t2), T(30) * t2 * (T(1) - t) * (T(1) - t),
          T(60) * t * (T(1) - t) * (T(1) - T(2) * t)};
}

}  // namespace mlslice
