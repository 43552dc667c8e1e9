#pragma once
// Even-odd rasterisation of closed polygons onto a pixel grid (resin/DLP layer images): a
// pixel is solid when its centre lies inside an odd number of polygons, so holes stay open
// whatever their orientation.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mlslice {

struct PixelGrid {
  double x0 = 0.0, y0 = 0.0;  // the lower-left corner of pixel column 0, bottom row (mm)
  double pixel = 0.05;        // mm
  int width = 0, height = 0;
};

// Row-major, top row first (image order), 255 solid, 0 empty.
std::vector<std::uint8_t> rasterize_even_odd(const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                                             const PixelGrid& grid);

}  // namespace mlslice
