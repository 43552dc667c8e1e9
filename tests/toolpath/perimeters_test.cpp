#include "toolpath/perimeters.hpp"

#include <catch2/catch.hpp>

#include "support/polygons.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

TEST_CASE("perimeters: the first centre line half a width in, then one bead spacing each", "[toolpath][perimeters]") {
  const double a = 20, w = 0.45, s = bead_spacing(w, 0.2);
  CHECK(s == Approx(0.45 - 0.2 * (1 - 3.14159265358979323846 / 4)));
  const ExPolygons ring{{square(0, 0, a), {reversed(square(7, 7, 6))}}};
  const Perimeters p = make_perimeters(ring, 3, w, s);
  REQUIRE(p.loops.size() == 6);  // 3 around the outside, 3 around the hole
  for (const PerimeterLoop& l : p.loops) {
    const double inset = 0.5 * w + l.index * s;
    if (!l.hole) {
      CHECK(area(l.points) == Approx((a - 2 * inset) * (a - 2 * inset)).margin(1e-4));  // counter-clockwise
    } else {
      CHECK(area(l.points) == Approx(-(6 + 2 * inset) * (6 + 2 * inset)).margin(1e-4));  // clockwise
    }
  }
  // The infill area starts half a spacing inside the last loop.
  const double in = 0.5 * w + 2.5 * s;
  CHECK(area(p.inner) == Approx((a - 2 * in) * (a - 2 * in) - (6 + 2 * in) * (6 + 2 * in)).margin(1e-4));
  CHECK(p.thin_area == 0.0);
}

TEST_CASE("a part narrower than one extrusion width is reported, not dropped silently", "[toolpath][perimeters]") {
  const double w = 0.45;
  // A 10 mm square with a 0.3 mm wide, 5 mm long tab.
  const ExPolygons shape{{{{0, 0}, {10, 0}, {10, 4.85}, {15, 4.85}, {15, 5.15}, {10, 5.15}, {10, 10}, {0, 10}}, {}}};
  const Perimeters p = make_perimeters(shape, 2, w, bead_spacing(w, 0.2));
  CHECK(p.thin_area == Approx(5 * 0.3).epsilon(0.25));
  REQUIRE(!p.thin_at.empty());
  CHECK(p.thin_at.front().x() > 10.0);
}
