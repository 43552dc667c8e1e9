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

// The exact fraction of each pixel's area inside the polygons under the even-odd rule (0..1,
// row-major, top row first): anti-aliased resin layers. Each edge adds the area to its right
// in every row it crosses (integrated in closed form, no supersampling); a row's prefix sum
// is the winding number averaged over the pixel, folded to even-odd (a triangle wave of
// period 2), which is exact wherever no two edges meet inside one pixel, whatever the
// polygons' orientations. Polygons may reach beyond the grid; what lies outside is cut off.
std::vector<float> rasterize_coverage(const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                                      const PixelGrid& grid);

}  // namespace mlslice
