#include "core/combinatorial_topology.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/parallel_for.hpp"
#include "core/union_find.hpp"

namespace mlslice {

SurfaceEdges surface_edges(const CombinatorialSurface& surface) {
  struct Use {
    std::uint32_t a, b, triangle, slot;
  };
  std::vector<Use> uses;
  uses.reserve(surface.triangles.size() * 3);
  for (std::uint32_t t = 0; t < surface.triangles.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t p = surface.triangles[t][k], q = surface.triangles[t][(k + 1) % 3];
      uses.push_back({std::min(p, q), std::max(p, q), t, k});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  SurfaceEdges out;
  out.of_triangle.resize(surface.triangles.size());
  for (std::size_t i = 0; i < uses.size(); ++i) {
    if (i == 0 || uses[i].a != uses[i - 1].a || uses[i].b != uses[i - 1].b) {
      out.edges.emplace_back(uses[i].a, uses[i].b);
      out.uses.push_back(0);
    }
    out.of_triangle[uses[i].triangle][uses[i].slot] = static_cast<std::uint32_t>(out.edges.size() - 1);
    if (out.uses.back() < 255) ++out.uses.back();
  }
  return out;
}

namespace {

double triangle_area(const CombinatorialSurface& s, const std::array<std::uint32_t, 3>& t) {
  return 0.5 * (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).norm();
}

}  // namespace

SurfaceTopology surface_topology(const CombinatorialSurface& surface, const SurfaceEdges& edges) {
  SurfaceTopology out;
  UnionFind sets(surface.vertices.size());
  for (const auto& t : surface.triangles) {
    sets.join(t[0], t[1]);
    sets.join(t[0], t[2]);
  }
  // Components numbered by their root first, then renumbered by area, largest first.
  std::vector<std::int64_t> number(surface.vertices.size(), -1);
  std::vector<SurfaceComponent> parts;
  std::vector<std::uint32_t> part_of(surface.vertices.size());
  for (std::uint32_t v = 0; v < surface.vertices.size(); ++v) {
    const std::size_t r = sets.find(v);
    if (number[r] < 0) {
      number[r] = static_cast<std::int64_t>(parts.size());
      parts.emplace_back();
      parts.back().min = parts.back().max = parts.back().sample = surface.vertices[v];
    }
    SurfaceComponent& c = parts[static_cast<std::size_t>(number[r])];
    part_of[v] = static_cast<std::uint32_t>(number[r]);
    ++c.vertices;
    c.min = c.min.cwiseMin(surface.vertices[v]);
    c.max = c.max.cwiseMax(surface.vertices[v]);
  }
  for (const auto& t : surface.triangles) {
    SurfaceComponent& c = parts[part_of[t[0]]];
    ++c.triangles;
    c.area += triangle_area(surface, t);
  }
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    ++parts[part_of[edges.edges[e].first]].edges;
    if (edges.uses[e] == 1 && out.boundary_edges++ == 0)
      out.boundary_at = 0.5 * (surface.vertices[edges.edges[e].first] + surface.vertices[edges.edges[e].second]);
    out.nonmanifold_edges += edges.uses[e] > 2;
  }
  std::vector<std::uint32_t> order(parts.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return parts[a].area > parts[b].area; });
  std::vector<std::uint32_t> rank(parts.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    SurfaceComponent c = parts[order[i]];
    c.euler = static_cast<int>(c.vertices) - static_cast<int>(c.edges) + static_cast<int>(c.triangles);
    c.genus = (2 - c.euler) / 2;
    c.negligible = (c.max - c.min).norm() < kNegligibleExtent * surface.h ||
                   c.area < kNegligibleCells * kNegligibleCells * surface.cell * surface.cell;
    out.components.push_back(c);
    rank[order[i]] = i;
  }
  recount(out);
  out.vertex_component.resize(surface.vertices.size());
  for (std::size_t v = 0; v < part_of.size(); ++v) out.vertex_component[v] = rank[part_of[v]];
  return out;
}

void recount(SurfaceTopology& t) {
  t.euler = t.genus = 0;
  t.counted = 0;
  for (const SurfaceComponent& c : t.components) {
    if (c.negligible) continue;
    t.euler += c.euler;
    t.genus += c.genus;
    ++t.counted;
  }
}

void drop_unsupported(SurfaceTopology& t, const CombinatorialSurface& surface, const MlsSurface& mls,
                      unsigned threads) {
  // Up to kSupportProbes vertices of each component, spread over its vertex list.
  std::vector<std::vector<std::uint32_t>> probes(t.components.size());
  for (std::uint32_t v = 0; v < surface.vertices.size(); ++v) {
    const std::size_t c = t.vertex_component[v];
    const std::size_t stride = std::max<std::size_t>(1, t.components[c].vertices / kSupportProbes);
    if (v % stride == 0 && probes[c].size() < kSupportProbes) probes[c].push_back(v);
  }
  for (std::size_t c = 0; c < t.components.size(); ++c) {
    if (t.components[c].negligible) continue;
    std::size_t supported = 0;
    for (std::uint32_t v : probes[c])
      supported += has_point_within(mls.index(), surface.vertices[v], kSupportRadius * mls.h());
    if (2 * supported < probes[c].size()) t.components[c].negligible = t.components[c].unsupported = true;
  }
  recount(t);
  // How much of what counts lies away from the data: triangles whose three vertices are
  // all farther than kFarRadius h from every sample.
  std::vector<char> far(surface.vertices.size(), 0);
  parallel_for(surface.vertices.size(), threads, [&](std::size_t v) {
    if (t.components[t.vertex_component[v]].negligible) return;
    far[v] = !has_point_within(mls.index(), surface.vertices[v], kFarRadius * mls.h());
  });
  t.far_area = 0.0;
  for (const auto& tri : surface.triangles) {
    if (!(far[tri[0]] && far[tri[1]] && far[tri[2]])) continue;
    const Eigen::Vector3d& a = surface.vertices[tri[0]];
    const double area = 0.5 * (surface.vertices[tri[1]] - a).cross(surface.vertices[tri[2]] - a).norm();
    if (t.far_area == 0.0) t.far_at = a;
    t.far_area += area;
  }
}

LevelSetIndex::LevelSetIndex(const CombinatorialSurface& surface, const SurfaceEdges& edges,
                             const SurfaceTopology& topology, const HeightFunction& f)
    : surface_(surface), edges_(edges), topology_(topology) {
  height_.resize(surface.vertices.size());
  for (std::size_t v = 0; v < height_.size(); ++v) height_[v] = f(surface.vertices[v]);
  if (height_.empty()) return;
  zmin_ = *std::min_element(height_.begin(), height_.end());
  const double zmax = *std::max_element(height_.begin(), height_.end());
  // Buckets of about a grid cell: a triangle (within one cube) meets one or two of them.
  bucket_ = std::max(surface.cell, 1e-9);
  const std::size_t count = static_cast<std::size_t>(std::floor((zmax - zmin_) / bucket_)) + 1;
  buckets_.resize(count);
  for (std::uint32_t t = 0; t < surface.triangles.size(); ++t) {
    double lo = height_[surface.triangles[t][0]], hi = lo;
    for (std::uint32_t v : surface.triangles[t]) {
      lo = std::min(lo, height_[v]);
      hi = std::max(hi, height_[v]);
    }
    const auto first = static_cast<std::size_t>(std::floor((lo - zmin_) / bucket_));
    const auto last = std::min(count - 1, static_cast<std::size_t>(std::floor((hi - zmin_) / bucket_)));
    for (std::size_t b = first; b <= last; ++b) buckets_[b].push_back(t);
  }
}

std::vector<LevelLoop> LevelSetIndex::loops(double z) const {
  std::vector<LevelLoop> out;
  if (buckets_.empty() || !(z >= zmin_)) return out;
  const auto b = static_cast<std::size_t>(std::floor((z - zmin_) / bucket_));
  if (b >= buckets_.size()) return out;
  // Each crossed triangle has exactly two crossed edges (ties: a vertex at z is above).
  struct End {
    std::uint32_t edge, slot;  // slot: 2 × (crossed triangle) + which of its two ends
  };
  std::vector<End> ends;
  for (std::uint32_t t : buckets_[b]) {
    const auto& tri = surface_.triangles[t];
    bool above[3];
    for (int k = 0; k < 3; ++k) above[k] = height_[tri[static_cast<std::size_t>(k)]] >= z;
    if (above[0] == above[1] && above[1] == above[2]) continue;
    const std::uint32_t slot = static_cast<std::uint32_t>(ends.size());
    for (int k = 0; k < 3; ++k)
      if (above[k] != above[(k + 1) % 3]) ends.push_back({edges_.of_triangle[t][static_cast<std::size_t>(k)], slot});
  }
  for (std::uint32_t i = 0; i < ends.size(); ++i) ends[i].slot = i;  // 2t and 2t+1: the two ends of triangle t
  std::vector<End> by_edge = ends;
  std::sort(by_edge.begin(), by_edge.end(), [](const End& x, const End& y) { return x.edge < y.edge; });
  // The other end on the same edge (the neighbouring triangle), or none (a boundary edge).
  std::vector<std::int64_t> across(ends.size(), -1);
  for (std::size_t i = 0; i + 1 < by_edge.size(); ++i)
    if (by_edge[i].edge == by_edge[i + 1].edge) {
      across[by_edge[i].slot] = by_edge[i + 1].slot;
      across[by_edge[i + 1].slot] = by_edge[i].slot;
    }
  auto crossing = [&](std::uint32_t edge) {
    const auto [p, q] = edges_.edges[edge];
    const double hp = height_[p], hq = height_[q];
    const double t = hp == hq ? 0.5 : std::clamp((z - hp) / (hq - hp), 0.0, 1.0);
    return Eigen::Vector3d(surface_.vertices[p] + t * (surface_.vertices[q] - surface_.vertices[p]));
  };
  std::vector<char> seen(ends.size() / 2, 0);
  for (std::size_t start = 0; start < seen.size(); ++start) {
    if (seen[start]) continue;
    LevelLoop loop;
    std::size_t tri = start;
    std::uint32_t at = static_cast<std::uint32_t>(2 * start);  // the end we leave the triangle by
    bool closed = false;
    for (;;) {
      seen[tri] = 1;
      loop.points.push_back(crossing(ends[at].edge));
      const std::int64_t next = across[at];
      if (next < 0) break;
      tri = static_cast<std::size_t>(next) / 2;
      if (seen[tri]) {
        closed = tri == start;
        break;
      }
      at = static_cast<std::uint32_t>(next ^ 1);  // leave by the neighbour's other end
    }
    if (!closed) continue;
    for (std::size_t i = 0; i < loop.points.size(); ++i)
      loop.length += (loop.points[(i + 1) % loop.points.size()] - loop.points[i]).norm();
    loop.component = topology_.vertex_component[edges_.edges[ends[2 * start].edge].first];
    out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace mlslice

namespace mlslice {

namespace {

// Runs of ascending heights within `tol` of their first that hold `count` or more: the
// first of each.
std::vector<double> height_runs(std::vector<double> z, double tol, std::size_t count) {
  std::sort(z.begin(), z.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < z.size();) {
    std::size_t j = i;
    while (j < z.size() && z[j] - z[i] <= tol) ++j;
    if (j - i >= count) out.push_back(z[i]);
    i = j;
  }
  return out;
}

// CombinatorialAnalysis::flat_heights: the heights of the flat triangles (all three
// vertices within kFlatFaceTolerance h of one height), sorted, in runs within that
// tolerance of their first that hold kFlatFaceTriangles or more. A triangle of the
// marching tetrahedra has its vertices on edges that leave the grid planes, so it is flat
// only where the zero set itself is (a vertical wall's vertices on horizontal grid edges
// share their grid plane's height, but no triangle lies in that plane).
std::vector<double> flat_face_heights(const CombinatorialSurface& cs, const SurfaceTopology& t,
                                      const HeightFunction& f) {
  const double tol = kFlatFaceTolerance * cs.h;
  std::vector<double> z;
  for (const auto& tri : cs.triangles) {
    if (t.components[t.vertex_component[tri[0]]].negligible) continue;
    const double a = f(cs.vertices[tri[0]]), b = f(cs.vertices[tri[1]]), c = f(cs.vertices[tri[2]]);
    if (std::max({a, b, c}) - std::min({a, b, c}) <= tol) z.push_back(a);
  }
  return height_runs(std::move(z), tol, kFlatFaceTriangles);
}

// The faces by the samples (kFaceSamples of them facing along ±f at one height), then
// those by the triangles that have none of those within kFaceMatch h; ascending.
std::vector<double> sampled_face_heights(const PointCloud& cloud, const HeightFunction& f, double h,
                                         const std::vector<double>& by_triangles) {
  std::vector<double> z;
  if (!cloud.normals.empty())
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (std::abs(cloud.normals[i].dot(f.d)) >= kFaceSampleNormal) z.push_back(f(cloud.points[i]));
  std::vector<double> out = height_runs(std::move(z), kFaceSampleTolerance * h, kFaceSamples);
  const std::size_t sampled = out.size();
  for (const double t : by_triangles)
    if (std::none_of(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(sampled),
                     [&](double s) { return std::abs(s - t) < kFaceMatch * h; }))
      out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::shared_ptr<const CombinatorialAnalysis> analyse_combinatorial(const MlsSurface& surface, const HeightFunction& f,
                                                                   const CombinatorialOptions& options) {
  auto a = std::make_shared<CombinatorialAnalysis>();
  a->surface = build_combinatorial_surface(surface, options);
  a->edges = surface_edges(a->surface);
  a->topology = surface_topology(a->surface, a->edges);
  drop_unsupported(a->topology, a->surface, surface, options.threads);
  a->levels = std::make_unique<LevelSetIndex>(a->surface, a->edges, a->topology, f);
  a->flat_heights = flat_face_heights(a->surface, a->topology, f);
  a->face_heights = sampled_face_heights(surface.cloud(), f, surface.h(), a->flat_heights);
  return a;
}

}  // namespace mlslice
