#pragma once
// The weight θ(x, q) of Eq. (3)-(4) as a function of s = |x - q|^2.
//
// Departure from the paper: the paper uses the plain Gaussian exp(-s/h^2), which never
// reaches zero; any finite neighbourhood then truncates it and makes g(x) jump where a
// sample crosses the cutoff (measured: jumps of up to 1.7 relative, docs/mls-surface.md,
// "Measured facts"). We multiply the Gaussian by a quintic smoothstep taper in s that
// falls from 1 at r = taper_start (2.5 h) to 0 at r = cutoff (3 h). The taper's first and
// second derivatives vanish at both ends, so θ, and with it g, ∇g and H(g), are continuous
// (g is C²). Inside 2.5 h the weight is exactly the paper's Gaussian; the taper only
// touches weights below exp(-6.25) = 0.19 % of the peak.
#include <cmath>

#include "core/quintic_step.hpp"

namespace mlslice {

template <class T>
struct KernelValue {
  T theta{0};    // θ(s)
  T dtheta{0};   // dθ/ds
  T d2theta{0};  // d²θ/ds²
};

// The kernel's constants, derived once per evaluation rather than per sample.
template <class T>
struct KernelConstants {
  T inv_h2, s_start, s_end, inv_w;
  KernelValue<T> operator()(T s) const;
};

struct MlsKernel {
  double h = 1.0;
  double taper_start_factor = 2.5;  // taper from 2.5 h ...
  double cutoff_factor = 3.0;       // ... to 3 h

  double cutoff() const { return cutoff_factor * h; }
  double taper_start() const { return taper_start_factor * h; }

  template <class T>
  KernelConstants<T> constants() const {
    const T hh = T(h) * T(h);
    const T s_start = T(taper_start()) * T(taper_start());
    const T s_end = T(cutoff()) * T(cutoff());
    return {T(1) / hh, s_start, s_end, T(1) / (s_end - s_start)};
  }

  template <class T>
  KernelValue<T> evaluate(T s) const {
    return constants<T>()(s);
  }
};

template <class T>
KernelValue<T> KernelConstants<T>::operator()(T s) const {
  KernelValue<T> k;
  if (s >= s_end) return k;
  const T gauss = std::exp(-s * inv_h2);
  const T dg = -gauss * inv_h2;
  const T d2g = -dg * inv_h2;
  if (s <= s_start) {
    k.theta = gauss;
    k.dtheta = dg;
    k.d2theta = d2g;
    return k;
  }
  // τ = 1 − S(t), t = (s − s_start) / (s_end − s_start).
  const QuinticStep<T> step = quintic_step((s - s_start) * inv_w);
  const T tau = T(1) - step.s;
  const T dtau = -step.ds * inv_w;
  const T d2tau = -step.d2s * inv_w * inv_w;
  k.theta = gauss * tau;
  k.dtheta = dg * tau + gauss * dtau;
  k.d2theta = d2g * tau + T(2) * dg * dtau + gauss * d2tau;
  return k;
}

}  // namespace mlslice
