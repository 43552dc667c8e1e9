#include "toolpath/fdm_toolpaths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/convex_hull.hpp"
#include "core/parallel_for.hpp"
#include "toolpath/path_order.hpp"
#include "toolpath/perimeters.hpp"
#include "toolpath/polygon_ops.hpp"
#include "toolpath/solid_layers.hpp"

namespace mlslice {

namespace {

void add_fill(std::vector<ExtrusionPath>& out, const ExPolygons& area, PathRole role, const InfillParams& params,
              double width) {
  for (Polyline& l : fill_region(area, params)) {
    if (l.size() < 2) continue;
    ExtrusionPath p;
    p.role = role;
    p.width = width;
    p.points = std::move(l);
    out.push_back(std::move(p));
  }
}

// The paths of one island (one outer boundary with its holes), in print order.
std::vector<ExtrusionPath> island_paths(const ExPolygon& island, const SolidMask& mask, int layer,
                                        const FdmToolpathSettings& s, const Eigen::Vector2d& rear,
                                        Eigen::Vector2d& position, PrintLayer& out, double& thin_area) {
  const double w = s.extrusion_width, sp = bead_spacing(w, out.height);
  const ExPolygons region{island};
  const Perimeters per = make_perimeters(region, s.perimeters, w, sp);
  thin_area += per.thin_area;
  if (per.thin_area > 0.0) {
    for (const Eigen::Vector2d& at : per.thin_at) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "z = %.3f: a part near (%.2f, %.2f) is narrower than one extrusion width (%.3f mm): not printed",
                    out.z, at.x(), at.y(), w);
      out.warnings.emplace_back(buf);
    }
  }
  std::vector<ExtrusionPath> result;
  // Perimeters: by loop index, inner first unless external first; nearest-next within.
  std::vector<int> order;
  for (int i = 0; i < s.perimeters; ++i) order.push_back(s.external_perimeters_first ? i : s.perimeters - 1 - i);
  for (int idx : order) {
    std::vector<ExtrusionPath> loops;
    for (const PerimeterLoop& l : per.loops) {
      if (l.index != idx || l.points.size() < 3) continue;
      ExtrusionPath p;
      p.role = idx == 0 ? PathRole::ExternalPerimeter : PathRole::Perimeter;
      p.width = w;
      p.closed = true;
      p.points = l.points;
      loops.push_back(std::move(p));
    }
    if (s.seam_position == SeamPosition::Nearest) {
      order_nearest_next(loops, position);
    } else {
      // The seam by the rule, then the loops in nearest-next order of their seams.
      for (std::size_t i = 0; i < loops.size(); ++i) {
        auto& pts = loops[i].points;
        const std::uint64_t salt = (static_cast<std::uint64_t>(layer) << 20) ^ (static_cast<std::uint64_t>(idx) << 8) ^ i;
        const std::size_t v = seam_vertex(pts, s.seam_position, position, rear, salt, 2.0 * w);
        std::rotate(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(v), pts.end());
      }
      order_nearest_next(loops, position, false);
    }
    result.insert(result.end(), loops.begin(), loops.end());
  }
  // Infill: the inner area (grown by the overlap) split into solid, top solid and sparse.
  if (!per.inner.empty()) {
    const ExPolygons centre = offset(per.inner, -0.5 * sp + s.infill_overlap * sp, JoinType::Miter);
    const ExPolygons top = intersection(centre, offset(mask.top_surface, w, JoinType::Miter));
    const ExPolygons solid = difference(intersection(centre, mask.solid), top);
    const ExPolygons sparse = difference(difference(centre, top), solid);
    std::vector<ExtrusionPath> fill;
    const InfillParams sparse_params{s.fill_pattern, s.fill_density, s.fill_angle, sp, layer, out.z, true};
    add_fill(fill, sparse, PathRole::InternalInfill, sparse_params, w);
    const InfillParams solid_params{FillPattern::Rectilinear, 1.0, s.fill_angle, sp, layer, out.z, true};
    add_fill(fill, solid, PathRole::SolidInfill, solid_params, w);
    add_fill(fill, top, PathRole::TopSolidInfill, solid_params, w);
    // Sparse first, then solid, then the top surface last (its look matters most).
    for (PathRole role : {PathRole::InternalInfill, PathRole::SolidInfill, PathRole::TopSolidInfill}) {
      std::vector<ExtrusionPath> group;
      for (ExtrusionPath& p : fill)
        if (p.role == role) group.push_back(std::move(p));
      order_nearest_next(group, position);
      result.insert(result.end(), group.begin(), group.end());
    }
  }
  return result;
}

}  // namespace

std::vector<PrintLayer> plan_fdm_toolpaths(const std::vector<FdmLayerInput>& layers, const FdmToolpathSettings& s,
                                           FdmStats* stats) {
  std::vector<ExPolygons> regions;
  for (const FdmLayerInput& l : layers) regions.push_back(l.region);
  const std::vector<SolidMask> masks = solid_masks(regions, s.top_solid_layers, s.bottom_solid_layers);
  std::vector<PrintLayer> out(layers.size());
  std::vector<double> thin(layers.size(), 0.0);
  // One point behind the whole part for rear (and aligned) seams.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const FdmLayerInput& l : layers)
    for (const ExPolygon& e : l.region)
      for (const auto& p : e.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d rear = hi.x() >= lo.x() ? rear_reference(lo, hi) : Eigen::Vector2d::Zero();
  parallel_for(layers.size(), s.threads, [&](std::size_t k) {
    PrintLayer& pl = out[k];
    pl.z = layers[k].z;
    pl.height = layers[k].height;
    const ExPolygons& region = layers[k].region;
    if (region.empty()) return;
    // Each layer starts from its bounding box's corner, so that layers are independent
    // (parallel, and the same output for any thread count).
    Eigen::Vector2d position = region.front().outer.front();
    for (const ExPolygon& e : region)
      for (const auto& p : e.outer) position = position.cwiseMin(p);
    if (k == 0 && s.skirts > 0) {
      std::vector<Eigen::Vector2d> pts;
      for (const ExPolygon& e : region) pts.insert(pts.end(), e.outer.begin(), e.outer.end());
      const ExPolygons hull{ExPolygon{convex_hull(pts), {}}};
      std::vector<ExtrusionPath> skirt;
      for (int i = s.skirts - 1; i >= 0; --i)
        for (const ExPolygon& ring :
             offset(hull, s.skirt_distance + (0.5 + i) * s.extrusion_width, JoinType::Round, 0.01)) {
          ExtrusionPath p;
          p.role = PathRole::Skirt;
          p.width = s.extrusion_width;
          p.closed = true;
          p.points = ring.outer;
          skirt.push_back(std::move(p));
        }
      order_nearest_next(skirt, position);
      pl.paths.insert(pl.paths.end(), skirt.begin(), skirt.end());
    }
    // Islands nearest-next by their outer boundary's nearest vertex; once an object is
    // started, its islands come first.
    const std::vector<int>& object = layers[k].island_object;
    auto object_of = [&](std::size_t i) { return i < object.size() ? object[i] : -1; };
    std::vector<bool> done(region.size(), false);
    int current = -1;
    for (std::size_t n = 0; n < region.size(); ++n) {
      std::size_t best = region.size();
      double best_d = INFINITY;
      for (int pass = 0; pass < 2 && best == region.size(); ++pass)  // the current object, then any
        for (std::size_t i = 0; i < region.size(); ++i) {
          if (done[i] || (pass == 0 && (current < 0 || object_of(i) != current))) continue;
          for (const auto& p : region[i].outer) {
            const double d = (p - position).squaredNorm();
            if (d < best_d) best_d = d, best = i;
          }
        }
      if (best == region.size()) break;  // no island has a vertex (cannot happen for a region of polygons)
      done[best] = true;
      current = object_of(best);
      std::vector<ExtrusionPath> paths =
          island_paths(region[best], masks[k], static_cast<int>(k), s, rear, position, pl, thin[k]);
      // Travels inside the island need no retraction; the first one arrives from outside.
      const ExPolygons island{region[best]};
      for (std::size_t i = 0; i < paths.size(); ++i) {
        if (i == 0) continue;
        paths[i].travel_leaves_part = !segment_inside(island, path_end(paths[i - 1]), paths[i].points.front());
      }
      for (ExtrusionPath& path : paths) path.object = current;
      pl.paths.insert(pl.paths.end(), paths.begin(), paths.end());
    }
  });
  if (stats)
    for (double t : thin) {
      stats->thin_area += t;
      stats->thin_layers += t > 0.0;
    }
  return out;
}

}  // namespace mlslice
