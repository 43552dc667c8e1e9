#include "core/rasterize.hpp"

#include <catch2/catch.hpp>
#include <numeric>

using namespace mlslice;

TEST_CASE("a square with a square hole has the expected pixel count within one row", "[raster]") {
  // 10 mm square with a 4 mm hole, 0.1 mm pixels, grid offset by a third of a pixel.
  const std::vector<std::vector<Eigen::Vector2d>> polys = {
      {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{3, 3}, {3, 7}, {7, 7}, {7, 3}},  // clockwise, but even-odd does not care
  };
  PixelGrid g;
  g.pixel = 0.1;
  g.x0 = -0.533;
  g.y0 = -0.467;
  g.width = 120;
  g.height = 120;
  const auto img = rasterize_even_odd(polys, g);
  const std::size_t solid = static_cast<std::size_t>(std::count(img.begin(), img.end(), 255));
  const double expected = (100.0 - 16.0) / (0.1 * 0.1);             // 8400 pixels
  CHECK(std::abs(static_cast<double>(solid) - expected) <= 100.0);  // one row of 10 mm
  // The hole's centre is empty, the wall solid; image row 0 is the top.
  auto at = [&](double x, double y) {
    const int c = static_cast<int>((x - g.x0) / g.pixel), r = g.height - 1 - static_cast<int>((y - g.y0) / g.pixel);
    return img[static_cast<std::size_t>(r * g.width + c)];
  };
  CHECK(at(5, 5) == 0);
  CHECK(at(1.5, 5) == 255);
  CHECK(at(5, 9.5) == 255);
  CHECK(at(11, 5) == 0);
}
