#include "toolpath/bridges.hpp"

#include <algorithm>
#include <cmath>

#include "toolpath/infill.hpp"
#include "toolpath/polygon_ops.hpp"
#include "toolpath/solid_layers.hpp"

namespace mlslice {

namespace {

// PrusaSlicer's BRIDGE_EXTRA_SPACING: the air between neighbouring round threads.
constexpr double kBridgeExtraSpacing = 0.05;
// The narrowest part of an external bridge inside the infill area, in extrusion widths.
constexpr double kMinBridgeWidth = 1.0;
// PrusaSlicer's bridge_over_infill: spans narrower than twice three bridge widths are not bridged.
constexpr double kInternalBridgeOpening = 3.0;

}  // namespace

BridgeFlow bridge_flow(const BridgeSettings& s, double extrusion_width, double bead_spacing) {
  BridgeFlow f;
  if (s.thick) {
    f.width = s.nozzle_diameter * std::sqrt(s.flow_ratio);
    f.spacing = f.width + kBridgeExtraSpacing;
    f.round = true;
    f.flow_ratio = 1.0;
  } else {
    f.width = extrusion_width;
    f.spacing = bead_spacing;
    f.round = false;
    f.flow_ratio = s.flow_ratio;
  }
  return f;
}

ExPolygons over_air(const ExPolygons& region, const ExPolygons& below, double extrusion_width) {
  return exposed_surface(region, below, extrusion_width);
}

std::vector<ExternalBridge> external_bridges(const ExPolygons& fill, const ExPolygons& air, double extrusion_width) {
  // Opened again once inside the infill area, by half a width: a strip narrower than one
  // bead there rests on the perimeters beside it (a departure from PrusaSlicer, for
  // sampled parts: their contours' wobble and rounded edges leave such strips at the rim,
  // which the anchor margin would grow into 3 mm bands of bridge infill).
  const ExPolygons seed = opening(intersection(fill, air), kMinBridgeWidth * extrusion_width / 2.0);
  std::vector<ExPolygons> grown;
  for (const ExPolygon& piece : seed)
    grown.push_back(intersection(offset(ExPolygons{piece}, kBridgeAnchorMargin, JoinType::Miter), fill));
  // Group the pieces whose grown areas overlap (each group's lowest index names it).
  std::vector<std::size_t> group(seed.size());
  for (std::size_t i = 0; i < seed.size(); ++i) group[i] = i;
  for (std::size_t i = 0; i < seed.size(); ++i)
    for (std::size_t j = i + 1; j < seed.size(); ++j)
      if (group[j] != group[i] && !intersection(grown[i], grown[j]).empty()) {
        const std::size_t from = std::max(group[i], group[j]), to = std::min(group[i], group[j]);
        for (std::size_t& g : group)
          if (g == from) g = to;
      }
  std::vector<ExternalBridge> out;
  for (std::size_t g = 0; g < seed.size(); ++g) {
    ExternalBridge b;
    ExPolygons area;
    for (std::size_t i = 0; i < seed.size(); ++i)
      if (group[i] == g) {
        b.over_air.push_back(seed[i]);
        area.insert(area.end(), grown[i].begin(), grown[i].end());
      }
    if (b.over_air.empty()) continue;
    b.area = union_regions(area);
    if (!b.area.empty()) out.push_back(std::move(b));
  }
  return out;
}

ExPolygons internal_bridge(const ExPolygons& solid, const std::vector<const ExPolygons*>& lower_sparse,
                           double bridge_width) {
  if (solid.empty() || lower_sparse.empty()) return {};
  ExPolygons over = solid;
  for (const ExPolygons* sparse : lower_sparse) {
    over = intersection(over, *sparse);
    if (over.empty()) return {};
  }
  return intersection(opening(over, kInternalBridgeOpening * bridge_width), solid);
}

std::vector<Polyline> bridge_lines(const ExPolygons& area, double angle_deg, double spacing) {
  std::vector<Polyline> lines = parallel_lines(area, spacing, angle_deg);
  return connect_lines(std::move(lines), area, kConnectorGap * spacing, kConnectorSlack * spacing);
}

}  // namespace mlslice
