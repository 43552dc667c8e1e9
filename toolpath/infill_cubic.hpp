#pragma once
// Cubic sparse infill (PrusaSlicer's `cubic`): three sets of parallel lines at the fill
// angle + 0°, 60° and 120°, each set moving along its normal by z / √2 per mm of height
// (the middle set the other way), so that the layers stack into cubes standing on a
// corner: each set traces one family of the cubes' faces, planes at 54.7° to the bed.
// Lengths in mm, angles in degrees.
#include <array>

#include "toolpath/infill.hpp"

namespace mlslice {

// One set of parallel lines as parallel_lines() draws it.
struct CubicLineSet {
  double angle_deg = 0.0;  // direction of the lines
  double spacing = 0.0;    // mm between neighbouring lines: 3 spacing / density (a third each)
  double offset = 0.0;     // mm along the lines' normal at params.z: ±z / √2
};

// The three sets of layer `params.z` (PrusaSlicer's FillCubic: spacing and shift).
std::array<CubicLineSet, 3> cubic_line_sets(const InfillParams& params);

// The three sets clipped to `area`; when `params.connect`, neighbouring line ends of any set
// joined where the connector is at most two of rectilinear's spacings (spacing / density)
// long and stays inside. `params.pattern` and `params.layer` are not used.
std::vector<Polyline> cubic_fill(const ExPolygons& area, const InfillParams& params);

}  // namespace mlslice
