#include "toolpath/overhangs.hpp"

#include <algorithm>
#include <cmath>

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace {

// Pieces of a loop segment shorter than this (a crossing at a vertex) are dropped.
constexpr double kMinPiece = 1e-9;  // mm
// A crossing this close to a segment's end (in its parameter) still counts as on it.
constexpr double kEndSlack = 1e-9;

struct Edge {
  Eigen::Vector2d a, b, lo, hi;
};

// The boundary edges of `support` whose bounding boxes meet the box lo..hi.
std::vector<Edge> edges_near(const ExPolygons& support, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  std::vector<Edge> out;
  for (const Polygon& poly : boundaries(support))
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      const Eigen::Vector2d elo = a.cwiseMin(b), ehi = a.cwiseMax(b);
      if ((elo.array() > hi.array()).any() || (ehi.array() < lo.array()).any()) continue;
      out.push_back({a, b, elo, ehi});
    }
  return out;
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// The parameters t in [0, 1] along a→b where it meets the edges (sorted; touching included).
std::vector<double> crossings(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<Edge>& edges) {
  std::vector<double> ts;
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b), d = b - a;
  for (const Edge& e : edges) {
    if ((e.lo.array() > hi.array()).any() || (e.hi.array() < lo.array()).any()) continue;
    const Eigen::Vector2d f = e.b - e.a;
    const double den = cross(d, f);
    if (den == 0.0) continue;  // parallel: the pieces' midpoints decide
    const double t = cross(e.a - a, f) / den, u = cross(e.a - a, d) / den;
    if (t >= -kEndSlack && t <= 1.0 + kEndSlack && u >= -kEndSlack && u <= 1.0 + kEndSlack)
      ts.push_back(std::clamp(t, 0.0, 1.0));
  }
  std::sort(ts.begin(), ts.end());
  return ts;
}

// The point at t along a→b (the ends exactly).
Eigen::Vector2d point_at(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t) {
  return t <= 0.0 ? a : t >= 1.0 ? b : Eigen::Vector2d(a + t * (b - a));
}

// Appends the piece p→q with its state to the runs (a new run where the state changes).
void append_piece(std::vector<LoopRun>& runs, const Eigen::Vector2d& p, const Eigen::Vector2d& q, bool overhang) {
  if (runs.empty() || runs.back().overhang != overhang) {
    runs.push_back({{p}, overhang});
  }
  runs.back().points.push_back(q);
}

}  // namespace

ExPolygons overhang_support(const ExPolygons& below, double nozzle_diameter) {
  return below.empty() ? ExPolygons{} : offset(below, 0.5 * nozzle_diameter, JoinType::Miter);
}

std::vector<LoopRun> split_overhangs(const Polygon& loop, const ExPolygons& support) {
  if (loop.size() < 2) return {};
  Eigen::Vector2d lo = loop.front(), hi = loop.front();
  for (const auto& p : loop) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const std::vector<Edge> edges = edges_near(support, lo, hi);
  std::vector<LoopRun> runs;
  bool state = false, known = false;  // carried across segments that meet no edge
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector2d& a = loop[i];
    const Eigen::Vector2d& b = loop[(i + 1) % loop.size()];
    std::vector<double> ts = crossings(a, b, edges);
    if (ts.empty() && known) {
      append_piece(runs, a, b, state);
      continue;
    }
    ts.insert(ts.begin(), 0.0);
    ts.push_back(1.0);
    for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
      const Eigen::Vector2d p = point_at(a, b, ts[j]), q = point_at(a, b, ts[j + 1]);
      if ((q - p).norm() < kMinPiece) continue;
      state = !contains(support, 0.5 * (p + q));
      known = true;
      append_piece(runs, p, q, state);
    }
  }
  // Each run's points run on from the last run's end; drop repeated points.
  for (LoopRun& r : runs)
    r.points.erase(std::unique(r.points.begin(), r.points.end(),
                               [](const auto& u, const auto& v) { return (u - v).norm() < kMinPiece; }),
                   r.points.end());
  if (runs.size() == 1) runs.front().points.pop_back();  // the whole loop: not closed again
  return runs;
}

}  // namespace mlslice
