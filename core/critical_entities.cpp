#include "core/critical_entities.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

#include "core/integral_line.hpp"
#include "core/parallel_for.hpp"
#include "core/uniform_grid_index.hpp"
#include "core/union_find.hpp"

namespace mlslice {

namespace {

// Points with at most one representative within `radius` (first come first kept).
std::vector<std::size_t> dedupe(const std::vector<Eigen::Vector3d>& pts, double radius) {
  std::vector<std::size_t> kept;
  if (pts.empty()) return kept;
  const UniformGridIndex grid(pts, radius);
  std::vector<char> removed(pts.size(), 0);
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (removed[i]) continue;
    kept.push_back(i);
    grid.radius_search(pts[i], radius, near);
    for (std::uint32_t j : near)
      if (j > i) removed[j] = 1;
  }
  return kept;
}

struct Analysed {
  bool keep = false;
  bool region = false;
  CriticalPoint entity;
  CancelledCluster cancelled;
  std::vector<Contour> below, above;
  std::string warning;
};

// Two analysed clusters border the same contour (below or above).
// The two sets of contours may lie in planes at different heights (each region picks its
// own δ): a point of one is moved along d onto the other's plane before the distance test.
bool share_contour(const Analysed& a, const Analysed& b, const HeightFunction& f, double h) {
  auto same = [&](const std::vector<Contour>& x, const std::vector<Contour>& y) {
    for (const Contour& cx : x)
      for (const Contour& cy : y) {
        if (cx.points.empty() || cy.points.empty()) continue;
        const Eigen::Vector3d p = cx.points.front() + (f(cy.points.front()) - f(cx.points.front())) * f.d;
        if (distance_to_contour(cy, p) < 0.5 * h) return true;
      }
    return false;
  };
  return same(a.below, b.below) || same(a.above, b.above);
}

// One cluster as an entity. A single non-degenerate point is taken as it is unless
// `as_region` asks for its contours too.
Analysed analyse_cluster(const MlsSurface& surface, const HeightFunction& f, const std::vector<CriticalPoint>& points,
                         const std::vector<std::size_t>& members, const EntityOptions& o, bool as_region) {
  Analysed out;
  const double h = surface.h();
  if (members.size() == 1 && !points[members[0]].degenerate && !as_region) {
    out.entity = points[members[0]];
    out.keep = true;
    return out;
  }
  out.region = true;
  // A region: contours just below and just above.
  double zmin = points[members[0]].height, zmax = zmin, zsum = 0;
  std::vector<Eigen::Vector3d> where;
  for (std::size_t m : members) {
    zmin = std::min(zmin, points[m].height);
    zmax = std::max(zmax, points[m].height);
    zsum += points[m].height;
    where.push_back(points[m].position);
  }
  const double z0 = zsum / static_cast<double>(members.size());
  const double delta = std::max(o.delta_factor * h, 1.5 * (zmax - zmin) + 0.05 * h);
  // Seed from the rim of the region: the boundary curves run next to it. On a flat face
  // the interior members are far from every boundary; the rim members have fewer members
  // around them (within 1.5 h) than the interior ones. A thin region (a circle of maxima)
  // is all rim.
  std::vector<Eigen::Vector3d> rim;
  if (where.size() > 8) {
    const UniformGridIndex grid(where, 1.5 * h);
    std::vector<std::uint32_t> near;
    std::vector<std::size_t> count(where.size());
    std::size_t most = 0;
    for (std::size_t k = 0; k < where.size(); ++k) {
      grid.radius_search(where[k], 1.5 * h, near);
      count[k] = near.size();
      most = std::max(most, count[k]);
    }
    for (std::size_t k = 0; k < where.size(); ++k)
      if (static_cast<double>(count[k]) < 0.6 * static_cast<double>(most)) rim.push_back(where[k]);
  }
  if (rim.empty()) rim = where;
  std::vector<Eigen::Vector3d> probe;
  const std::size_t stride = std::max<std::size_t>(1, rim.size() / 400);
  for (std::size_t k = 0; k < rim.size(); k += stride) probe.push_back(rim[k]);
  // Near sharp edges and corners the MLS surface is rounded over a few h and a contour
  // close to the face may not close (measured on a 100k-point box: open at δ = 1 h and
  // 2 h, closed at 4 h). A side whose contours do not all close is tried again further
  // away, up to 4 δ.
  int open_below = 0, open_above = 0;
  // The planes must not pass the next critical point above or below (a monkey saddle whose
  // three maxima are 1.3 mm higher, with h = 1.8 mm on a noisy scan): δ on each side is at
  // most half the gap to the nearest other critical point on that side.
  double gap_above = std::numeric_limits<double>::infinity(), gap_below = gap_above;
  {
    std::vector<char> member(points.size(), 0);
    for (std::size_t m : members) member[m] = 1;
    // Points within the persistence threshold in height are other pieces of the same
    // level (fragments of a circle of extrema, merged later), not the next event.
    const double persistence = o.persistence > 0 ? o.persistence : 0.5 * h;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (member[k]) continue;
      if (points[k].height > zmax + persistence) gap_above = std::min(gap_above, points[k].height - z0);
      if (points[k].height < zmin - persistence) gap_below = std::min(gap_below, z0 - points[k].height);
    }
  }
  double below_at = z0 - delta, above_at = z0 + delta;
  auto side = [&](double sign, int& open, double& at) {
    std::vector<Contour> cs;
    const double cap = 0.5 * (sign > 0 ? gap_above : gap_below);
    const double first = std::min(delta, std::max(cap, 1.2 * (zmax - zmin) + 0.02 * h));
    const double last = std::min(4.0 * delta, std::max(cap, first));
    for (double d = first; d <= last * 1.0001; d *= 2.0) {
      at = z0 + sign * d;
      cs = contours_near(surface, SlicePlane{f, at}, probe, 2.5 * h + d, o.march, open, 1);  // inside the cluster loop
      if (open == 0) break;
    }
    return cs;
  };
  const std::vector<Contour> below = side(-1.0, open_below, below_at);
  const std::vector<Contour> above = side(+1.0, open_above, above_at);
  const int nb = static_cast<int>(below.size()), na = static_cast<int>(above.size());
  out.below = below;
  out.above = above;
  // An ordinary point analysed as a region (to compare its contours) keeps its own
  // classification.
  if (members.size() == 1 && !points[members[0]].degenerate) {
    out.entity = points[members[0]];
    out.keep = true;
    return out;
  }
  CriticalPoint e;
  e.degenerate = true;
  e.height = z0;
  e.boundary_below_height = below_at;
  e.boundary_above_height = above_at;
  e.contours_below = nb;
  e.contours_above = na;
  e.delta_contours = na - nb;
  e.euler = 2 - na - nb;
  for (std::size_t m : members) e.members.push_back(points[m].position);
  std::size_t rep = members[0];
  for (std::size_t m : members) {
    if (na == 0 && points[m].height > points[rep].height) rep = m;
    if (nb == 0 && points[m].height < points[rep].height) rep = m;
  }
  const CriticalPoint& r = points[rep];
  e.position = r.position;
  e.normal = r.normal;
  e.lambda = r.lambda;
  e.eigenvalues = r.eigenvalues;
  e.eigenvectors[0] = r.eigenvectors[0];
  e.eigenvectors[1] = r.eigenvectors[1];
  for (const Contour& c : below) e.boundary.push_back(c.points);
  for (const Contour& c : above) e.boundary.push_back(c.points);
  if (open_below + open_above > 0) {
    std::ostringstream s;
    s << "region at z = " << z0 << ": " << open_below + open_above
      << " contour(s) next to it did not close (another critical point at that height?)";
    out.warning = s.str();
  }
  if (na == 0 && nb > 0)
    e.type = CriticalType::Max;
  else if (nb == 0 && na > 0)
    e.type = CriticalType::Min;
  else if (na > 0 && nb > 0 && e.delta_contours < 0)
    e.type = CriticalType::TopSaddle;
  else if (na > 0 && nb > 0 && e.delta_contours > 0)
    e.type = CriticalType::BottomSaddle;
  else {
    // Δ = 0: no topological event at this height (χ = 2 - 2 b).
    CancelledCluster cc;
    cc.position = e.position;
    cc.height = z0;
    for (std::size_t m : members) cc.members.push_back(points[m].type);
    std::ostringstream s;
    s << nb << " contour(s) below and " << na << " above: no change of topology";
    cc.reason = s.str();
    if (e.euler != 0) {
      std::ostringstream w;
      w << "region at z = " << z0 << " with " << nb << " contour(s) below and " << na
        << " above has Δ = 0 but χ = " << e.euler << ": dropped";
      out.warning = w.str();
    }
    out.cancelled = cc;
    return out;
  }
  out.entity = std::move(e);
  out.keep = true;
  return out;
}

// The height an analysed cluster stands at: its entity's, or a cancelled region's own
// (a cancelled cluster has no entity; its default height 0 made it merge by z = 0).
double cluster_height(const Analysed& a) { return a.keep ? a.entity.height : a.cancelled.height; }

// A degenerate region found in pieces shows as several regions at the same height that
// border the same contours. Entities within the persistence threshold in height of a
// region, whose contours coincide with the region's, are merged into it, in rounds: the
// entities a region may absorb are analysed as regions (in parallel), each region takes
// every piece that borders its contours, the grown ones are analysed again (in parallel),
// until a round does neither. (Before: the region was analysed again after each piece,
// one after another, 84 times on the corpus's tunnelled cube, 11 s of its 19–22 s.)
void merge_region_pieces(const MlsSurface& surface, const HeightFunction& f, const std::vector<CriticalPoint>& points,
                         const EntityOptions& o, std::vector<std::vector<std::size_t>>& clusters,
                         std::vector<Analysed>& analysed) {
  const double h = surface.h();
  const double persistence = o.persistence > 0 ? o.persistence : 0.5 * h;
  auto near_in_height = [&](std::size_t a, std::size_t b) {
    return std::abs(cluster_height(analysed[a]) - cluster_height(analysed[b])) <= persistence;
  };
  for (bool again = true; again;) {
    std::vector<std::size_t> live;
    for (std::size_t ci = 0; ci < clusters.size(); ++ci)
      if (!clusters[ci].empty()) live.push_back(ci);
    std::vector<std::size_t> need;
    for (std::size_t b : live) {
      if (analysed[b].region) continue;
      for (std::size_t a : live)
        if (a != b && analysed[a].region && near_in_height(a, b)) {
          need.push_back(b);
          break;
        }
    }
    parallel_for(need.size(), o.threads, [&](std::size_t k) {
      analysed[need[k]] = analyse_cluster(surface, f, points, clusters[need[k]], o, true);
    });
    std::vector<std::size_t> grown;
    for (std::size_t a : live) {
      if (!analysed[a].region || clusters[a].empty()) continue;
      bool took = false;
      for (std::size_t b : live) {
        if (b == a || clusters[b].empty() || !near_in_height(a, b)) continue;
        if (!share_contour(analysed[a], analysed[b], f, h)) continue;
        clusters[a].insert(clusters[a].end(), clusters[b].begin(), clusters[b].end());
        clusters[b].clear();
        took = true;
      }
      if (took) grown.push_back(a);
    }
    grown.erase(std::remove_if(grown.begin(), grown.end(), [&](std::size_t a) { return clusters[a].empty(); }),
                grown.end());
    parallel_for(grown.size(), o.threads, [&](std::size_t k) {
      analysed[grown[k]] = analyse_cluster(surface, f, points, clusters[grown[k]], o, true);
    });
    // Entities analysed as regions this round may border others in the next.
    again = !grown.empty() || !need.empty();
  }
}

}  // namespace

std::vector<Contour> contours_near(const MlsSurface& surface, const SlicePlane& plane,
                                   const std::vector<Eigen::Vector3d>& near, double radius, const MarchOptions& march,
                                   int& open, unsigned threads) {
  const double h = surface.h();
  const PointCloud& cloud = surface.cloud();
  // Seeds from integral lines: from each given point, a step of 0.5 h in four tangent
  // directions, then up or down the surface to the plane. These reach the contours that
  // bound a region however far from it they lie (sqrt(2 δ R) on a surface of radius R).
  std::vector<Eigen::Vector3d> line_seeds;
  {
    const std::size_t stride = std::max<std::size_t>(1, near.size() / 16);
    std::vector<Eigen::Vector3d> starts;
    for (std::size_t k = 0; k < near.size(); k += stride) {
      const MlsSample e = surface.evaluate(near[k], MlsOrder::Gradient);
      if (e.status != MlsStatus::Ok) continue;
      const Eigen::Vector3d n = e.grad.normalized();
      const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const Eigen::Vector3d t1 = (a - a.dot(n) * n).normalized(), t2 = n.cross(t1);
      for (const Eigen::Vector3d& t : {t1, Eigen::Vector3d(-t1), t2, Eigen::Vector3d(-t2)})
        starts.push_back(near[k] + 0.5 * h * t);
    }
    IntegralLineOptions lo;
    lo.stop_at_height = true;
    lo.stop_height = plane.height;
    // These lines only need to reach the plane: a looser error and a short budget (a line
    // started towards a plane it cannot reach, up from a maximum, ends quickly).
    lo.max_length = 2.0 * radius + 4.0 * h;
    lo.max_attempts = 300;
    lo.tolerance_factor = 1e-2;
    std::vector<IntegralLine> lines(starts.size());
    parallel_for(starts.size(), threads, [&](std::size_t i) {
      const bool up = plane.f(starts[i]) < plane.height;
      lines[i] = trace_integral_line(surface, plane.f, starts[i], up, lo);
    });
    for (const IntegralLine& line : lines)
      if (line.end == LineEnd::ReachedHeight) line_seeds.push_back(line.points.back());
  }
  // Seeds: samples within `radius` of the given points and within 1.5 h of the plane.
  std::vector<std::uint32_t> seeds, buf;
  std::vector<char> seen(cloud.size(), 0);
  for (const Eigen::Vector3d& p : near) {
    surface.neighbours(p, buf);
    for (std::uint32_t i : buf) {
      if (seen[i]) continue;
      seen[i] = 1;
      if ((cloud.points[i] - p).norm() <= radius && std::abs(plane.f(cloud.points[i]) - plane.height) < 0.5 * h)
        seeds.push_back(i);
    }
  }
  std::sort(seeds.begin(), seeds.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::abs(plane.f(cloud.points[a]) - plane.height) < std::abs(plane.f(cloud.points[b]) - plane.height);
  });
  std::vector<Eigen::Vector3d> all_seeds = line_seeds;
  for (std::uint32_t i : seeds) all_seeds.push_back(cloud.points[i]);
  std::vector<Contour> found = march_from_seeds(surface, plane, all_seeds, march, open);
  return found;
}

EntityResult build_critical_entities(const MlsSurface& surface, const HeightFunction& f,
                                     const std::vector<RefinedPoint>& refined, const EntityOptions& options) {
  EntityResult result;
  const double h = surface.h();
  // Counting the contours next to a region needs their topology, not their precision:
  // march them coarsely (chord error 0.05 h), which also keeps noisy surfaces cheap.
  EntityOptions o = options;
  if (o.march.chord_tol <= 0) o.march.chord_tol = 0.05 * h;
  std::vector<Eigen::Vector3d> xs;
  for (const RefinedPoint& p : refined) xs.push_back(p.x);
  const std::vector<std::size_t> unique = dedupe(xs, o.merge_factor * h);
  result.unique_points = unique.size();
  std::vector<CriticalPoint> points;
  std::vector<Eigen::Vector3d> upos;
  for (std::size_t k : unique) {
    points.push_back(classify_critical_point(surface, f, refined[k]));
    upos.push_back(refined[k].x);
  }
  // Clusters of adjacent critical points.
  UnionFind uf(points.size());
  if (!points.empty()) {
    const double persistence = o.persistence > 0 ? o.persistence : 0.5 * h;
    const UniformGridIndex grid(upos, o.link_factor * h);
    std::vector<std::uint32_t> near;
    for (std::size_t i = 0; i < upos.size(); ++i) {
      grid.radius_search(upos[i], o.link_factor * h, near);
      for (std::uint32_t j : near)
        if (std::abs(points[i].height - points[j].height) <= persistence) uf.join(i, j);
    }
  }
  std::vector<std::vector<std::size_t>> clusters;
  {
    std::vector<long> slot(points.size(), -1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t r = uf.find(i);
      if (slot[r] < 0) {
        slot[r] = static_cast<long>(clusters.size());
        clusters.emplace_back();
      }
      clusters[static_cast<std::size_t>(slot[r])].push_back(i);
    }
  }

  // Pass 1: every cluster becomes an entity (regions classified by their contours).
  std::vector<Analysed> analysed(clusters.size());
  parallel_for(clusters.size(), o.threads,
               [&](std::size_t ci) { analysed[ci] = analyse_cluster(surface, f, points, clusters[ci], o, false); });
  // Pass 2: a degenerate region found in pieces (a circle of maxima whose candidates did
  // not all converge next to each other).
  merge_region_pieces(surface, f, points, o, clusters, analysed);
  for (std::size_t ci = 0; ci < clusters.size(); ++ci) {
    if (clusters[ci].empty()) continue;
    Analysed& an = analysed[ci];
    if (an.keep)
      result.entities.push_back(std::move(an.entity));
    else
      result.cancelled.push_back(an.cancelled);
    if (!an.warning.empty()) result.warnings.push_back(an.warning);
  }
  std::sort(result.entities.begin(), result.entities.end(), [](const CriticalPoint& a, const CriticalPoint& b) {
    if (a.height != b.height) return a.height < b.height;
    return std::lexicographical_compare(a.position.data(), a.position.data() + 3, b.position.data(),
                                        b.position.data() + 3);
  });
  for (std::size_t i = 0; i < result.entities.size(); ++i) result.entities[i].id = static_cast<int>(i);
  return result;
}

}  // namespace mlslice
