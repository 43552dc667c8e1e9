#pragma once
// PrusaSlicer's `ensure_vertical_shell_thickness` (2.5's discover_vertical_shells, one
// region): where a sloped wall would leave the shell over or under a layer's infill thinner
// than the solid layers, that part of the infill is made solid. It replaces the solid layers
// of toolpath/solid_layers.hpp (solid_masks) when on.
#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct ShellLayer {
  ExPolygons region;     // the layer's region (mm)
  ExPolygons fill;       // its infill area, inside the perimeters (mm)
  double spacing = 0.4;  // its solid infill's bead spacing (mm): from its own layer height
};

// Input: `layers` bottom first (regions and infill areas in mm, spacings in mm); `top` and
// `bottom`, the solid layer counts (0 or more); `width`, the extrusion width (mm).
// Output: one entry per layer, result.size() == layers.size() (empty input: empty output),
// result[k] the part of layer k's infill area to print solid (mm, inside layers[k].fill;
// empty where nothing is solid or the layer has no infill area):
// - its own exposed top and bottom (R_k − R_{k±1}, opened by a tenth of `width` as
//   PrusaSlicer's surface detection opens them), as the solid layers have them;
// - the exposed tops of the next `top` − 1 layers and the exposed bottoms of the previous
//   `bottom` − 1, each grown by 1.05 times that layer's own `spacing`;
// - what of its infill area is not infill on every one of those layers as well (there a
//   neighbour's perimeters lie over or under it: the shell is thin).
// The last two are opened (narrower than 1.05 `spacing` dropped) and grown by 0.3 × 1.05
// `spacing` into the infill area, with layer k's own spacing, as PrusaSlicer does (each
// layer's solid infill flow: a first layer or a variable layer height has its own).
// top or bottom 0 leaves that side out (0 and 0: nothing solid, the part's ends included);
// 1 leaves only the layer's own exposed surface on that side.
std::vector<ExPolygons> vertical_shells(const std::vector<ShellLayer>& layers, int top, int bottom, double width);

}  // namespace mlslice
