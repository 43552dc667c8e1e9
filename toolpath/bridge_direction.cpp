#include "toolpath/bridge_direction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace {

constexpr double kPi = 3.14159265358979323846;
// PrusaSlicer's search: a candidate every 5°, candidates closer than 1° are one.
constexpr double kCandidateStepDeg = 5.0;
constexpr double kSameDirectionDeg = 1.0;

// The direction of a segment in [0, 180) degrees.
double line_direction(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double d = std::atan2(b.y() - a.y(), b.x() - a.x()) * 180.0 / kPi;
  d = std::fmod(d + 360.0, 180.0);
  return d >= 180.0 ? 0.0 : d;
}

// What the detection measures against: the anchors, and the area the test lines are clipped to.
struct AnchorGeometry {
  ExPolygons anchors;                     // the bridge grown by a spacing, on the layer below
  ExPolygons clip_area;                   // the bridge grown by half a spacing
  std::vector<Polyline> supported_edges;  // stretches of the grown outline over the layer below
};

AnchorGeometry anchor_geometry(const ExPolygons& bridge, const ExPolygons& below, double spacing) {
  AnchorGeometry g;
  const ExPolygons grown = offset(bridge, spacing);
  g.anchors = intersection(grown, below);
  g.clip_area = offset(bridge, 0.5 * spacing);
  ExPolygons outlines;  // the layer below without its holes (PrusaSlicer clips to contours)
  for (const ExPolygon& e : below) outlines.push_back({e.outer, {}});
  std::vector<Polyline> rings;
  for (const Polygon& p : boundaries(grown)) {
    Polyline ring = p;
    ring.push_back(p.front());
    rings.push_back(std::move(ring));
  }
  g.supported_edges = clip_polylines(rings, outlines);
  return g;
}

BridgeCoverage coverage_at(const AnchorGeometry& g, double spacing, double angle_deg) {
  const double a = angle_deg * kPi / 180.0;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), nrm(-std::sin(a), std::cos(a));
  double ulo = std::numeric_limits<double>::infinity(), uhi = -ulo, vlo = ulo, vhi = -ulo;
  for (const Polygon& p : boundaries(g.anchors))
    for (const auto& q : p) {
      ulo = std::min(ulo, q.dot(dir)), uhi = std::max(uhi, q.dot(dir));
      vlo = std::min(vlo, q.dot(nrm)), vhi = std::max(vhi, q.dot(nrm));
    }
  BridgeCoverage c;
  if (!(uhi > ulo)) return c;
  // Lines across the anchors' extent, half a spacing in from its side.
  std::vector<Polyline> lines;
  for (double v = vlo + 0.5 * spacing; v <= vhi; v += spacing)
    lines.push_back({v * nrm + ulo * dir, v * nrm + uhi * dir});
  for (const Polyline& piece : clip_polylines(lines, g.clip_area)) {
    if (piece.size() < 2 || !contains(g.anchors, piece.front()) || !contains(g.anchors, piece.back())) continue;
    const double len = length(piece);
    c.anchored += len;
    c.longest = std::max(c.longest, len);
  }
  return c;
}

// Every 5°, every edge of the bridge, every supported stretch's chord; one per degree.
std::vector<double> candidate_directions(const ExPolygons& bridge, const AnchorGeometry& g) {
  std::vector<double> angles;
  for (double a = 0.0; a < 180.0; a += kCandidateStepDeg) angles.push_back(a);
  for (const Polygon& p : boundaries(bridge))
    for (std::size_t i = 0; i < p.size(); ++i) angles.push_back(line_direction(p[i], p[(i + 1) % p.size()]));
  for (const Polyline& e : g.supported_edges)
    if (e.size() >= 2 && (e.back() - e.front()).norm() > 0) angles.push_back(line_direction(e.front(), e.back()));
  std::sort(angles.begin(), angles.end());
  std::vector<double> kept;
  for (double a : angles)
    if (kept.empty() || a - kept.back() >= kSameDirectionDeg) kept.push_back(a);
  // 179.5° and 0° are the same direction.
  if (kept.size() > 1 && kept.back() - kept.front() > 180.0 - kSameDirectionDeg) kept.pop_back();
  return kept;
}

}  // namespace

BridgeCoverage bridge_coverage(const ExPolygons& bridge, const ExPolygons& below, double spacing, double angle_deg) {
  return coverage_at(anchor_geometry(bridge, below, spacing), spacing, angle_deg);
}

std::optional<double> detect_bridge_direction(const ExPolygons& bridge, const ExPolygons& below, double spacing) {
  if (bridge.empty() || !(spacing > 0)) return std::nullopt;
  const AnchorGeometry g = anchor_geometry(bridge, below, spacing);
  if (g.anchors.empty() || g.supported_edges.empty()) return std::nullopt;  // in the air: nothing to rest on
  struct Scored {
    double angle;
    BridgeCoverage c;
  };
  std::vector<Scored> scored;
  for (double a : candidate_directions(bridge, g)) {
    const BridgeCoverage c = coverage_at(g, spacing, a);
    if (c.anchored > 0) scored.push_back({a, c});
  }
  if (scored.empty()) return std::nullopt;
  // Most anchored length first (ties: the smaller angle, so the result does not depend on the sort).
  std::sort(scored.begin(), scored.end(), [](const Scored& x, const Scored& y) {
    return x.c.anchored != y.c.anchored ? x.c.anchored > y.c.anchored : x.angle < y.angle;
  });
  // Within one spacing of the current choice, the shorter longest line (a shorter span) wins.
  std::size_t best = 0;
  for (std::size_t i = 1; i < scored.size() && scored[best].c.anchored - scored[i].c.anchored < spacing; ++i)
    if (scored[i].c.longest < scored[best].c.longest) best = i;
  return scored[best].angle;
}

}  // namespace mlslice
