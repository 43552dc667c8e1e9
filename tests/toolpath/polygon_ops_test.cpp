// Offsets and booleans against exact areas. Clipper works on a 1 nm integer grid, so an
// area is exact to about perimeter x 1e-6 mm; round joins to the arc tolerance (5 µm).
#include "toolpath/polygon_ops.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/polygons.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

namespace {
const double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("an inward offset d of a square of side a has area (a - 2d)^2", "[toolpath][offset]") {
  const double a = GENERATE(1.0, 10.0, 37.5);
  const double d = GENERATE(0.1, 0.225, 0.45);
  const ExPolygons sq{{square(0, 0, a), {}}};
  for (JoinType j : {JoinType::Miter, JoinType::Round, JoinType::Square}) {
    // Inward, the corners of a convex polygon are not rounded: exact for every join.
    const ExPolygons in = offset(sq, -d, j);
    REQUIRE(in.size() == 1);
    CHECK(area(in) == Approx((a - 2 * d) * (a - 2 * d)).margin(4 * a * 1e-6));
  }
  // Outward with round joins: a² + 4ad + πd², the arcs within the arc tolerance.
  const ExPolygons out = offset(sq, d, JoinType::Round, 0.005);
  // Clipper rounds the number of steps per corner up to whole ones: measured deficit up to
  // 1.1 x tolerance x arc length (d = 0.1 mm).
  CHECK(std::abs(area(out) - (a * a + 4 * a * d + kPi * d * d)) < 1.5 * 0.005 * 2 * kPi * d);
  // Outward mitred: the square grows to side a + 2d.
  CHECK(area(offset(sq, d, JoinType::Miter)) == Approx((a + 2 * d) * (a + 2 * d)).margin(4 * a * 1e-6));
}

TEST_CASE("an inward offset of a square ring shrinks the outer and grows the hole", "[toolpath][offset]") {
  const double a = 20, b = 8, d = 0.45;
  const ExPolygons ring{{square(0, 0, a), {reversed(square(6, 6, b))}}};
  CHECK(area(ring) == Approx(a * a - b * b));
  const ExPolygons in = offset(ring, -d, JoinType::Miter);
  REQUIRE(in.size() == 1);
  REQUIRE(in[0].holes.size() == 1);
  CHECK(area(in) == Approx((a - 2 * d) * (a - 2 * d) - (b + 2 * d) * (b + 2 * d)).margin(1e-4));
  // Offsetting past half the wall thickness (6 mm) leaves nothing.
  CHECK(offset(ring, -3.01, JoinType::Miter).empty());
}

TEST_CASE("union, intersection and difference of squares", "[toolpath][boolean]") {
  const ExPolygons a{{square(0, 0, 2), {}}}, b{{square(1, 1, 2), {}}};
  CHECK(area(intersection(a, b)) == Approx(1.0));
  CHECK(area(difference(a, b)) == Approx(3.0));
  ExPolygons both = a;
  both.insert(both.end(), b.begin(), b.end());
  CHECK(area(union_regions(both)) == Approx(7.0));
  // Even-odd and nonzero differ on a square inside a same-direction square.
  const std::vector<Polygon> nested{square(0, 0, 4), square(1, 1, 2)};
  CHECK(area(union_polygons(nested, FillRule::NonZero)) == Approx(16.0));
  CHECK(area(union_polygons(nested, FillRule::EvenOdd)) == Approx(12.0));
}

TEST_CASE("polylines are clipped to the region, holes included", "[toolpath][boolean]") {
  const ExPolygons ring{{square(0, 0, 10), {reversed(square(4, 4, 2))}}};
  const auto parts = clip_polylines({{{-1, 5}, {11, 5}}}, ring);
  REQUIRE(parts.size() == 2);
  double total = 0;
  for (const auto& p : parts) total += length(p);
  CHECK(total == Approx(8.0));
}
