#pragma once
// Integral lines of the height function restricted to the MLS surface, Eq. (10)-(11),
// by the Runge-Kutta-Fehlberg 4(5) method with adaptive step; every accepted step is
// projected back onto the surface.
//
// Departure from the paper: we integrate the unit field ∇f_M / |∇f_M| (arc length)
// instead of ∇f_M itself. The curve is the same; the step control is then uniform along
// it, and the end, where |∇f_M| vanishes at a maximum or minimum, is reached in a finite
// number of steps instead of asymptotically.
#include <string>
#include <vector>

#include "core/height_function.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

struct IntegralLineOptions {
  double tolerance_factor = 1e-3;  // RKF45 local error per step, relative to h
  double stop_slope = 0.02;        // |∇f_M| below this: an extremum or a flat region is reached
  double max_length = 0.0;         // mm; 0: 400 h (callers pass a few model sizes)
  int max_attempts = 20000;        // RKF45 steps tried, accepted or not
  bool stop_at_height = false;     // end where the line reaches `stop_height`
  double stop_height = 0.0;
};

// Stalled: the projection back onto the surface undid every step for a while
// (kStallSteps in integral_line.cpp).
enum class LineEnd { Flat, LeftSurface, TooLong, ReachedHeight, Stalled };
// How a line ended, in words for a report ("levelled out", "stalled", ...).
std::string to_string(LineEnd end);

struct IntegralLine {
  LineEnd end = LineEnd::LeftSurface;
  std::vector<Eigen::Vector3d> points;  // on the surface, from the start
};

// ∇f_M of Eq. (11): ∇g × (∇f × ∇g) / |∇g|², the tangential part of ∇f = d.
Eigen::Vector3d restricted_gradient(const Eigen::Vector3d& d, const Eigen::Vector3d& grad_g);

IntegralLine trace_integral_line(const MlsSurface& surface, const HeightFunction& f, const Eigen::Vector3d& start,
                                 bool ascending, const IntegralLineOptions& options = {});

}  // namespace mlslice
