#include "toolpath/infill_gyroid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace {

constexpr double kPi = 3.14159265358979323846;
// PrusaSlicer's FillGyroid::DensityAdjust: the surface is scaled so that its curves, about
// π / 2.44 = 1.29 line spacings apart and longer than straight lines by their waves, lay
// about as much material per area as rectilinear lines at the same density.
constexpr double kDensityAdjust = 2.44;
// PrusaSlicer's FillGyroid::CorrectionAngle: its default fill angle of 45° leaves the surface
// unturned.
constexpr double kCorrectionAngleDeg = -45.0;
// mm between a chord of the polyline and the curve: PrusaSlicer's default gcode_resolution,
// the distance to which it simplifies every path before writing G-code.
constexpr double kChordTolerance = 0.0125;
// Seed samples per period of a curve before refining: a curve's bends span about a quarter
// period, so a midpoint test on a sixteenth of a period cannot step over one.
constexpr int kSeedsPerPeriod = 16;
// Halvings of a seed interval at most (down to 2π / 16 / 2^16 units): bounds the work at the
// curves' steep points where neighbouring curves touch (layers with |sin z| = |cos z|).
constexpr int kMaxRefineDepth = 16;
// Pieces shorter than this many spacings are dropped (PrusaSlicer's 0.8): bits cut off where
// a curve grazes the boundary, too short to print as a line.
constexpr double kMinPieceSpacings = 0.8;

// The cut of the surface by the plane z, in surface units. With |cos z| >= |sin z| every
// curve is a graph v(u) over u = x (v = y), else over u = y (v = x); in both cases the curves
// are v = across(u, ±1) + 2πk for every integer k, each 2π-periodic in u. The two forms
// meet where |sin z| = |cos z| (the curves touch there), so layers change smoothly.
struct GyroidSection {
  double sz = 0.0, cz = 1.0;
  bool along_x = true;

  // The equation solved for v: A cos v + B sin v = C, that is R cos(v - θ) = C.
  double across(double u, int branch) const {
    double a, b, c, theta;
    if (along_x) {  // sin x cos y + cos z sin y = -sin z cos x; |B| >= 1/√2
      a = std::sin(u), b = cz, c = -sz * std::cos(u);
      theta = std::atan2(b, a);
    } else {  // sin z cos x + cos y sin x = -cos z sin y; |A| >= 1/√2
      a = sz, b = std::cos(u), c = -cz * std::sin(u);
      // Continuous in u: atan2's cut is kept away from the side where A lies.
      theta = a > 0 ? std::atan2(b, a) : kPi + std::atan2(-b, -a);
    }
    const double r = std::hypot(a, b);  // >= 1/√2 in both forms
    return theta + branch * std::acos(std::clamp(c / r, -1.0, 1.0));
  }
};

GyroidSection section_at(double z_units) {
  GyroidSection s;
  s.sz = std::sin(z_units);
  s.cz = std::cos(z_units);
  s.along_x = std::abs(s.cz) >= std::abs(s.sz);
  return s;
}

double distance_to_chord(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double t = e.squaredNorm() > 0 ? std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * e - q).norm();
}

// Appends the points after `a` up to `b` of branch v(u), halving intervals whose midpoint
// is more than `tolerance` (units) off the chord.
void refine(const GyroidSection& s, int branch, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tolerance,
            int depth, std::vector<Eigen::Vector2d>& out) {
  const double um = 0.5 * (a.x() + b.x());
  const Eigen::Vector2d mid(um, s.across(um, branch));
  if (depth < kMaxRefineDepth && distance_to_chord(mid, a, b) > tolerance) {
    refine(s, branch, a, mid, tolerance, depth + 1, out);
    refine(s, branch, mid, b, tolerance, depth + 1, out);
    return;
  }
  out.push_back(b);
}

// One period u in [0, 2π] of a branch, points (u, v) in surface units.
std::vector<Eigen::Vector2d> one_period(const GyroidSection& s, int branch, double tolerance) {
  std::vector<Eigen::Vector2d> pts{{0.0, s.across(0.0, branch)}};
  for (int i = 1; i <= kSeedsPerPeriod; ++i) {
    // The last seed is the first one a period on: the same v to the last bit.
    const double u = 2.0 * kPi * i / kSeedsPerPeriod;
    const Eigen::Vector2d next(u, i == kSeedsPerPeriod ? pts.front().y() : s.across(u, branch));
    refine(s, branch, pts.back(), next, tolerance, 0, pts);
  }
  return pts;
}

// The curves of a layer that reach across [vlo, vhi] (surface units): one period of each
// branch, and the (branch, k) of every curve, in order across.
struct GyroidCurves {
  std::vector<Eigen::Vector2d> period[2];  // branch +1, branch -1
  std::vector<std::pair<int, long>> order;
};

GyroidCurves curves_across(const GyroidSection& section, double tolerance, double vlo, double vhi) {
  GyroidCurves out;
  std::vector<std::pair<double, std::pair<int, long>>> keyed;  // by the curve's mean v
  for (int b = 0; b < 2; ++b) {
    out.period[b] = one_period(section, b == 0 ? 1 : -1, tolerance);
    double vmin = INFINITY, vmax = -INFINITY, vsum = 0.0;
    for (const Eigen::Vector2d& q : out.period[b])
      vmin = std::min(vmin, q.y()), vmax = std::max(vmax, q.y()), vsum += q.y();
    const double vmean = vsum / static_cast<double>(out.period[b].size());
    for (long k = static_cast<long>(std::ceil((vlo - vmax) / (2.0 * kPi)));
         2.0 * kPi * static_cast<double>(k) + vmin <= vhi; ++k)
      keyed.push_back({2.0 * kPi * static_cast<double>(k) + vmean, {b, k}});
  }
  std::sort(keyed.begin(), keyed.end());
  for (const auto& c : keyed) out.order.push_back(c.second);
  return out;
}

// Surface units (u, v) and the bed (mm): swap to (x, y) of the turned frame, scale, turn.
struct GyroidFrame {
  double scale = 1.0, cos_t = 1.0, sin_t = 0.0;
  bool along_x = true;

  Eigen::Vector2d to_bed(const Eigen::Vector2d& uv) const {
    const Eigen::Vector2d q = scale * (along_x ? uv : Eigen::Vector2d(uv.y(), uv.x()));
    return {cos_t * q.x() - sin_t * q.y(), sin_t * q.x() + cos_t * q.y()};
  }
  Eigen::Vector2d to_units(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = Eigen::Vector2d(cos_t * p.x() + sin_t * p.y(), -sin_t * p.x() + cos_t * p.y()) / scale;
    return along_x ? q : Eigen::Vector2d(q.y(), q.x());
  }
  Eigen::Vector2d u_direction() const { return to_bed({1.0, 0.0}) / scale; }  // unit, on the bed
};

// One curve: the period template moved by 2πk across and repeated along u over [ulo, uhi].
Polyline make_curve(const std::vector<Eigen::Vector2d>& period, long k, double ulo, double uhi,
                    const GyroidFrame& frame) {
  Polyline curve;
  const double v0 = 2.0 * kPi * static_cast<double>(k);
  const long m0 = static_cast<long>(std::floor(ulo / (2.0 * kPi))),
             m1 = static_cast<long>(std::floor(uhi / (2.0 * kPi)));
  for (long m = m0; m <= m1; ++m) {
    const Eigen::Vector2d shift(2.0 * kPi * static_cast<double>(m), v0);
    for (std::size_t i = (m == m0 ? 0 : 1); i < period.size(); ++i) curve.push_back(frame.to_bed(period[i] + shift));
  }
  return curve;
}

// The pieces of one curve inside the area, in order along it, short ones dropped.
std::vector<Polyline> clip_curve(const Polyline& curve, const ExPolygons& area, const Eigen::Vector2d& along,
                                 double min_length) {
  std::vector<Polyline> pieces = clip_polylines({curve}, area);
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [&](const Polyline& l) { return length(l) < min_length; }),
               pieces.end());
  auto start = [&](const Polyline& l) { return std::min(l.front().dot(along), l.back().dot(along)); };
  std::sort(pieces.begin(), pieces.end(), [&](const Polyline& a, const Polyline& b) { return start(a) < start(b); });
  return pieces;
}

}  // namespace

double gyroid_scale(double spacing, double density) { return spacing / (kDensityAdjust * density); }

double gyroid_value(const Eigen::Vector2d& p, double z, double scale, double angle_deg) {
  const double t = (angle_deg + kCorrectionAngleDeg) * kPi / 180.0;
  const double x = (std::cos(t) * p.x() + std::sin(t) * p.y()) / scale;
  const double y = (-std::sin(t) * p.x() + std::cos(t) * p.y()) / scale, zu = z / scale;
  return std::sin(x) * std::cos(y) + std::sin(y) * std::cos(zu) + std::sin(zu) * std::cos(x);
}

std::vector<Polyline> gyroid_fill(const ExPolygons& area, const InfillParams& p) {
  const double density = std::min(p.density, 1.0);
  if (area.empty() || !(density > 0) || !(p.spacing > 0)) return {};
  // 1. The layer's section and the frame between surface units and the bed.
  const double scale = gyroid_scale(p.spacing, density);
  const GyroidSection section = section_at(p.z / scale);
  const double turn = (p.angle_deg + kCorrectionAngleDeg) * kPi / 180.0;
  const GyroidFrame frame{scale, std::cos(turn), std::sin(turn), section.along_x};
  // 2. The curves across the area's bounds (in surface units).
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const ExPolygon& e : area)
    for (const Eigen::Vector2d& q : e.outer) lo = lo.cwiseMin(frame.to_units(q)), hi = hi.cwiseMax(frame.to_units(q));
  const GyroidCurves curves = curves_across(section, kChordTolerance / scale, lo.y(), hi.y());
  // 3. Each curve along the bounds, clipped.
  std::vector<Polyline> pieces;
  for (const auto& [branch, k] : curves.order) {
    const Polyline curve = make_curve(curves.period[branch], k, lo.x(), hi.x(), frame);
    for (Polyline& l : clip_curve(curve, area, frame.u_direction(), kMinPieceSpacings * p.spacing))
      pieces.push_back(std::move(l));
  }
  // 4. Neighbouring pieces joined: up to two of the curves' mean distances (π scale) apart,
  // as rectilinear joins lines up to two spacings apart.
  return p.connect ? connect_lines(std::move(pieces), area, 2.0 * kPi * scale, kConnectorSlack * p.spacing) : pieces;
}

}  // namespace mlslice
