#pragma once
// Infill of a region: rectilinear (one direction, alternating per layer), grid (both
// directions every layer), concentric (inward offsets), gyroid (infill_gyroid.hpp) and
// cubic (infill_cubic.hpp), at a density in (0, 1]. Lengths in mm, angles in degrees.
#include <string>

#include "toolpath/polygon_set.hpp"

namespace mlslice {

enum class FillPattern { Rectilinear, Grid, Concentric, Gyroid, Cubic };
FillPattern parse_fill_pattern(const std::string& name);  // throws std::invalid_argument
const char* to_string(FillPattern p);

struct InfillParams {
  FillPattern pattern = FillPattern::Rectilinear;
  double density = 0.2;     // 1 = solid: lines `spacing` apart
  double angle_deg = 45.0;  // of layer 0; rectilinear turns 90° every layer
  double spacing = 0.45;    // centre-line spacing of solid fill (the bead spacing)
  int layer = 0;            // rectilinear alternates with it
  double z = 0.0;           // mm, the layer's top on the bed: gyroid and cubic follow it
  bool connect = true;  // join neighbouring lines with a connector that stays inside
};

// Centre lines of the fill. Lines lie on a grid fixed in bed coordinates (the same on every
// layer), clipped to `area`; closed loops (concentric) repeat their first point.
std::vector<Polyline> fill_region(const ExPolygons& area, const InfillParams& params);

// Parallel lines at `spacing`, angle `angle_deg`, at the distances (k + 1/2) spacing + offset
// from the bed's origin along their normal (-sin a, cos a), clipped to `area`; sorted by line,
// then along it.
std::vector<Polyline> parallel_lines(const ExPolygons& area, double spacing, double angle_deg, double offset = 0.0);

// Joins lines end to start where the connector is shorter than `max_gap` and stays inside
// `area`, reversing lines as needed (a zig-zag); returns the joined polylines.
// The connector may run up to `slack` (mm) outside `area`: the area of a sampled part's
// layer has edges that wobble by up to the marching's chord tolerance, which a straight
// connector along the edge crosses again and again (measured: on a rectangle whose edges
// zig-zag by 0.5 µm, rectilinear fill came out in 8 paths, gyroid in 6). Infill callers
// pass kConnectorSlack x the bead spacing (0.04 mm at 0.45 mm beads): along a perimeter the
// infill area already reaches into it by the infill overlap (a quarter width by default),
// so the connector stays on perimeter material; along a boundary between sparse and solid
// infill (no perimeter there) it may overlap the neighbouring fill by that much.
constexpr double kConnectorSlack = 0.1;
// Lines are joined where the connector is shorter than this many spacings (every fill,
// bridges included).
constexpr double kConnectorGap = 2.0;
std::vector<Polyline> connect_lines(std::vector<Polyline> lines, const ExPolygons& area, double max_gap,
                                    double slack = 0.0);

// Whether the segment a-b stays inside the region (crosses no boundary, midpoint inside).
bool segment_inside(const ExPolygons& area, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace mlslice
