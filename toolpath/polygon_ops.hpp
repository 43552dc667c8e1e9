#pragma once
// Boolean operations and offsets on regions (Clipper underneath; no Clipper type here).
#include "toolpath/polygon_set.hpp"

namespace mlslice {

enum class FillRule { NonZero, EvenOdd };
enum class JoinType { Round, Miter, Square };

// The region enclosed by closed polygons under the fill rule.
ExPolygons union_polygons(const std::vector<Polygon>& polygons, FillRule rule);

ExPolygons union_regions(const ExPolygons& a);
ExPolygons intersection(const ExPolygons& a, const ExPolygons& b);
ExPolygons difference(const ExPolygons& a, const ExPolygons& b);

// PrusaSlicer's default miter limit (ClipperUtils.hpp's DefaultMiterLimit): a mitred
// corner is cut off at this many |delta| from its vertex.
constexpr double kDefaultMiterLimit = 3.0;

// Offset by delta mm (< 0 inward). Round joins are approximated to `arc_tolerance` mm
// (the area error of a rounded corner is below arc_tolerance times its arc length); mitred
// ones are cut at kDefaultMiterLimit.
ExPolygons offset(const ExPolygons& regions, double delta, JoinType join = JoinType::Miter,
                  double arc_tolerance = 0.005);

// Offset by delta mm with mitred corners cut at `miter_limit` × |delta| from the vertex.
ExPolygons offset_miter(const ExPolygons& regions, double delta, double miter_limit);

// Opening (offset -d then +d): removes every part narrower than 2d.
ExPolygons opening(const ExPolygons& regions, double d);

// The parts of open polylines inside the regions.
std::vector<Polyline> clip_polylines(const std::vector<Polyline>& lines, const ExPolygons& regions);

// Vertices closer than `distance` mm merged, collinear ones dropped (Clipper's CleanPolygons).
ExPolygons simplify(const ExPolygons& regions, double distance);

}  // namespace mlslice
