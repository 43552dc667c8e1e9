#include "toolpath/solid_layers.hpp"

#include <catch2/catch.hpp>
#include <cmath>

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

TEST_CASE("a thin solid band along a wall is widened into the infill area", "[toolpath][solid]") {
  const ExPolygons fill{{square(0, 0, 20), {}}};
  const double w = 0.45;
  // A 0.3 mm band along the whole boundary: grows by 3 widths inwards (and is clipped outside).
  const ExPolygons band{{square(0, 0, 20), {reversed(square(0.3, 0.3, 19.4))}}};
  const double inside = 20 - 2 * (0.3 + 3 * w);
  CHECK(area(widen_narrow_solid(band, fill, w)) == Approx(400 - inside * inside).margin(1e-3));
  // A part wider than 6 widths is left as it is, and nothing is added next to it.
  const ExPolygons wide{{square(5, 5, 10), {}}};
  CHECK(area(widen_narrow_solid(wide, fill, w)) == Approx(100.0).margin(1e-6));
  // Both at once: only the band grows.
  ExPolygons both = band;
  both.push_back(wide.front());
  CHECK(area(widen_narrow_solid(both, fill, w)) == Approx(400 - inside * inside + 100).margin(1e-3));
  CHECK(widen_narrow_solid({}, fill, w).empty());
}

TEST_CASE("an exposed surface drops the slivers narrower than a fifth of a width", "[toolpath][solid]") {
  const double w = 0.45;
  const ExPolygons layer{{square(0, 0, 20), {}}};
  // The layer above 0.05 mm smaller all round (a contour's wobble): no top surface.
  CHECK(exposed_surface(layer, {{square(0.05, 0.05, 19.9), {}}}, w).empty());
  // Half of it above: the other half is the top surface, whole.
  CHECK(area(exposed_surface(layer, {{test::rectangle(0, 0, 10, 20), {}}}, w)) == Approx(200.0).margin(1e-6));
  CHECK(area(exposed_surface(layer, {}, w)) == Approx(400.0).margin(1e-6));
}

TEST_CASE("a wide solid part with an acute corner keeps its corner (PrusaSlicer's miter limit 5)",
          "[toolpath][solid]") {
  // A 30 degree wedge, 30 mm long: the opening moves its tip in by margin / sin 15° = 3.9
  // margins and grows it back; at the default limit 3 the tip would be cut off and taken
  // for a narrow part (then grown into the infill area), at PrusaSlicer's 5 it is restored.
  const double w = 0.45, half = 30 * std::tan(15 * M_PI / 180);
  const ExPolygons wedge{{{{50, 20}, {50 + half, 50}, {50 - half, 50}}, {}}};
  const ExPolygons fill{{square(0, 0, 100), {}}};
  CHECK(area(widen_narrow_solid(wedge, fill, w)) == Approx(area(wedge)).epsilon(1e-4));
}

TEST_CASE("solid masks with 0 or 1 top and bottom solid layers", "[toolpath][solid]") {
  const std::vector<ExPolygons> box(5, ExPolygons{{square(0, 0, 10), {}}});
  const auto none = solid_masks(box, 0, 0);
  REQUIRE(none.size() == box.size());
  for (const SolidMask& m : none) CHECK((m.solid.empty() && m.top_surface.empty()));
  const auto one = solid_masks(box, 1, 1);
  REQUIRE(one.size() == box.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    CAPTURE(k);
    CHECK(area(one[k].solid) == Approx(k == 0 || k == 4 ? 100.0 : 0.0).margin(1e-9));
    CHECK(area(one[k].top_surface) == Approx(k == 4 ? 100.0 : 0.0).margin(1e-9));
  }
  CHECK(solid_masks({}, 3, 3).empty());
}

TEST_CASE("a hollow part's thin shells are dropped and its own bottom kept", "[toolpath][solid]") {
  const double w = 0.45;
  // A 0.6 mm band (narrower than 2 widths) and a 5 mm block: the band goes, the block stays.
  const ExPolygons band{{test::rectangle(0, 0, 20, 0.6), {}}}, block{{test::rectangle(0, 5, 20, 5), {}}};
  ExPolygons both = band;
  both.push_back(block.front());
  CHECK(area(drop_thin_shells(both, {}, w)) == Approx(100.0).margin(1e-3));
  // The same band as the layer's own bottom surface is kept.
  CHECK(area(drop_thin_shells(both, band, w)) == Approx(112.0).margin(1e-3));
  CHECK(drop_thin_shells({}, band, w).empty());
}
