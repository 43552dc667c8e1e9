// vertical_shells() on hand-made layers: the solid layers of a box, top and bottom counts
// of 0 and 1, each layer's own spacing, and a wide new solid part touching a thin band.
#include "toolpath/vertical_shells.hpp"

#include <catch2/catch.hpp>

#include "support/polygons.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::rectangle;
using test::square;

namespace {

constexpr double kWidth = 0.45;  // mm, the extrusion width (opens the exposed surfaces)

// n layers of a 22 mm square, each with its infill area 1 mm inside and solid spacing 0.4 mm.
std::vector<ShellLayer> box(int n) {
  std::vector<ShellLayer> layers(static_cast<std::size_t>(n));
  for (ShellLayer& l : layers) {
    l.region = {{square(0, 0, 22), {}}};
    l.fill = {{square(1, 1, 20), {}}};
    l.spacing = 0.4;
  }
  return layers;
}

}  // namespace

TEST_CASE("vertical shells of a box: solid in its top and bottom layers and nothing between", "[toolpath][shells]") {
  const auto layers = box(10);
  const auto solid = vertical_shells(layers, 3, 2, kWidth);
  REQUIRE(solid.size() == layers.size());  // one result per layer
  for (std::size_t k = 0; k < solid.size(); ++k) {
    CAPTURE(k);
    const bool full = k < 2 || k >= 7;
    CHECK(area(solid[k]) == Approx(full ? 400.0 : 0.0).margin(1e-6));
  }
}

TEST_CASE("vertical shells with 0 or 1 top and bottom solid layers", "[toolpath][shells]") {
  const auto layers = box(6);
  // 0 and 0: nothing is solid, not even the ends of the part.
  for (const ExPolygons& s : vertical_shells(layers, 0, 0, kWidth)) CHECK(s.empty());
  // 1 and 1: the exposed top and bottom layers only, no neighbour reaches further.
  const auto one = vertical_shells(layers, 1, 1, kWidth);
  REQUIRE(one.size() == layers.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    CAPTURE(k);
    CHECK(area(one[k]) == Approx(k == 0 || k == 5 ? 400.0 : 0.0).margin(1e-6));
  }
  // 0 top, 2 bottom: the bottom two layers only; 2 top, 0 bottom: the top two only.
  const auto bottom_only = vertical_shells(layers, 0, 2, kWidth);
  const auto top_only = vertical_shells(layers, 2, 0, kWidth);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CAPTURE(k);
    CHECK(area(bottom_only[k]) == Approx(k < 2 ? 400.0 : 0.0).margin(1e-6));
    CHECK(area(top_only[k]) == Approx(k >= 4 ? 400.0 : 0.0).margin(1e-6));
  }
  CHECK(vertical_shells({}, 3, 3, kWidth).empty());
}

TEST_CASE("vertical shells: a neighbour's top reaches by its own spacing and the opening by the layer's",
          "[toolpath][shells]") {
  // Layers 0 and 1 the 22 mm square, layer 2 its left half: layer 1's top surface is the
  // right half, x >= 11. On layer 0 (2 top layers: it sees layer 1) that surface grows by
  // 1.05 x layer 1's spacing, then, a wide part, by 0.3 x 1.05 x layer 0's spacing (the
  // opening). The infill areas are the same on layers 0 and 1 (no thin shell from them).
  auto layers = box(3);
  layers[2].region = {{rectangle(0, 0, 11, 22), {}}};
  layers[2].fill = {{rectangle(1, 1, 9, 20), {}}};
  auto solid_width = [&](double s0, double s1) {
    layers[0].spacing = s0, layers[1].spacing = s1;
    return area(vertical_shells(layers, 2, 0, kWidth)[0]) / 20.0;  // the band is 20 mm tall
  };
  CHECK(solid_width(0.4, 0.2) == Approx(10 + 1.05 * 0.2 + 0.3 * 1.05 * 0.4).margin(0.003));
  CHECK(solid_width(0.2, 0.4) == Approx(10 + 1.05 * 0.4 + 0.3 * 1.05 * 0.2).margin(0.003));
}

TEST_CASE("vertical shells: a wide new solid part keeps its shape and a thin band touching it is dropped",
          "[toolpath][shells]") {
  // Layer 1's infill area lacks a 5 mm wide block along the left edge and a 0.3 mm band
  // from the block's side to the right: on layer 0 both would be solid (the shell there is
  // thin). The opening (shrink by half of 1.05 spacings, grow by 0.8) drops the band where
  // the spacing is 0.4 mm (0.3 < 1.05 x 0.4) and grows the block by 0.3 x 1.05 x 0.4 mm.
  auto layers = box(3);
  const ExPolygons block{{rectangle(1, 1, 5, 20), {}}}, band{{rectangle(6, 10, 10, 0.3), {}}};
  layers[1].fill = difference(difference(layers[1].fill, block), band);
  layers[2] = layers[1];
  const double grow = 0.3 * 1.05 * 0.4;
  {
    const ExPolygons solid = vertical_shells(layers, 2, 0, kWidth)[0];
    CHECK(area(solid) == Approx((5 + grow) * 20).margin(0.02));
    CHECK(contains(solid, {3.0, 10.0}));
    CHECK(contains(solid, {6.0 + 0.5 * grow, 5.0}));
    CHECK_FALSE(contains(solid, {6.0 + 1.5 * grow, 5.0}));
    CHECK_FALSE(contains(solid, {10.0, 10.15}));  // the band's middle
  }
  // At a 0.2 mm spacing the opening is narrower than the band: it stays solid too.
  layers[0].spacing = 0.2;
  const ExPolygons solid = vertical_shells(layers, 2, 0, kWidth)[0];
  CHECK(contains(solid, {10.0, 10.15}));
  CHECK(area(solid) > (5 + 0.3 * 1.05 * 0.2) * 20 + 0.9 * 10 * 0.3);
}
