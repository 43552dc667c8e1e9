#pragma once
// Layer files: CLI 2.0 (ASCII or binary), SLC 2.0, and an SVG contact sheet of the layers.
// Format facts in docs/formats.md. All written atomically (temporary + rename).
#include <string>
#include <vector>

#include "core/scan_layer.hpp"
#include "core/slicer.hpp"

namespace mlslice {

struct CliOptions {
  bool binary = false;
  double units = 1.0;  // mm per coordinate unit ($$UNITS)
  std::string label = "part1";
  bool stamp = false;  // write $$DATE (off by default: outputs stay byte-identical)
};

// z and the contour coordinates are in mm. dir 1 for outer boundaries (counter-
// clockwise), 0 for holes (clockwise); closed polylines repeat their first point.
void write_cli(const std::string& path, const std::vector<Layer>& layers, const CliOptions& options);

// Scan contours and hatches ($$HATCHES / long form 132 after the layer's polylines, or
// before them with hatches_first).
void write_cli(const std::string& path, const std::vector<ScanLayer>& layers, const CliOptions& options);

// The slicer's contours as scan layers (no hatches).
std::vector<ScanLayer> scan_layers(const std::vector<Layer>& layers);

// SLC 2.0, millimetres, one sampling-table entry (first z, layer thickness).
void write_slc(const std::string& path, const std::vector<Layer>& layers, double layer_thickness);

// A contact sheet: one cell per layer, outer boundaries blue, holes red, z beside each.
void write_svg(const std::string& path, const std::vector<Layer>& layers);

// The bounding box of all contour vertices (x, y) and layer heights (z).
BoundingBox layers_bounds(const std::vector<Layer>& layers);

}  // namespace mlslice
