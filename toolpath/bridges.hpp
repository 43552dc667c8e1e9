#pragma once
// Bridges as PrusaSlicer 2.5 makes them (its detect_surfaces_type, process_external_surfaces
// and bridge_over_infill): where a layer's infill has nothing under it, it is printed as
// bridge infill, one direction of lines at 100 % with the bridging flow, anchored on the
// supported area around it.
// - External bridge: the part of a layer (above the first) over air, R_k − R_{k−1}, opened
//   by a tenth of the extrusion width (slivers of the contours' wobble dropped), inside the
//   island's infill area and at least one extrusion width wide there (mlslice's: see
//   bridges.cpp), grown by 3 mm (PrusaSlicer's EXTERNAL_INFILL_MARGIN) within that infill
//   area so that its lines reach onto the layer below: the anchors.
// - Internal bridge: solid infill over sparse infill (or an empty interior) on every layer
//   the bridge's thickness spans below, opened by three bridge widths (parts narrower than
//   six widths stay solid infill); not when the sparse infill is 100 %.
// Lengths in mm, angles in degrees counter-clockwise from +x.
#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct BridgeSettings {
  bool enabled = true;      // false: no bridges (every area keeps its plain solid infill)
  double angle_deg = 0.0;   // PrusaSlicer's bridge_angle: 0 automatic, else the lines' direction
  double flow_ratio = 1.0;  // PrusaSlicer's bridge_flow_ratio
  bool thick = true;        // PrusaSlicer's thick_bridges: a round thread, not a flat bead
  double nozzle_diameter = 0.4;
};

// How bridge lines are extruded (PrusaSlicer's bridging_flow). Thick: a round thread of
// diameter nozzle × sqrt(flow_ratio), its lines that diameter + 0.05 mm apart. Thin: the
// plain bead of the extrusion width at its plain spacing, its cross-section × flow_ratio.
struct BridgeFlow {
  double width = 0.4;     // the thread's diameter (thick) or the bead's width (thin)
  double spacing = 0.45;  // between neighbouring lines' centres
  bool round = true;
  double flow_ratio = 1.0;  // on the bead's cross-section (1 for a thick bridge)
};
BridgeFlow bridge_flow(const BridgeSettings& s, double extrusion_width, double bead_spacing);

// PrusaSlicer 2.5's EXTERNAL_INFILL_MARGIN: how far an external bridge grows into the
// supported infill around it.
constexpr double kBridgeAnchorMargin = 3.0;

// The part of a layer's region over air: its bottom surface (solid_layers.hpp's
// exposed_surface of the region over the layer below's), R_k − R_{k−1} opened by
// extrusion_width / 10.
ExPolygons over_air(const ExPolygons& region, const ExPolygons& below, double extrusion_width);

// An island's external bridges: `air` (over_air of its layer) within the island's infill
// area `fill` where at least one extrusion width wide, each piece grown by kBridgeAnchorMargin and clipped to `fill`;
// pieces whose grown areas overlap are one bridge (one direction), as PrusaSlicer groups them.
struct ExternalBridge {
  ExPolygons area;      // to fill with bridge lines: over air and its anchors
  ExPolygons over_air;  // the ungrown part over air (what the direction is detected on)
};
std::vector<ExternalBridge> external_bridges(const ExPolygons& fill, const ExPolygons& air, double extrusion_width);

// An island's internal bridge: the part of its `solid` infill over the sparse infill of each
// of `lower_sparse` (the layers the bridge's thickness spans below), opened by three bridge
// widths; empty if none.
ExPolygons internal_bridge(const ExPolygons& solid, const std::vector<const ExPolygons*>& lower_sparse,
                           double bridge_width);

// Bridge infill: parallel lines at `angle_deg`, `spacing` apart, clipped to `area` and joined
// into zig-zags where the connector stays inside.
std::vector<Polyline> bridge_lines(const ExPolygons& area, double angle_deg, double spacing);

}  // namespace mlslice
