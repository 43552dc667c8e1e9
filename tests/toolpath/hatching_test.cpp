#include "toolpath/hatching.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/polygons.hpp"
#include "toolpath/infill.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

namespace {
const double kPi = 3.14159265358979323846;
const ExPolygons kRing{{square(0, 0, 20), {reversed(square(6, 7, 5))}}};
}  // namespace

TEST_CASE("hatches lie inside the compensated region, one spacing apart", "[toolpath][hatch]") {
  HatchSettings s;
  s.contour_offset = 0.05;
  s.contours = 2;
  s.contour_spacing = 0.1;
  s.hatch_offset = 0.03;
  s.hatch_spacing = GENERATE(0.08, 0.1, 0.25);
  s.pattern = GENERATE(HatchPattern::Lines, HatchPattern::Stripes, HatchPattern::Checkerboard);
  const ExPolygons hatched = hatch_area(kRing, s);
  CHECK(area(hatched) == Approx(std::pow(20 - 2 * 0.28, 2) - std::pow(5 + 2 * 0.28, 2)).epsilon(1e-6));
  const ExPolygons tolerance = offset(hatched, 1e-6);
  const ScanLayer l = hatch_layer(kRing, 0.0, 3, s);
  REQUIRE(!l.hatches.empty());
  for (const HatchSegment& h : l.hatches) REQUIRE(segment_inside(tolerance, h[0], h[1]));
  // Contours: the compensated one and two passes, each around the outside and the hole.
  REQUIRE(l.polylines.size() == 6);
  CHECK(area(l.polylines[0].points) == Approx(19.9 * 19.9).margin(1e-6));
  // Consecutive parallel vectors of a row change are one spacing apart.
  int checked = 0;
  for (std::size_t i = 1; i < l.hatches.size(); ++i) {
    const Eigen::Vector2d u = (l.hatches[i][1] - l.hatches[i][0]).normalized();
    const Eigen::Vector2d e = l.hatches[i - 1][1] - l.hatches[i - 1][0];
    if (std::abs(u.x() * e.y() - u.y() * e.x()) > 1e-9 * e.norm()) continue;  // an island's turn
    const Eigen::Vector2d w = l.hatches[i][0] - l.hatches[i - 1][0];
    const double gap = std::abs(u.x() * w.y() - u.y() * w.x());
    if (gap < 1e-9) continue;  // the same row, past a hole
    const double rows = gap / s.hatch_spacing;
    // A multiple of the spacing, to Clipper's 1 nm grid at both ends.
    CHECK(std::abs(gap - std::round(rows) * s.hatch_spacing) < 2e-6);
    checked += std::round(rows) == 1.0;
  }
  CHECK(checked > 10);
}

TEST_CASE("the hatch angle of layer k is angle + k rotation mod 180", "[toolpath][hatch]") {
  HatchSettings s;
  s.hatch_spacing = 0.2;
  s.hatch_angle = 30.0;
  s.hatch_rotation = 67.0;
  for (int k = 0; k < 6; ++k) {
    const ScanLayer l = hatch_layer(kRing, 0.0, k, s);
    REQUIRE(!l.hatches.empty());
    const Eigen::Vector2d d = l.hatches.front()[1] - l.hatches.front()[0];
    const double angle = std::fmod(std::atan2(d.y(), d.x()) * 180.0 / kPi + 360.0, 180.0);
    CHECK(angle == Approx(std::fmod(30.0 + 67.0 * k, 180.0)).margin(1e-6));
    CHECK(hatch_angle_of_layer(s, k) == Approx(std::fmod(30.0 + 67.0 * k, 180.0)));
  }
}

TEST_CASE("the scan length is the area over the spacing", "[toolpath][hatch]") {
  HatchSettings s;
  s.hatch_spacing = 0.1;
  HatchStats st;
  hatch_layer(kRing, 0.0, 1, s, &st);
  CHECK(st.scan_length == Approx(area(kRing) / 0.1).epsilon(0.02));
  CHECK(st.jump_length > 0.0);
}

TEST_CASE("islands and stripes tile the region, overlapping by the set overlap only", "[toolpath][hatch]") {
  HatchSettings s;
  s.pattern = GENERATE(HatchPattern::Checkerboard, HatchPattern::Stripes);
  s.island_size = 3.0;
  s.stripe_width = 4.0;
  s.island_overlap = s.stripe_overlap = 0.0;
  const double angle = 20.0;
  auto cells = hatch_cells(kRing, angle, s);
  REQUIRE(cells.size() > 4);
  double sum = 0;
  ExPolygons all;
  for (const HatchCell& c : cells) {
    sum += area(c.area);
    all.insert(all.end(), c.area.begin(), c.area.end());
  }
  // No overlap: the cells' areas add up to the region's, and their union is the region.
  CHECK(sum == Approx(area(kRing)).epsilon(1e-9));
  CHECK(area(union_regions(all)) == Approx(area(kRing)).epsilon(1e-9));
  CHECK(area(difference(kRing, union_regions(all))) < 1e-9);
  // With an overlap g, each cell grows by g/2 on every side inside the region: the excess
  // is at most the cells' perimeters x g/2.
  s.island_overlap = s.stripe_overlap = 0.2;
  double grown = 0, perimeter = 0;
  for (const HatchCell& c : hatch_cells(kRing, angle, s)) grown += area(c.area);
  for (const HatchCell& c : cells)
    for (const Polygon& b : boundaries(c.area))
      for (std::size_t i = 0; i < b.size(); ++i) perimeter += (b[(i + 1) % b.size()] - b[i]).norm();
  CHECK(grown > area(kRing));
  CHECK(grown - area(kRing) <= 0.5 * 0.2 * perimeter + 1e-9);
  if (s.pattern == HatchPattern::Checkerboard) {
    // Neighbouring islands are turned 90° from each other.
    int turned = 0;
    for (const HatchCell& c : cells) turned += std::abs(c.angle_deg - angle) > 1e-9;
    CHECK(turned > 0);
    CHECK(turned < static_cast<int>(cells.size()));
  }
}

TEST_CASE("stripes keep vectors short, and islands are visited in a seeded order", "[toolpath][hatch]") {
  HatchSettings s;
  s.hatch_spacing = 0.1;
  s.pattern = HatchPattern::Stripes;
  s.stripe_width = 4.0;
  s.stripe_overlap = 0.1;
  for (const HatchSegment& h : hatch_layer(kRing, 0.0, 0, s).hatches) CHECK((h[1] - h[0]).norm() <= 4.1 + 1e-9);
  s.pattern = HatchPattern::Checkerboard;
  const auto a = hatch_layer(kRing, 0.0, 0, s).hatches, b = hatch_layer(kRing, 0.0, 0, s).hatches;
  s.seed = 2;
  const auto c = hatch_layer(kRing, 0.0, 0, s).hatches;
  REQUIRE(a.size() == b.size());
  CHECK(a.front()[0] == b.front()[0]);
  CHECK(!(a.front()[0] == c.front()[0]));
  CHECK_THROWS_WITH(parse_hatch_pattern("spiral"),
                    "unknown hatch pattern 'spiral', expected lines, stripes or checkerboard");
}
