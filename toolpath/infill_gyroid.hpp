#pragma once
// Gyroid sparse infill (PrusaSlicer's `gyroid`): the layer at height z is the set of curves
// where the horizontal plane z cuts the gyroid surface
//   sin(x) cos(y) + sin(y) cos(z) + sin(z) cos(x) = 0,
// the surface scaled by gyroid_scale() mm per unit, fixed to the bed (so that the layers
// stack into one surface) and turned by the fill angle - 45° about the bed's origin
// (PrusaSlicer's correction: its default 45° gives the unturned surface). Lengths in mm.
#include "toolpath/infill.hpp"

namespace mlslice {

// mm per unit of the surface's coordinates at a bead spacing (mm) and a density in (0, 1]:
// spacing / (2.44 density), PrusaSlicer's factor, chosen so that the extruded length per
// area is about a rectilinear fill's at that density. The surface repeats every 2π times
// this along x, y and z.
double gyroid_scale(double spacing, double density);

// The curves of layer `params.z` clipped to `area` (pieces shorter than 0.8 spacing
// dropped), joined where the connector is short and stays inside when `params.connect`.
// `params.pattern` and `params.layer` are not used. The curves are polylines within
// 0.0125 mm of the exact curve.
std::vector<Polyline> gyroid_fill(const ExPolygons& area, const InfillParams& params);

// The gyroid's implicit function at a point of the bed (mm) and height z (mm) for `scale`
// (mm per unit) and fill angle: zero on the surface. Exposed for the tests.
double gyroid_value(const Eigen::Vector2d& p, double z, double scale, double angle_deg);

}  // namespace mlslice
