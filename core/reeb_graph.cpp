#include "core/reeb_graph.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/parallel_for.hpp"
#include "core/union_find.hpp"

namespace mlslice {

namespace {

struct LineStart {
  int from;
  Eigen::Vector3d start;
  bool ascending;
};

// The bounding box of an entity's point and members: it bounds the distance from below,
// so that far entities cost no scan of their members.
struct EntityExtent {
  Eigen::AlignedBox3d box;
};

std::vector<EntityExtent> entity_extents(const std::vector<CriticalPoint>& entities) {
  std::vector<EntityExtent> out(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    out[i].box.extend(entities[i].position);
    for (const Eigen::Vector3d& m : entities[i].members) out[i].box.extend(m);
  }
  return out;
}

// The distance from p to the entity's point or nearest member, or infinity when it is
// surely `bound` or more. Every member: a subsample (500 of a flat face's 12k) left gaps
// wider than the 4 h reach of attach() on the corpus's chamfered block, and its lines
// reached nothing.
double distance_to_entity(const CriticalPoint& e, const EntityExtent& x, const Eigen::Vector3d& p, double bound) {
  if (x.box.exteriorDistance(p) >= bound) return std::numeric_limits<double>::infinity();
  double d = (e.position - p).norm();
  for (const Eigen::Vector3d& m : e.members) d = std::min(d, (m - p).norm());
  return d;
}

// The entity a line ends at: the nearest one within 4 h on the far side of its start
// (higher for an ascending line). Usually a maximum or minimum; on symmetric shapes a
// line can run into another saddle (a saddle-saddle connection, as on the double torus's
// plane of symmetry), and then the arc joins the two saddles, which is an arc of the
// Reeb graph as well.
int attach(const std::vector<CriticalPoint>& entities, const std::vector<EntityExtent>& extents,
           const Eigen::Vector3d& end, bool ascending, int from, double h) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  const double from_height = entities[static_cast<std::size_t>(from)].height;
  for (std::size_t k = 0; k < entities.size(); ++k) {
    const CriticalPoint& e = entities[k];
    if (e.id == from) continue;
    if (ascending ? e.height <= from_height : e.height >= from_height) continue;
    // A line stops where the slope falls below stop_slope, about stop_slope / μ from an
    // extremum whose smaller restricted eigenvalue is μ: on a dense scan (small h) of a
    // gently curved part that is more than 4 h (measured on the 1M-point trefoil).
    const double mu = std::max(e.eigenvalues.cwiseAbs().minCoeff(), 1e-3);
    const double reach = 4.0 * h + (e.degenerate ? 0.0 : 1.5 * IntegralLineOptions{}.stop_slope / mu);
    const double d = distance_to_entity(e, extents[k], end, std::min(reach, best_d));
    if (d < reach && d < best_d) {
      best_d = d;
      best = e.id;
    }
  }
  return best;
}

// The point where a descending polyline first reaches height z (interpolated), and the
// index of the first vertex below it; npos if it never does.
std::size_t crossing(const std::vector<Eigen::Vector3d>& poly, const HeightFunction& f, double z, Eigen::Vector3d& at) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (f(poly[i]) <= z) {
      if (i == 0) {
        at = poly[0];
        return 0;
      }
      const double a = f(poly[i - 1]), b = f(poly[i]);
      const double t = (a - z) / std::max(a - b, 1e-300);
      at = poly[i - 1] + t * (poly[i] - poly[i - 1]);
      return i;
    }
  }
  return std::string::npos;
}

// The failure of a line from `from` that reached no entity: where it ended, and how.
std::string unreached(const CriticalPoint& from, const IntegralLine& line, bool ascending) {
  std::ostringstream w;
  w << (ascending ? "ascending" : "descending") << " line from entity " << from.id << " (" << to_string(from.type)
    << " at z = " << from.height << ") reached no " << (ascending ? "maximum" : "minimum");
  if (line.points.empty()) return w.str() + ": it did not start";
  const Eigen::Vector3d& p = line.points.back();
  w << ": it " << to_string(line.end) << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return w.str();
}

}  // namespace

MorseSmaleComplex build_morse_smale(const MlsSurface& surface, const HeightFunction& f,
                                    const std::vector<CriticalPoint>& entities, unsigned threads) {
  MorseSmaleComplex msc;
  const double h = surface.h();
  const std::vector<EntityExtent> extents = entity_extents(entities);
  std::vector<LineStart> starts;
  for (const CriticalPoint& e : entities) {
    const bool saddle = is_saddle(e.type);
    if (e.degenerate) {
      // A degenerate entity: one line from each contour next to it, at its point nearest
      // the region (the paper's wedge nodes), up from the contours above, down from those
      // below. Every arc of the region in the Reeb graph starts on one of them.
      for (std::size_t k = 0; k < e.boundary.size(); ++k) {
        const bool above = static_cast<int>(k) >= e.contours_below;
        const auto& poly = e.boundary[k];
        auto it = std::min_element(poly.begin(), poly.end(), [&](const auto& a, const auto& b) {
          return (a - e.position).squaredNorm() < (b - e.position).squaredNorm();
        });
        if (it != poly.end()) starts.push_back({e.id, *it, above});
      }
    } else if (saddle) {
      // Two ascending lines along the eigenvector of the positive eigenvalue of the
      // restricted Hessian, two descending along the negative one (paper, "Construction
      // of Morse-Smale complex").
      const double eps = 0.5 * h;
      for (double s : {1.0, -1.0}) {
        starts.push_back({e.id, e.position + s * eps * e.eigenvectors[1], true});
        starts.push_back({e.id, e.position + s * eps * e.eigenvectors[0], false});
      }
    }
  }
  IntegralLineOptions line_options;
  line_options.max_length = 3.0 * bounding_box(surface.cloud().points).diagonal();
  std::vector<IntegralLine> lines(starts.size());
  parallel_for(starts.size(), threads, [&](std::size_t i) {
    lines[i] = trace_integral_line(surface, f, starts[i].start, starts[i].ascending, line_options);
  });
  msc.lines_traced = lines.size();
  std::vector<int> arcs_at(entities.size(), 0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineStart& s = starts[i];
    const IntegralLine& line = lines[i];
    const int to = line.points.empty() ? -1 : attach(entities, extents, line.points.back(), s.ascending, s.from, h);
    if (to < 0) {
      msc.failures.push_back(unreached(entities[static_cast<std::size_t>(s.from)], line, s.ascending));
      continue;
    }
    GraphArc arc;
    std::vector<Eigen::Vector3d> poly = line.points;
    poly.insert(poly.begin(), entities[static_cast<std::size_t>(s.from)].position);
    poly.push_back(entities[static_cast<std::size_t>(to)].position);
    if (s.ascending) {
      std::reverse(poly.begin(), poly.end());
      arc = {to, s.from, poly};
    } else {
      arc = {s.from, to, poly};
    }
    ++arcs_at[static_cast<std::size_t>(to)];
    ++arcs_at[static_cast<std::size_t>(s.from)];
    msc.arcs.push_back(std::move(arc));
  }
  // Parts without saddles (a sphere): an ascending line from each ordinary minimum that
  // has no arc yet, ending at a maximum.
  for (const CriticalPoint& e : entities) {
    if (e.type != CriticalType::Min || e.degenerate || arcs_at[static_cast<std::size_t>(e.id)] > 0) continue;
    const Eigen::Vector3d start = e.position + 0.5 * h * e.eigenvectors[0];
    const IntegralLine line = trace_integral_line(surface, f, start, true, line_options);
    ++msc.lines_traced;
    const int to = line.points.empty() ? -1 : attach(entities, extents, line.points.back(), true, e.id, h);
    if (to < 0) {
      msc.failures.push_back(unreached(e, line, true));
      continue;
    }
    std::vector<Eigen::Vector3d> poly = line.points;
    poly.insert(poly.begin(), e.position);
    poly.push_back(entities[static_cast<std::size_t>(to)].position);
    std::reverse(poly.begin(), poly.end());
    msc.arcs.push_back({to, e.id, poly});
    ++arcs_at[static_cast<std::size_t>(to)];
    ++arcs_at[static_cast<std::size_t>(e.id)];
  }
  return msc;
}

ReebGraph build_reeb_graph(const MlsSurface& surface, const HeightFunction& f,
                           const std::vector<CriticalPoint>& entities, const MorseSmaleComplex& msc,
                           unsigned threads) {
  ReebGraph graph;
  const double h = surface.h();
  std::vector<GraphArc> arcs = msc.arcs;
  std::vector<int> order(entities.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return entities[static_cast<std::size_t>(a)].height > entities[static_cast<std::size_t>(b)].height;
  });
  auto height_of = [&](int id) { return entities[static_cast<std::size_t>(id)].height; };
  // From the highest node to the lowest (paper: rules #1-#3).
  for (int u : order) {
    const CriticalPoint& node = entities[static_cast<std::size_t>(u)];
    std::vector<std::size_t> down;
    for (std::size_t a = 0; a < arcs.size(); ++a)
      if (arcs[a].upper == u) down.push_back(a);
    const int k = node.contours_below;
    std::vector<GraphArc> kept;
    std::vector<char> drop(arcs.size(), 0);
    for (std::size_t a : down) drop[a] = 1;
    if (k > 0 && !down.empty()) {
      // Rule #2: group the downward arcs by the contour just below the node that they
      // cross (the lobes A_l, A_r of a top saddle; the b_below boundary curves of a
      // region). Rule #1 is the case of one group.
      std::vector<int> group(down.size(), 0);
      if (k >= 2) {
        std::vector<Contour> lobes;
        const double delta = node.degenerate ? 0.0 : 0.25 * h;
        if (node.degenerate) {
          for (int b = 0; b < k && b < static_cast<int>(node.boundary.size()); ++b) {
            Contour c;
            c.status = ContourStatus::Closed;
            c.points = node.boundary[static_cast<std::size_t>(b)];
            lobes.push_back(c);
          }
        } else {
          int open = 0;
          lobes = contours_near(surface, SlicePlane{f, node.height - delta}, {node.position}, 3.0 * h, MarchOptions{},
                                open, threads);
        }
        const double level =
            node.degenerate && !lobes.empty() && !lobes[0].points.empty() ? f(lobes[0].points[0]) : node.height - delta;
        for (std::size_t i = 0; i < down.size(); ++i) {
          Eigen::Vector3d at;
          if (crossing(arcs[down[i]].polyline, f, level, at) == std::string::npos) continue;
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t l = 0; l < lobes.size(); ++l) {
            const double d = distance_to_contour(lobes[l], at);
            if (d < best) {
              best = d;
              group[i] = static_cast<int>(l);
            }
          }
        }
      }
      const int groups = k;
      for (int g = 0; g < groups; ++g) {
        // The arc to the highest lower node stays; the others are trimmed at its height
        // and re-linked to it.
        std::size_t keep = std::string::npos;
        for (std::size_t i = 0; i < down.size(); ++i) {
          if (group[i] != g) continue;
          if (keep == std::string::npos || height_of(arcs[down[i]].lower) > height_of(arcs[down[keep]].lower)) keep = i;
        }
        if (keep == std::string::npos) continue;
        const GraphArc& top = arcs[down[keep]];
        kept.push_back(top);
        const int adj = top.lower;
        for (std::size_t i = 0; i < down.size(); ++i) {
          if (group[i] != g || i == keep) continue;
          const GraphArc& a = arcs[down[i]];
          if (a.lower == adj) continue;  // the same node again: nothing left below it
          Eigen::Vector3d at;
          const std::size_t cut = crossing(a.polyline, f, height_of(adj), at);
          if (cut == std::string::npos) continue;
          GraphArc relinked{adj, a.lower, {at}};
          relinked.polyline.insert(relinked.polyline.end(), a.polyline.begin() + static_cast<long>(cut),
                                   a.polyline.end());
          kept.push_back(std::move(relinked));
        }
      }
    }
    // Rule #3 (minimum): its downward arcs are removed. Replace u's downward arcs.
    std::vector<GraphArc> next;
    for (std::size_t a = 0; a < arcs.size(); ++a)
      if (!drop[a]) next.push_back(std::move(arcs[a]));
    for (GraphArc& a : kept) next.push_back(std::move(a));
    arcs = std::move(next);
  }
  // Table 2's degrees, node by node.
  for (const CriticalPoint& e : entities) {
    int up = 0, down = 0;
    for (const GraphArc& a : arcs) {
      if (a.lower == e.id) ++up;
      if (a.upper == e.id) ++down;
    }
    if (up != e.contours_above || down != e.contours_below) {
      std::ostringstream w;
      w << to_string(e.type) << " " << e.id << " at z = " << e.height << " has " << down << " arc(s) down and " << up
        << " up, expected " << e.contours_below << " and " << e.contours_above;
      graph.failures.push_back(w.str());
    }
  }
  // Connected components of the graph.
  UnionFind parts(entities.size());
  for (const GraphArc& a : arcs) parts.join(static_cast<std::size_t>(a.upper), static_cast<std::size_t>(a.lower));
  graph.components = parts.sets();
  std::sort(arcs.begin(), arcs.end(), [](const GraphArc& a, const GraphArc& b) {
    return a.upper != b.upper ? a.upper < b.upper : a.lower < b.lower;
  });
  graph.arcs = std::move(arcs);
  return graph;
}

int contour_count(const std::vector<CriticalPoint>& entities, double z) {
  int zeta = 0;
  for (const CriticalPoint& e : entities)
    if (e.height < z) zeta += e.delta_contours;
  return zeta;
}

int arcs_crossing(const ReebGraph& graph, const std::vector<CriticalPoint>& entities, double z) {
  int n = 0;
  for (const GraphArc& a : graph.arcs) {
    const double top = entities[static_cast<std::size_t>(a.upper)].height;
    const double bottom = entities[static_cast<std::size_t>(a.lower)].height;
    if (bottom < z && z < top) ++n;
  }
  return n;
}

}  // namespace mlslice
