#include "toolpath/fdm_toolpaths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "core/convex_hull.hpp"
#include "core/parallel_for.hpp"
#include "toolpath/bridge_direction.hpp"
#include "toolpath/overhangs.hpp"
#include "toolpath/path_order.hpp"
#include "toolpath/perimeters.hpp"
#include "toolpath/polygon_ops.hpp"
#include "toolpath/solid_layers.hpp"
#include "toolpath/vertical_shells.hpp"

namespace mlslice {

namespace {

// PrusaSlicer's EPSILON in bridge_over_infill: a lower layer whose top is this close under
// the bridge's bottom still counts as spanned.
constexpr double kSpanTolerance = 1e-4;  // mm

// One bridge of an island: its area and the direction of its lines.
struct BridgeFill {
  ExPolygons area;
  double angle_deg = 0.0;
};

// An island's perimeters and its infill areas by kind (the first pass).
struct IslandPlan {
  Perimeters per;
  // The infill's boundary: the perimeters' inner boundary grown by the overlap (PrusaSlicer's
  // fill_expolygons, which its shells are found in; the lines' edges reach it).
  ExPolygons boundary;
  ExPolygons centre;  // the infill area: the boundary shrunk by half a spacing (the lines' centres)
  ExPolygons sparse, solid, top;
  std::vector<BridgeFill> bridges;  // external: over air
};

void add_fill(std::vector<ExtrusionPath>& out, std::vector<Polyline> lines, PathRole role, double width) {
  for (Polyline& l : lines) {
    if (l.size() < 2) continue;
    ExtrusionPath p;
    p.role = role;
    p.width = width;
    p.points = std::move(l);
    out.push_back(std::move(p));
  }
}

// The direction of solid infill on layer `layer` (rectilinear turns 90° every layer).
double solid_angle(const FdmToolpathSettings& s, int layer) { return s.fill_angle + (layer % 2 ? 90.0 : 0.0); }

// The external bridges of an island whose infill area is `centre`: the given angle, else
// the detected one, else (resting on nothing) the layer's solid infill angle.
std::vector<BridgeFill> plan_external_bridges(const ExPolygons& centre, const ExPolygons& air, const ExPolygons& below,
                                              const FdmToolpathSettings& s, int layer, double flow_width) {
  std::vector<BridgeFill> out;
  for (ExternalBridge& b : external_bridges(centre, air, s.extrusion_width)) {
    BridgeFill f;
    f.area = std::move(b.area);
    if (s.bridges.angle_deg > 0) {
      f.angle_deg = s.bridges.angle_deg;
    } else {
      const std::optional<double> a = detect_bridge_direction(b.over_air, below, flow_width);
      f.angle_deg = a ? *a : solid_angle(s, layer);
    }
    out.push_back(std::move(f));
  }
  return out;
}

// An island's perimeters and its infill area: the inner boundary grown by the overlap.
IslandPlan start_island(const ExPolygon& island, const FdmToolpathSettings& s, double height) {
  const double w = s.extrusion_width, sp = bead_spacing(w, height);
  IslandPlan plan;
  plan.per = make_perimeters(ExPolygons{island}, s.perimeters, w, sp);
  if (plan.per.inner.empty()) return plan;
  plan.boundary = offset(plan.per.inner, s.infill_overlap * sp, JoinType::Miter);
  plan.centre = offset(plan.per.inner, -0.5 * sp + s.infill_overlap * sp, JoinType::Miter);
  return plan;
}

// The solid layers' part of an island's infill boundary `rest` (`solid` within it, the top
// `top` taken out) as the horizontal shells leave it: a hollow part's thin shares of the
// neighbours' surfaces dropped (the layer's own bottom `own_bottom` kept), then the thin
// bands along a slope widened. PrusaSlicer skips both with ensure_vertical_shell_thickness.
// Found in the boundary, not the lines' area, as PrusaSlicer finds them in its
// fill_expolygons: a share there only half a spacing wide is widened into a band.
ExPolygons horizontal_shells(const ExPolygons& rest, const ExPolygons& solid, const ExPolygons& top,
                             const ExPolygons& own_bottom, const FdmToolpathSettings& s) {
  const double w = s.extrusion_width;
  ExPolygons out = difference(intersection(rest, solid), top);
  if (s.ensure_vertical_shell_thickness || out.empty()) return out;
  if (s.fill_density <= 0.0) out = drop_thin_shells(out, own_bottom, w);
  return widen_narrow_solid(out, top.empty() ? rest : difference(rest, top), w);
}

// An island's infill area split into external bridges, top solid, solid (where `solid`, the
// layer's solid part) and sparse infill. `own_bottom`: the layer's bottom surface.
void split_island(IslandPlan& plan, const SolidMask& mask, const ExPolygons& solid, const ExPolygons& air,
                  const ExPolygons& below, const ExPolygons& own_bottom, int layer, const FdmToolpathSettings& s,
                  double height) {
  const double w = s.extrusion_width, sp = bead_spacing(w, height);
  const ExPolygons& centre = plan.centre;
  if (centre.empty()) return;
  ExPolygons bridged;
  if (s.bridges.enabled && !air.empty()) {
    plan.bridges = plan_external_bridges(centre, air, below, s, layer, bridge_flow(s.bridges, w, sp).width);
    for (const BridgeFill& b : plan.bridges) bridged.insert(bridged.end(), b.area.begin(), b.area.end());
  }
  // A bridge has priority over a top surface (PrusaSlicer's: a one-layer slab is a bridge).
  const ExPolygons rest = bridged.empty() ? centre : difference(centre, bridged);
  const ExPolygons rest_boundary = bridged.empty() ? plan.boundary : difference(plan.boundary, bridged);
  const ExPolygons top_area = offset(mask.top_surface, w, JoinType::Miter);
  plan.top = intersection(rest, top_area);
  plan.solid = difference(
      intersection(horizontal_shells(rest_boundary, solid, intersection(rest_boundary, top_area), own_bottom, s), rest),
      plan.top);
  plan.sparse = difference(difference(rest, plan.top), plan.solid);
}

// Reports the parts too thin for a perimeter as warnings of the layer.
void warn_thin(const Perimeters& per, double width, PrintLayer& out) {
  for (const Eigen::Vector2d& at : per.thin_at) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "z = %.3f: a part near (%.2f, %.2f) is narrower than one extrusion width (%.3f mm): not printed",
                  out.z, at.x(), at.y(), width);
    out.warnings.emplace_back(buf);
  }
}

// A loop cut into its supported and overhang runs (toolpath/overhangs.hpp), in its order:
// the overhang runs with the bridging flow. A loop that never crosses the support's edge
// stays one closed path (an overhang one if it is wholly over air).
void add_loop_runs(std::vector<ExtrusionPath>& out, ExtrusionPath loop, const ExPolygons& support,
                   const BridgeFlow& flow) {
  std::vector<LoopRun> runs = split_overhangs(loop.points, support);
  if (runs.size() == 1) runs.front().points = std::move(loop.points);  // the loop as it was
  for (LoopRun& r : runs) {
    ExtrusionPath p = loop;
    p.closed = runs.size() == 1;
    p.points = std::move(r.points);
    if (r.overhang) {
      p.role = PathRole::OverhangPerimeter;
      p.width = flow.width;
      p.round_bead = flow.round;
      p.flow_ratio = flow.flow_ratio;
    }
    if (p.points.size() >= 2) out.push_back(std::move(p));
  }
}

// The perimeter loops of an island in print order: by loop index, inner first unless
// external first; each index's loops started at their seam and ordered nearest-next, then
// cut into runs over `support` (null: no overhangs).
std::vector<ExtrusionPath> perimeter_paths(const Perimeters& per, int layer, const FdmToolpathSettings& s,
                                           const ExPolygons* support, double height, const Eigen::Vector2d& rear,
                                           Eigen::Vector2d& position) {
  std::vector<ExtrusionPath> result;
  std::vector<int> order;
  for (int i = 0; i < s.perimeters; ++i) order.push_back(s.external_perimeters_first ? i : s.perimeters - 1 - i);
  for (int idx : order) {
    std::vector<ExtrusionPath> loops;
    for (const PerimeterLoop& l : per.loops) {
      if (l.index != idx || l.points.size() < 3) continue;
      ExtrusionPath p;
      p.role = idx == 0 ? PathRole::ExternalPerimeter : PathRole::Perimeter;
      p.width = s.extrusion_width;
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
        const std::size_t v = seam_vertex(pts, s.seam_position, position, rear, salt, 2.0 * s.extrusion_width);
        std::rotate(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(v), pts.end());
      }
      order_nearest_next(loops, position, false);
    }
    if (!support) {
      result.insert(result.end(), loops.begin(), loops.end());
      continue;
    }
    const BridgeFlow flow = bridge_flow(s.bridges, s.extrusion_width, bead_spacing(s.extrusion_width, height));
    for (ExtrusionPath& l : loops) add_loop_runs(result, std::move(l), *support, flow);
  }
  return result;
}

// The bridge infill paths of an island: external bridges at their angles, then the internal
// bridge at the layer's solid angle, with the bridging flow.
std::vector<ExtrusionPath> bridge_paths(const IslandPlan& plan, const ExPolygons& internal, const BridgeFlow& flow,
                                        double internal_angle) {
  std::vector<ExtrusionPath> out;
  for (const BridgeFill& b : plan.bridges)
    add_fill(out, bridge_lines(b.area, b.angle_deg, flow.spacing), PathRole::BridgeInfill, flow.width);
  add_fill(out, bridge_lines(internal, internal_angle, flow.spacing), PathRole::BridgeInfill, flow.width);
  for (ExtrusionPath& p : out) p.round_bead = flow.round, p.flow_ratio = flow.flow_ratio;
  return out;
}

// The paths of one island (one outer boundary with its holes), in print order: perimeters,
// bridges, sparse, solid, top solid infill (its look matters most, so last). `internal` is
// the part of its solid infill bridged over the sparse infill below; `support` what carries
// its perimeters (null: no overhangs).
std::vector<ExtrusionPath> island_paths(const IslandPlan& plan, const ExPolygons& internal, int layer,
                                        const FdmToolpathSettings& s, const ExPolygons* support,
                                        const Eigen::Vector2d& rear, Eigen::Vector2d& position, PrintLayer& out) {
  const double w = s.extrusion_width, sp = bead_spacing(w, out.height);
  warn_thin(plan.per, w, out);
  std::vector<ExtrusionPath> result = perimeter_paths(plan.per, layer, s, support, out.height, rear, position);
  std::vector<ExtrusionPath> fill = bridge_paths(plan, internal, bridge_flow(s.bridges, w, sp), solid_angle(s, layer));
  const ExPolygons solid = internal.empty() ? plan.solid : difference(plan.solid, internal);
  const InfillParams sparse_params{s.fill_pattern, s.fill_density, s.fill_angle, sp, layer, out.z, true};
  add_fill(fill, fill_region(plan.sparse, sparse_params), PathRole::InternalInfill, w);
  const InfillParams solid_params{FillPattern::Rectilinear, 1.0, s.fill_angle, sp, layer, out.z, true};
  add_fill(fill, fill_region(solid, solid_params), PathRole::SolidInfill, w);
  add_fill(fill, fill_region(plan.top, solid_params), PathRole::TopSolidInfill, w);
  for (PathRole role :
       {PathRole::BridgeInfill, PathRole::InternalInfill, PathRole::SolidInfill, PathRole::TopSolidInfill}) {
    std::vector<ExtrusionPath> group;
    for (ExtrusionPath& p : fill)
      if (p.role == role) group.push_back(std::move(p));
    order_nearest_next(group, position);
    result.insert(result.end(), group.begin(), group.end());
  }
  return result;
}

// The layers whose sparse infill an internal bridge on layer k must span: those below k
// whose top lies within the bridge's thickness under k's top (none on the first layer, or
// when the sparse infill is solid).
std::vector<std::size_t> spanned_layers(const std::vector<FdmLayerInput>& layers, std::size_t k,
                                        const FdmToolpathSettings& s) {
  std::vector<std::size_t> out;
  if (!s.bridges.enabled || k == 0 || s.fill_density >= 1.0) return out;
  const BridgeFlow flow = bridge_flow(s.bridges, s.extrusion_width, bead_spacing(s.extrusion_width, layers[k].height));
  const double thickness = flow.round ? flow.width : layers[k].height;
  for (std::size_t j = k; j-- > 0;) {
    if (layers[j].z < layers[k].z - thickness - kSpanTolerance) break;
    out.push_back(j);
  }
  return out;
}

// The skirt loops around the first layer's convex hull, outermost first, nearest-next.
std::vector<ExtrusionPath> skirt_paths(const ExPolygons& region, const FdmToolpathSettings& s,
                                       Eigen::Vector2d& position) {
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
  return skirt;
}

// The first pass over one layer, second step: every island's infill areas by kind, with the
// layer's solid part `solid`.
void split_layer(const std::vector<FdmLayerInput>& layers, const SolidMask& mask, const ExPolygons& solid,
                 std::size_t k, const FdmToolpathSettings& s, std::vector<IslandPlan>& plans) {
  const ExPolygons& region = layers[k].region;
  const ExPolygons none;
  const ExPolygons& below = k > 0 ? layers[k - 1].region : none;
  const ExPolygons air = k > 0 && s.bridges.enabled ? over_air(region, below, s.extrusion_width) : ExPolygons{};
  // The layer's own bottom surface, which a hollow part's shells keep whole.
  const bool hollow = s.fill_density <= 0.0 && !s.ensure_vertical_shell_thickness;
  const ExPolygons own_bottom = !hollow  ? ExPolygons{}
                                : k == 0 ? region
                                         : exposed_surface(region, below, s.extrusion_width);
  for (IslandPlan& plan : plans)
    split_island(plan, mask, solid, air, below, own_bottom, static_cast<int>(k), s, layers[k].height);
}

// With ensure_vertical_shell_thickness: each layer's solid part by the vertical shells rule,
// from the islands' infill areas, each layer with the solid infill spacing of its own height.
std::vector<ExPolygons> shell_solids(const std::vector<FdmLayerInput>& layers,
                                     const std::vector<std::vector<IslandPlan>>& plans, const FdmToolpathSettings& s) {
  std::vector<ShellLayer> shell(layers.size());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    shell[k].region = layers[k].region;
    shell[k].spacing = bead_spacing(s.extrusion_width, layers[k].height);
    for (const IslandPlan& p : plans[k]) shell[k].fill.insert(shell[k].fill.end(), p.centre.begin(), p.centre.end());
  }
  return vertical_shells(shell, s.top_solid_layers, s.bottom_solid_layers, s.extrusion_width);
}

// The part of each island's solid infill bridged over the sparse infill of the layers below.
std::vector<ExPolygons> internal_bridges(const std::vector<FdmLayerInput>& layers,
                                         const std::vector<std::vector<IslandPlan>>& plans,
                                         const std::vector<ExPolygons>& sparse, std::size_t k,
                                         const FdmToolpathSettings& s) {
  std::vector<ExPolygons> out(plans[k].size());
  const std::vector<std::size_t> spanned = spanned_layers(layers, k, s);
  if (spanned.empty()) return out;
  std::vector<const ExPolygons*> lower;
  for (std::size_t j : spanned) lower.push_back(&sparse[j]);
  const double width =
      bridge_flow(s.bridges, s.extrusion_width, bead_spacing(s.extrusion_width, layers[k].height)).width;
  for (std::size_t i = 0; i < plans[k].size(); ++i) out[i] = internal_bridge(plans[k][i].solid, lower, width);
  return out;
}

// The second pass over one layer: the skirt, then the islands nearest-next by their outer
// boundary's nearest vertex (once an object is started, its islands first). `support`: what
// carries the perimeters (null: no overhangs).
void print_layer(const FdmLayerInput& in, const std::vector<IslandPlan>& plans, const std::vector<ExPolygons>& internal,
                 const ExPolygons* support, std::size_t k, const FdmToolpathSettings& s, const Eigen::Vector2d& rear,
                 PrintLayer& pl) {
  const ExPolygons& region = in.region;
  // Each layer starts from its bounding box's corner, so that layers are independent
  // (parallel, and the same output for any thread count).
  Eigen::Vector2d position = region.front().outer.front();
  for (const ExPolygon& e : region)
    for (const auto& p : e.outer) position = position.cwiseMin(p);
  if (k == 0 && s.skirts > 0) {
    const std::vector<ExtrusionPath> skirt = skirt_paths(region, s, position);
    pl.paths.insert(pl.paths.end(), skirt.begin(), skirt.end());
  }
  auto object_of = [&](std::size_t i) { return i < in.island_object.size() ? in.island_object[i] : -1; };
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
        island_paths(plans[best], internal[best], static_cast<int>(k), s, support, rear, position, pl);
    // Travels inside the island need no retraction; the first one arrives from outside.
    const ExPolygons island{region[best]};
    for (std::size_t i = 1; i < paths.size(); ++i)
      paths[i].travel_leaves_part = !segment_inside(island, path_end(paths[i - 1]), paths[i].points.front());
    for (ExtrusionPath& path : paths) path.object = current;
    pl.paths.insert(pl.paths.end(), paths.begin(), paths.end());
  }
}

}  // namespace

std::vector<PrintLayer> plan_fdm_toolpaths(const std::vector<FdmLayerInput>& layers, const FdmToolpathSettings& s,
                                           FdmStats* stats) {
  std::vector<ExPolygons> regions;
  for (const FdmLayerInput& l : layers) regions.push_back(l.region);
  const std::vector<SolidMask> masks = solid_masks(regions, s.top_solid_layers, s.bottom_solid_layers);
  // One point behind the whole part for rear (and aligned) seams.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const FdmLayerInput& l : layers)
    for (const ExPolygon& e : l.region)
      for (const auto& p : e.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d rear = hi.x() >= lo.x() ? rear_reference(lo, hi) : Eigen::Vector2d::Zero();
  // First pass: perimeters and infill areas (an internal bridge needs the sparse infill of
  // the layers below); second pass: internal bridges and the paths.
  std::vector<std::vector<IslandPlan>> plans(layers.size());
  parallel_for(layers.size(), s.threads, [&](std::size_t k) {
    for (const ExPolygon& island : layers[k].region) plans[k].push_back(start_island(island, s, layers[k].height));
  });
  const std::vector<ExPolygons> shells =
      s.ensure_vertical_shell_thickness ? shell_solids(layers, plans, s) : std::vector<ExPolygons>{};
  std::vector<ExPolygons> sparse(layers.size());
  parallel_for(layers.size(), s.threads, [&](std::size_t k) {
    split_layer(layers, masks[k], shells.empty() ? masks[k].solid : shells[k], k, s, plans[k]);
    for (const IslandPlan& p : plans[k]) sparse[k].insert(sparse[k].end(), p.sparse.begin(), p.sparse.end());
  });
  std::vector<PrintLayer> out(layers.size());
  parallel_for(layers.size(), s.threads, [&](std::size_t k) {
    PrintLayer& pl = out[k];
    pl.z = layers[k].z;
    pl.height = layers[k].height;
    if (layers[k].region.empty()) return;
    const ExPolygons support =
        k > 0 && s.overhangs ? overhang_support(layers[k - 1].region, s.bridges.nozzle_diameter) : ExPolygons{};
    print_layer(layers[k], plans[k], internal_bridges(layers, plans, sparse, k, s),
                k > 0 && s.overhangs ? &support : nullptr, k, s, rear, pl);
  });
  if (stats)
    for (const std::vector<IslandPlan>& layer : plans) {
      double thin = 0.0;
      for (const IslandPlan& p : layer) thin += p.per.thin_area;
      stats->thin_area += thin;
      stats->thin_layers += thin > 0.0;
    }
  return out;
}

}  // namespace mlslice
