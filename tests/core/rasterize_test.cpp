#include "core/rasterize.hpp"

#include <catch2/catch.hpp>
#include <numeric>

using namespace mlslice;

namespace {

// 0.1 mm pixels, 120 x 120, the grid offset from the coordinates by a third of a pixel.
PixelGrid offset_grid() {
  PixelGrid g;
  g.pixel = 0.1;
  g.x0 = -0.533;
  g.y0 = -0.467;
  g.width = 120;
  g.height = 120;
  return g;
}

}  // namespace

TEST_CASE("a square with a square hole has the expected pixel count within one row", "[raster]") {
  // 10 mm square with a 4 mm hole.
  const std::vector<std::vector<Eigen::Vector2d>> polys = {
      {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{3, 3}, {3, 7}, {7, 7}, {7, 3}},  // clockwise, but even-odd does not care
  };
  const PixelGrid g = offset_grid();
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

TEST_CASE("coverage is the exact area of each pixel inside the polygons", "[raster]") {
  const PixelGrid g = offset_grid();
  auto sum = [](const std::vector<float>& c) { return std::accumulate(c.begin(), c.end(), 0.0); };
  SECTION("a square with a square hole, either orientation of the hole") {
    const std::vector<Eigen::Vector2d> outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const std::vector<Eigen::Vector2d> hole_cw = {{3, 3}, {3, 7}, {7, 7}, {7, 3}};
    const std::vector<Eigen::Vector2d> hole_ccw(hole_cw.rbegin(), hole_cw.rend());
    for (const auto& hole : {hole_cw, hole_ccw}) {
      const auto cov = rasterize_coverage({outer, hole}, g);
      CHECK(sum(cov) * 0.01 == Approx(84.0).epsilon(1e-9));
      // Column 5 (x from -0.033 to 0.067 mm) is two thirds inside the square's left side.
      CHECK(cov[60 * 120 + 5] == Approx(0.067 / 0.1).epsilon(1e-5));
      CHECK(cov[60 * 120 + 20] == Approx(1.0));  // in the wall
      CHECK(cov[60 * 120 + 60] == Approx(0.0).margin(1e-6));  // in the hole
    }
  }
  SECTION("a slanted triangle, partly off the grid") {
    const std::vector<Eigen::Vector2d> tri = {{-2, 1}, {5.03, 2.17}, {1.3, 8.9}};
    const double area = 0.5 * std::abs((5.03 + 2) * (8.9 - 1) - (1.3 + 2) * (2.17 - 1));
    // The part with x < x0 is cut off: compare with the triangle clipped by hand through
    // the coverage of a grid wide enough to hold it all.
    PixelGrid wide = g;
    wide.x0 = -2.533;
    wide.width = 140;
    CHECK(sum(rasterize_coverage({tri}, wide)) * 0.01 == Approx(area).epsilon(1e-9));
    const auto cut = rasterize_coverage({tri}, g);
    const auto full = rasterize_coverage({tri}, wide);
    for (int r = 0; r < 120; ++r)
      for (int c = 0; c < 120; ++c) REQUIRE(cut[r * 120 + c] == Approx(full[r * 140 + c + 20]).margin(1e-6));
    for (float v : full) REQUIRE((v >= 0.0f && v <= 1.0f));
  }
}
