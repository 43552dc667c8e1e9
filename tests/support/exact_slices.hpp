#pragma once
// The exact number of contours of the analytic fixtures' horizontal slices (away from the
// critical heights), for the tests of ζ(z) and of slicing.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/analytic_shape.hpp"

namespace mlslice::test {

inline int exact_contours(ShapeKind kind, double z) {
  const double a = std::abs(z);
  switch (kind) {
    case ShapeKind::Sphere:
      return a < 10 ? 1 : 0;
    case ShapeKind::TorusFlat:
      return a < 4 ? 2 : 0;
    case ShapeKind::TorusStanding:
      return a < 6 ? 2 : a < 14 ? 1 : 0;
    case ShapeKind::DoubleTorus:
      return a > 22.5 ? 0 : (a > 7 && a < 13) ? 2 : 1;
    case ShapeKind::Box:
      return a < 6 ? 1 : 0;
    case ShapeKind::BoxWithHole:
      return a < 6 ? 2 : 0;
    case ShapeKind::TrefoilTube: {
      // The plane meets the tube's cross-section at t iff |c_z(t) - z| <= r sqrt(1 - T_z²);
      // each circular run of such t is one contour (the tube is thin for its curvature).
      const int n = 20000;
      const double pi = 3.14159265358979323846;
      std::vector<char> in(n);
      for (int i = 0; i < n; ++i) {
        const double t = 2 * pi * i / n;
        const double cz = -10 * std::sin(3 * t);
        const Eigen::Vector3d d1(std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t),
                                 -3 * std::cos(3 * t));
        const double tz = d1.z() / d1.norm();
        in[i] = std::abs(cz - z) <= 3.0 * std::sqrt(1 - tz * tz);
      }
      int runs = 0;
      for (int i = 0; i < n; ++i) runs += in[i] && !in[(i + n - 1) % n];
      if (runs == 0 && in[0]) runs = 1;
      return runs;
    }
    default:
      return -1;  // the tilted torus: no closed form used here
  }
}

}  // namespace mlslice::test
