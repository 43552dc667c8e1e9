#include "toolpath/infill.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/polygons.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

namespace {
double total_length(const std::vector<Polyline>& ls) {
  double t = 0;
  for (const auto& l : ls) t += length(l);
  return t;
}
}  // namespace

TEST_CASE("rectilinear lines lie inside the region at the set spacing", "[toolpath][infill]") {
  const ExPolygons ring{{square(0, 0, 20), {reversed(square(7, 7, 6))}}};
  const double w = 0.45, density = GENERATE(0.2, 0.5, 1.0);
  InfillParams p;
  p.density = density;
  p.spacing = w;
  p.connect = false;
  const auto lines = fill_region(ring, p);
  REQUIRE(!lines.empty());
  const ExPolygons grown = offset(ring, 1e-6);
  for (const auto& l : lines)
    for (const auto& q : l) REQUIRE(contains(grown, q));
  // At 45° the lines are w / density apart: their length is the area over the spacing,
  // up to one spacing's worth at the boundaries.
  const double spacing = w / density;
  CHECK(total_length(lines) == Approx(area(ring) / spacing).epsilon(0.03));
  // Neighbouring lines are one spacing apart (measured across the lines).
  const Eigen::Vector2d nrm(-std::sqrt(0.5), std::sqrt(0.5));
  std::vector<double> s;
  for (const auto& l : lines) s.push_back(l.front().dot(nrm));
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }), s.end());
  for (std::size_t i = 1; i < s.size(); ++i) CHECK(s[i] - s[i - 1] == Approx(spacing).margin(1e-5));
}

TEST_CASE("parallel lines move along their normal by the offset, sorted by line", "[toolpath][infill]") {
  const ExPolygons sq{{square(0, 0, 10), {}}};
  const double spacing = 1.5, offset = GENERATE(0.0, 0.4, -2.2, 7.0);
  const Eigen::Vector2d nrm(-std::sin(0.5), std::cos(0.5));  // lines at 0.5 rad
  const auto lines = parallel_lines(sq, spacing, 0.5 * 180.0 / 3.14159265358979323846, offset);
  REQUIRE(lines.size() > 5);
  double last = -INFINITY;
  for (const auto& l : lines) {
    const double s = l.front().dot(nrm), phase = (s - offset) / spacing - 0.5;
    CHECK(std::abs(phase - std::round(phase)) < 1e-6);  // at (k + 1/2) spacing + offset
    CHECK(s > last);                                    // one piece per line here, in order
    last = s;
  }
}

TEST_CASE("rectilinear infill turns 90 degrees every layer", "[toolpath][infill]") {
  const ExPolygons sq{{square(0, 0, 10), {}}};
  InfillParams p;
  p.connect = false;
  for (int layer : {0, 1}) {
    p.layer = layer;
    const auto lines = fill_region(sq, p);
    const Eigen::Vector2d d = (lines.front().back() - lines.front().front()).normalized();
    const double angle = std::atan2(d.y(), d.x()) * 180.0 / 3.14159265358979323846;
    const double expected = layer == 0 ? 45.0 : 135.0;
    CHECK(std::fmod(angle + 360.0, 180.0) == Approx(expected).margin(1e-6));
  }
}

TEST_CASE("connected lines stay inside, and keep the material", "[toolpath][infill]") {
  const ExPolygons ring{{square(0, 0, 20), {reversed(square(7, 7, 6))}}};
  InfillParams p;
  p.density = 0.3;
  p.connect = false;
  const auto loose = fill_region(ring, p);
  p.connect = true;
  const auto joined = fill_region(ring, p);
  CHECK(joined.size() < loose.size() / 3);  // far fewer travels
  for (const auto& l : joined)
    for (std::size_t i = 1; i < l.size(); ++i)
      REQUIRE(segment_inside(offset(ring, kConnectorSlack * p.spacing + 1e-5), l[i - 1], l[i]));
  // Connectors add at most one spacing per join.
  CHECK(total_length(joined) >= total_length(loose));
  CHECK(total_length(joined) < total_length(loose) + static_cast<double>(loose.size()) * 2 * 0.45 / 0.3);
}

TEST_CASE("grid and concentric infill stay inside and fill at the density", "[toolpath][infill]") {
  const ExPolygons sq{{square(0, 0, 20), {}}};
  const ExPolygons grown = offset(sq, 1e-5);
  InfillParams p;
  p.density = 0.25;
  p.connect = false;
  p.pattern = FillPattern::Grid;  // both directions at twice the spacing
  auto lines = fill_region(sq, p);
  for (const auto& l : lines)
    for (const auto& q : l) REQUIRE(contains(grown, q));
  CHECK(total_length(lines) == Approx(400.0 / (0.45 / 0.25)).epsilon(0.03));
  p.pattern = FillPattern::Concentric;  // loops 1.8 mm apart from the boundary in
  lines = fill_region(sq, p);
  REQUIRE(lines.size() == 6);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (const auto& q : lines[i]) REQUIRE(contains(grown, q));
    CHECK(length(lines[i]) == Approx(4 * (20 - 2 * 1.8 * static_cast<double>(i))).margin(1e-4));
  }
  CHECK(parse_fill_pattern("grid") == FillPattern::Grid);
  CHECK_THROWS_WITH(parse_fill_pattern("honeycomb"),
                    "unknown fill pattern 'honeycomb', expected rectilinear, grid, concentric, gyroid or cubic");
  for (FillPattern f :
       {FillPattern::Rectilinear, FillPattern::Grid, FillPattern::Concentric, FillPattern::Gyroid, FillPattern::Cubic})
    CHECK(parse_fill_pattern(to_string(f)) == f);
}

TEST_CASE("connectors join lines along a wavy edge, within the slack", "[toolpath][infill]") {
  // A 17 x 13 mm rectangle whose edges zig-zag by 0.5 µm every 0.3 mm, as the edges of a
  // layer marched on the MLS surface do (short chords of a curve): a connector along the
  // edge crosses it again and again. Without the slack rectilinear fill came out in 8
  // paths, gyroid in 6 (measured with kConnectorSlack = 0); with it, at most 2.
  Polygon wavy;
  auto edge = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const Eigen::Vector2d along = b - a, out(along.y(), -along.x());
    const int n = static_cast<int>(along.norm() / 0.3);
    for (int k = 0; k < n; ++k)
      wavy.push_back(a + along * (static_cast<double>(k) / n) + (k % 2 ? 5e-4 : 0.0) * out.normalized());
  };
  edge({0, 0}, {17, 0});
  edge({17, 0}, {17, 13});
  edge({17, 13}, {0, 13});
  edge({0, 13}, {0, 0});
  const ExPolygons area_{{wavy, {}}};
  InfillParams p;
  p.density = 0.2;
  p.pattern = GENERATE(FillPattern::Rectilinear, FillPattern::Gyroid);
  p.z = 1.0;
  CAPTURE(to_string(p.pattern));
  const auto lines = fill_region(area_, p);
  CHECK(lines.size() <= 2);
  const ExPolygons reach = offset(area_, kConnectorSlack * p.spacing + 1e-5);
  for (const auto& l : lines)
    for (std::size_t i = 1; i < l.size(); ++i) REQUIRE(segment_inside(reach, l[i - 1], l[i]));
}
