#pragma once
// Powder-bed (SLS/SLM) scan paths of a layer, as PySLM makes them: beam-compensated
// contours, extra contour passes, and hatch vectors of the remaining interior in lines,
// stripes or checkerboard islands.
#include <cstdint>
#include <string>

#include "core/scan_layer.hpp"
#include "toolpath/polygon_set.hpp"

namespace mlslice {

enum class HatchPattern { Lines, Stripes, Checkerboard };
HatchPattern parse_hatch_pattern(const std::string& name);  // throws std::invalid_argument

struct HatchSettings {
  double contour_offset = 0.0;   // mm inward: beam compensation (half the spot size)
  int contours = 0;              // extra contour passes inside the first
  double contour_spacing = 0.1;  // mm between contour passes
  double hatch_spacing = 0.0;    // mm; 0: no hatches
  double hatch_angle = 0.0;      // degrees, layer 0
  double hatch_rotation = 67.0;  // degrees added per layer
  double hatch_offset = 0.0;     // mm from the innermost contour to the hatched area
  HatchPattern pattern = HatchPattern::Lines;
  double stripe_width = 5.0, stripe_overlap = 0.1;  // mm (stripes)
  double island_size = 5.0, island_overlap = 0.1;   // mm (checkerboard)
  std::uint64_t seed = 1;                           // island visiting order
  bool hatches_first = false;
};

// The hatch angle of layer k: angle + k rotation, reduced to [0, 180).
double hatch_angle_of_layer(const HatchSettings& s, int layer);

struct HatchStats {
  double scan_length = 0.0;  // mm of hatch vectors
  double jump_length = 0.0;  // mm of jumps between consecutive hatch vectors
};

// One layer: `region` is the part's cross-section (the slicer's contours).
ScanLayer hatch_layer(const ExPolygons& region, double z, int layer, const HatchSettings& s,
                      HatchStats* stats = nullptr);

// The area the hatch vectors must lie in: the region offset inward by contour_offset,
// the extra passes and hatch_offset.
ExPolygons hatch_area(const ExPolygons& region, const HatchSettings& s);

// The islands (checkerboard) or stripes of a layer, before clipping: each cell with its
// own hatch angle. Exposed for the tiling tests.
struct HatchCell {
  ExPolygons area;  // grown by half the overlap on every side
  double angle_deg = 0.0;
};
std::vector<HatchCell> hatch_cells(const ExPolygons& area, double angle_deg, const HatchSettings& s);

}  // namespace mlslice
