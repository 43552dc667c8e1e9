#pragma once
// One 8-bit greyscale PNG per layer (solid white, even-odd fill) for resin/DLP printers,
// encoded with libpng (io/encode_png.hpp), and a manifest.json beside them: in a folder, or in one zip.
#include <ostream>
#include <string>
#include <vector>

#include "core/rasterize.hpp"
#include "core/slicer.hpp"

namespace mlslice {

// TARGET/layer_00001.png ... (one per layer, the same grid for all) and
// TARGET/manifest.json (pixel size, grid, and each layer's z and file); a TARGET ending in
// .zip is one zip archive holding the same files instead (io/write_zip.hpp). The grid
// covers every layer's contours plus one pixel. Returns the grid used.
PixelGrid write_png_layers(const std::string& target, const std::vector<Layer>& layers, double pixel_size);

}  // namespace mlslice
