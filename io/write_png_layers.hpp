#pragma once
// One 8-bit greyscale PNG per layer (solid white, even-odd fill) for resin/DLP printers,
// encoded with libpng, and a manifest.json beside them.
#include <string>
#include <vector>

#include "core/rasterize.hpp"
#include "core/slicer.hpp"

namespace mlslice {

// Writes one image (row-major, top row first) as an 8-bit greyscale PNG, atomically.
void write_png(const std::string& path, const std::vector<std::uint8_t>& pixels, int width, int height);

// DIR/layer_00001.png ... (one per layer, the same grid for all) and DIR/manifest.json
// (pixel size, grid, and each layer's z and file). The grid covers every layer's contours
// plus one pixel. Returns the grid used.
PixelGrid write_png_layers(const std::string& dir, const std::vector<Layer>& layers, double pixel_size);

}  // namespace mlslice
