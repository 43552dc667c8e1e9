#include "core/integral_line.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/mls_projection.hpp"

namespace mlslice {

namespace {
// A line whose accepted steps the projection undoes — each moves it less than
// kStallProgress of the step taken, kStallSteps in a row — is stuck where the field
// points off the surface, and ends there. Measured on the corpus tunnelled cube (100k
// points): two lines from saddles ran the whole budget of 20000 steps, each step
// accepted and projected back, and ended 1.55 h and 0.27 h from their starts (7.6 of the
// analysis's 9.1 s of integral lines).
constexpr double kStallProgress = 0.1;
constexpr int kStallSteps = 50;
}  // namespace

std::string to_string(LineEnd end) {
  switch (end) {
    case LineEnd::Flat:
      return "levelled out";
    case LineEnd::LeftSurface:
      return "left the surface";
    case LineEnd::TooLong:
      return "ran its whole length or step budget";
    case LineEnd::ReachedHeight:
      return "reached its height";
    case LineEnd::Stalled:
      return "stalled (the projection undid its steps)";
  }
  return "ended";
}

Eigen::Vector3d restricted_gradient(const Eigen::Vector3d& d, const Eigen::Vector3d& grad_g) {
  return grad_g.cross(d.cross(grad_g)) / grad_g.squaredNorm();  // Eq. (11)
}

IntegralLine trace_integral_line(const MlsSurface& surface, const HeightFunction& f, const Eigen::Vector3d& start,
                                 bool ascending, const IntegralLineOptions& o) {
  IntegralLine line;
  const double h = surface.h();
  const double tol = o.tolerance_factor * h;
  const double max_length = o.max_length > 0 ? o.max_length : 400.0 * h;
  const double sign = ascending ? 1.0 : -1.0;
  bool failed = false;
  double slope = 0;
  // The unit field along the line, Eq. (10) reparametrised by arc length.
  auto field = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
    const MlsSample e = surface.evaluate(x, MlsOrder::Gradient);
    if (e.status != MlsStatus::Ok || !(e.grad.squaredNorm() > 0)) {
      failed = true;
      return Eigen::Vector3d::Zero();
    }
    const Eigen::Vector3d g = sign * restricted_gradient(f.d, e.grad);
    slope = g.norm();
    return slope > 0 ? Eigen::Vector3d(g / slope) : Eigen::Vector3d::Zero();
  };
  const Projection p0 = project_to_surface(surface, start);
  if (p0.status != ProjectionStatus::Converged) return line;
  Eigen::Vector3d y = p0.point;
  line.points.push_back(y);
  double step = 0.25 * h, length = 0, steepest = 0;
  int stalled = 0;
  const double min_step = 1e-2 * h;
  // Bounded work on any input: a line that has not ended after this many RKF45 attempts
  // (accepted or rejected) is reported as too long.
  for (int attempts = 0; length < max_length && attempts < o.max_attempts; ++attempts) {
    const Eigen::Vector3d k1 = field(y);
    if (failed) return line;
    // Near the start (next to the saddle or extremum it leaves) the slope is small too, but
    // rising; at the end it falls. So the line ends where the slope is small and has fallen
    // below half the steepest slope seen (a fixed length from the start is not enough: next
    // to a saddle with a small eigenvalue μ the slope stays below stop_slope for
    // stop_slope / |μ|, 0.37 mm = 3 h on the 1M-point trefoil).
    steepest = std::max(steepest, slope);
    if (slope < o.stop_slope && slope < 0.5 * steepest && length > 2.0 * h) {
      line.end = LineEnd::Flat;
      return line;
    }
    if (!(slope > 0)) {
      line.end = LineEnd::Flat;
      return line;
    }
    // Runge-Kutta-Fehlberg 4(5).
    const Eigen::Vector3d k2 = field(y + step * (k1 / 4));
    const Eigen::Vector3d k3 = field(y + step * (3.0 / 32 * k1 + 9.0 / 32 * k2));
    const Eigen::Vector3d k4 = field(y + step * (1932.0 / 2197 * k1 - 7200.0 / 2197 * k2 + 7296.0 / 2197 * k3));
    const Eigen::Vector3d k5 = field(y + step * (439.0 / 216 * k1 - 8 * k2 + 3680.0 / 513 * k3 - 845.0 / 4104 * k4));
    const Eigen::Vector3d k6 =
        field(y + step * (-8.0 / 27 * k1 + 2 * k2 - 3544.0 / 2565 * k3 + 1859.0 / 4104 * k4 - 11.0 / 40 * k5));
    if (failed) return line;
    const Eigen::Vector3d y4 = y + step * (25.0 / 216 * k1 + 1408.0 / 2565 * k3 + 2197.0 / 4104 * k4 - k5 / 5);
    const Eigen::Vector3d y5 =
        y + step * (16.0 / 135 * k1 + 6656.0 / 12825 * k3 + 28561.0 / 56430 * k4 - 9.0 / 50 * k5 + 2.0 / 55 * k6);
    const double err = (y5 - y4).norm();
    const double next = 0.9 * step * std::pow(tol / std::max(err, 1e-300), 0.2);
    if (err > tol && step > min_step) {
      step = std::max(next, min_step);
      continue;
    }
    const Projection p = project_to_surface(surface, y5);  // keep the line on the surface
    if (p.status != ProjectionStatus::Converged) return line;
    // Past the extremum the unit field turns back: the height stops growing.
    if (sign * (f(p.point) - f(y)) <= 1e-6 * step && length > 2.0 * h) {
      line.end = LineEnd::Flat;
      return line;
    }
    if (o.stop_at_height && sign * (f(p.point) - o.stop_height) >= 0) {
      const double a = f(y), b = f(p.point);
      const double t = (o.stop_height - a) / (b - a);
      line.points.push_back(y + t * (p.point - y));
      line.end = LineEnd::ReachedHeight;
      return line;
    }
    const double moved = (p.point - y).norm();
    length += moved;
    y = p.point;
    line.points.push_back(y);
    stalled = moved < kStallProgress * step ? stalled + 1 : 0;
    if (stalled >= kStallSteps) {
      line.end = LineEnd::Stalled;
      return line;
    }
    step = std::clamp(next, min_step, 0.5 * h);
  }
  line.end = LineEnd::TooLong;
  return line;
}

}  // namespace mlslice
