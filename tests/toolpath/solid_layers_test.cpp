#include "toolpath/solid_layers.hpp"

#include <catch2/catch.hpp>

#include "support/polygons.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

TEST_CASE("a box is solid in its top and bottom layers only", "[toolpath][solid]") {
  const std::vector<ExPolygons> box(10, ExPolygons{{square(0, 0, 10), {}}});
  const auto m = solid_masks(box, 3, 2);
  for (int k = 0; k < 10; ++k) {
    CAPTURE(k);
    const bool solid = k < 2 || k >= 7;
    CHECK(area(m[static_cast<std::size_t>(k)].solid) == Approx(solid ? 100.0 : 0.0).margin(1e-9));
    CHECK(area(m[static_cast<std::size_t>(k)].top_surface) == Approx(k == 9 ? 100.0 : 0.0).margin(1e-9));
  }
}

TEST_CASE("an overhang is solid above it, a step is solid below it", "[toolpath][solid]") {
  // Layers 0-4: a 10 mm square; layers 5-9: a 20 mm square over it (an overhang).
  std::vector<ExPolygons> part;
  for (int k = 0; k < 10; ++k) part.push_back({{k < 5 ? square(5, 5, 10) : square(0, 0, 20), {}}});
  const auto m = solid_masks(part, 2, 3);
  // Layers 5, 6, 7: the overhanging ring (400 - 100) is bottom solid.
  for (int k = 5; k <= 7; ++k) CHECK(area(m[static_cast<std::size_t>(k)].solid) == Approx(300.0).margin(1e-6));
  CHECK(area(m[8].solid) == Approx(400.0).margin(1e-6));  // within 2 of the top
  CHECK(area(m[4].solid) == Approx(0.0).margin(1e-9));    // covered above, not a top
  CHECK(area(m[4].top_surface) == Approx(0.0).margin(1e-9));
  CHECK(area(m[9].top_surface) == Approx(400.0).margin(1e-6));
}
