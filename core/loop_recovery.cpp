#include "core/loop_recovery.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <utility>

#include "core/polygon_crossing.hpp"
#include "core/spread_indices.hpp"

namespace mlslice {

namespace {

// Dense recovery seeds: a quarter h apart.
constexpr double kLoopSeedStep = 0.25;
// A loop follows a contour at this share of its probes (a sloped wall moves between two
// planes by its slope times their distance, within kLoopMatchFactor h).
constexpr double kFollowShare = 0.9;
// bridge_loop: a loop point is kept where it refines within kBridgeReach h of itself (the
// loop lies within a grid cell, 0.75 h, of the zero set); a loop is taken only if at least
// kBridgeRefined of its points refine so and it is at least kBridgeMinLength h long.
constexpr double kBridgeReach = 1.0;
constexpr double kBridgeRefined = 0.7;
constexpr std::size_t kBridgeMinPoints = 8;  // a loop of fewer points is no outline to follow
// Two loops run alongside each other where this share of one's probes lies within
// kLoopMatchFactor h of the other (pieces joined across a gap meet only at the gap).
constexpr double kAlongsideShare = 0.5;
// A loop is a contour's where more than this share of its probes lie near it.
constexpr double kMajority = 0.5;

std::size_t probes_near(const LevelLoop& l, const Contour& c, double h) {
  std::size_t near = 0;
  for (const std::size_t i : spread_indices(l.points.size(), kLoopProbes))
    near += distance_to_contour(c, l.points[i]) < kLoopMatchFactor * h;
  return near;
}

std::vector<Eigen::Vector2d> in_plane(const SlicePlane& plane, const Contour& c) {
  Eigen::Vector3d u, v;
  plane.f.frame(u, v);
  std::vector<Eigen::Vector2d> q;
  q.reserve(c.points.size());
  for (const Eigen::Vector3d& p : c.points) q.emplace_back(p.dot(u), p.dot(v));
  return q;
}

void close_contour(Contour& c) {
  c.status = ContourStatus::Closed;
  c.length = 0.0;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    c.length += (c.points[(i + 1) % c.points.size()] - c.points[i]).norm();
}

// The loop itself, moved onto the plane.
Contour loop_onto_plane(const SlicePlane& plane, const LevelLoop& l) {
  Contour c;
  for (const Eigen::Vector3d& p : l.points) c.points.push_back(plane.f.onto(p, plane.height));
  close_contour(c);
  return c;
}

// The loops' orientation is the grid's, not the marching's: turned, where needed, to run
// along t = d × ∇g as marched contours do, ∇g taken where kLoopProbes of its points
// refine onto the zero set within kBridgeReach h. False (the contour as it was) where
// none does or they do not tell.
bool orient_as_marched(const MlsSurface& surface, const SlicePlane& plane, Contour& c) {
  const std::size_t n = c.points.size();
  double along = 0.0;
  for (const std::size_t i : spread_indices(n, kLoopProbes)) {
    const PlanePoint q = refine_on_plane(surface, plane, c.points[i]);
    if (q.status != PlanePointStatus::Ok || !((q.x - c.points[i]).norm() < kBridgeReach * surface.h())) continue;
    along += (c.points[(i + 1) % n] - c.points[(i + n - 1) % n]).dot(plane.f.d.cross(q.grad));
  }
  if (along < 0) std::reverse(c.points.begin(), c.points.end());
  return along != 0.0;
}

// Whether two of the loops run alongside each other: kAlongsideShare or more of one's
// probes within kLoopMatchFactor h of the other. Pieces joined across a gap meet only at the gap; a loop
// alongside another within h is the zero set's pocket inside a thin wall (measured on
// Debian's example001 at 100k points: such pairs, one contour marched along both, were
// split into 5 contours for the part's 4 on 23 layers).
bool any_alongside(const std::vector<LevelLoop>& loops, const std::vector<std::size_t>& group, double h) {
  for (const std::size_t a : group)
    for (const std::size_t b : group) {
      if (a == b) continue;
      const std::vector<std::size_t> probes = spread_indices(loops[a].points.size(), kLoopProbes);
      std::size_t near = 0;
      for (const std::size_t i : probes) {
        double d = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d& q : loops[b].points) d = std::min(d, (q - loops[a].points[i]).norm());
        near += d < kLoopMatchFactor * h;
      }
      if (static_cast<double>(near) >= kAlongsideShare * static_cast<double>(probes.size())) return true;
    }
  return false;
}

}  // namespace

std::vector<Eigen::Vector3d> dense_loop_seeds(const std::vector<LevelLoop>& loops, double h) {
  std::vector<Eigen::Vector3d> seeds;
  for (const LevelLoop& l : loops) {
    double along = 0.0;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      if (i > 0) along += (l.points[i] - l.points[i - 1]).norm();
      if (i == 0 || along >= kLoopSeedStep * h) {
        seeds.push_back(l.points[i]);
        along = 0.0;
      }
    }
  }
  return seeds;
}

bool loop_near_contour(const LevelLoop& l, const Contour& c, double h) {
  // Every (size / kLoopProbes)-th point: kLoopProbes to 2 kLoopProbes of them.
  const std::size_t stride = std::max<std::size_t>(1, l.points.size() / kLoopProbes);
  for (std::size_t i = 0; i < l.points.size(); i += stride)
    if (distance_to_contour(c, l.points[i]) < kLoopMatchFactor * h) return true;
  return false;
}

bool loop_follows_contour(const LevelLoop& l, const Contour& c, double h) {
  const std::size_t probes = spread_indices(l.points.size(), kLoopProbes).size();
  return probes > 0 && static_cast<double>(probes_near(l, c, h)) >= kFollowShare * static_cast<double>(probes);
}

BridgedLoop bridge_loop(const MlsSurface& surface, const SlicePlane& plane, const LevelLoop& l) {
  const double h = surface.h();
  BridgedLoop out;
  if (l.length < kBridgeMinLength * h || l.points.size() < kBridgeMinPoints) return out;
  Contour c;
  std::size_t refined = 0;
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> grads;  // at the refined points
  std::size_t last = 0;                                        // the loop point of the last refined point kept
  for (const Eigen::Vector3d& p : l.points) {
    const PlanePoint q = refine_on_plane(surface, plane, p);
    const bool on = q.status == PlanePointStatus::Ok && (q.x - p).norm() < kBridgeReach * h;
    if (!on) continue;  // the chord between its refined neighbours crosses the gap
    ++refined;
    // A refined point behind the last one along the loop (Newton within the plane moves
    // each point to the zero set across it, not along it) would fold the polygon back.
    if (!c.points.empty() && (q.x - c.points.back()).dot(p - l.points[last]) <= 0) continue;
    last = static_cast<std::size_t>(&p - l.points.data());
    grads.emplace_back(c.points.size(), q.grad);
    c.points.push_back(q.x);
  }
  if (static_cast<double>(refined) < kBridgeRefined * static_cast<double>(l.points.size())) return out;
  // Turned, where needed, to run along t = d × ∇g as marched contours do.
  const std::size_t n = c.points.size();
  double along = 0.0;
  for (const auto& [i, g] : grads) along += (c.points[(i + 1) % n] - c.points[(i + n - 1) % n]).dot(plane.f.d.cross(g));
  if (along < 0) std::reverse(c.points.begin(), c.points.end());
  // Where the refined points fold over one another (two branches of the zero set within
  // reach of the same loop points, at a gap), the loop itself: a level set of the
  // combinatorial surface, a simple polygon within a grid cell of the zero set.
  out.as_loop = polygons_cross({in_plane(plane, c)});
  if (out.as_loop) {
    c = loop_onto_plane(plane, l);
    if (along < 0) std::reverse(c.points.begin(), c.points.end());
  }
  close_contour(c);
  out.contour = std::move(c);
  return out;
}

BridgeCount bridge_unfollowed_loops(const MlsSurface& surface, const SlicePlane& plane,
                                    const std::vector<LevelLoop>& loops, std::vector<Contour>& contours,
                                    bool short_loops) {
  BridgeCount count;
  const double h = surface.h();
  std::vector<std::vector<Eigen::Vector2d>> flat;
  for (const Contour& c : contours) flat.push_back(in_plane(plane, c));
  const bool crossing_before = polygons_cross(flat);
  std::vector<Contour> bridged;
  for (const LevelLoop& l : loops) {
    if (std::any_of(contours.begin(), contours.end(), [&](const Contour& c) { return loop_near_contour(l, c, h); }))
      continue;
    BridgedLoop b = bridge_loop(surface, plane, l);
    if (b.contour.points.empty()) {
      if (!short_loops || !(l.length < kBridgeMinLength * h)) continue;
      b.contour = loop_onto_plane(plane, l);  // too short to bridge: a small piece the MLS surface lost
      if (!orient_as_marched(surface, plane, b.contour)) continue;
      b.as_loop = true;
    }
    // A loop point left off the zero set can put the bridged loop across a neighbour.
    flat.push_back(in_plane(plane, b.contour));
    if (!crossing_before && polygons_cross(flat)) {
      flat.pop_back();
      continue;
    }
    count.as_loop += b.as_loop;
    bridged.push_back(std::move(b.contour));
  }
  count.bridged = bridged.size();
  for (Contour& c : bridged) contours.push_back(std::move(c));
  return count;
}

SplitCount split_merged_contours(const MlsSurface& surface, const SlicePlane& plane,
                                 const std::vector<LevelLoop>& loops, int zeta, std::vector<Contour>& contours,
                                 bool short_loops) {
  const double h = surface.h();
  // Each loop is the contour's that most of its probes lie near (a joined contour leaves a
  // loop only where it crosses a gap).
  std::vector<std::vector<std::size_t>> followed(contours.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::size_t probes = spread_indices(loops[l].points.size(), kLoopProbes).size();
    std::size_t best = contours.size(), best_near = 0;
    for (std::size_t k = 0; k < contours.size(); ++k) {
      const std::size_t near = probes_near(loops[l], contours[k], h);
      if (near > best_near) best = k, best_near = near;
    }
    if (best < contours.size() && static_cast<double>(best_near) > kMajority * static_cast<double>(probes))
      followed[best].push_back(l);
  }
  SplitCount count;
  std::vector<Contour> out;
  std::vector<std::size_t> taken;  // the loops replacing joined contours
  for (std::size_t k = 0; k < contours.size(); ++k) {
    if (followed[k].empty()) return {};  // a contour of no loop could stand in for one the count needs
    if (followed[k].size() == 1) {
      out.push_back(contours[k]);
      continue;
    }
    if (any_alongside(loops, followed[k], h)) return {};
    ++count.split;
    taken.insert(taken.end(), followed[k].begin(), followed[k].end());
  }
  if (taken.empty() || out.size() + taken.size() != static_cast<std::size_t>(zeta)) return {};
  const std::size_t first = out.size();
  std::vector<char> as_loop;
  for (const std::size_t l : taken) {
    BridgedLoop b = bridge_loop(surface, plane, loops[l]);
    if (b.contour.points.empty()) {
      // Too short to bridge: a cone's tip or a pin beside a longer piece, taken as the loop
      // only where `short_loops` (elsewhere such loops were the rounding's, measured below).
      if (!short_loops || !(loops[l].length < kBridgeMinLength * h)) return {};
      b.contour = loop_onto_plane(plane, loops[l]);
      if (!orient_as_marched(surface, plane, b.contour)) return {};
      b.as_loop = true;
    }
    as_loop.push_back(b.as_loop);
    out.push_back(std::move(b.contour));
  }
  // A bridged loop that crosses another contour: both sides of the gap refined onto the
  // one joined zero set. The loop itself then (disjoint from the surface's other loops).
  std::vector<std::vector<Eigen::Vector2d>> flat;
  for (const Contour& c : out) flat.push_back(in_plane(plane, c));
  for (std::size_t i = first; i < out.size(); ++i) {
    if (as_loop[i - first]) continue;
    bool crosses = false;
    for (std::size_t j = 0; j < out.size() && !crosses; ++j) crosses = j != i && polygons_cross({flat[i], flat[j]});
    if (!crosses) continue;
    out[i] = loop_onto_plane(plane, loops[taken[i - first]]);
    if (!orient_as_marched(surface, plane, out[i])) return {};
    flat[i] = in_plane(plane, out[i]);
    as_loop[i - first] = 1;
  }
  if (polygons_cross(flat)) return {};
  count.loops_taken = taken.size();
  count.as_loop = static_cast<std::size_t>(std::count(as_loop.begin(), as_loop.end(), 1));
  contours = std::move(out);
  return count;
}

}  // namespace mlslice
