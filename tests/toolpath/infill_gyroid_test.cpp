// Gyroid infill against the surface it cuts: every vertex inside the area and on the
// surface, the material per area at the density, the curves following z with the surface's
// period and fixed to the bed, and the same bytes for the same z.
#include "toolpath/infill_gyroid.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/infill_params.hpp"
#include "support/polygons.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

namespace {

constexpr double kPi = 3.14159265358979323846;

double total_length(const std::vector<Polyline>& ls) {
  double t = 0;
  for (const auto& l : ls) t += length(l);
  return t;
}

double distance_to(const std::vector<Polyline>& ls, const Eigen::Vector2d& q) {
  double best = INFINITY;
  for (const Polyline& l : ls)
    for (std::size_t i = 1; i < l.size(); ++i) {
      const Eigen::Vector2d a = l[i - 1], e = l[i] - a;
      const double t = e.squaredNorm() > 0 ? std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * e - q).norm());
    }
  return best;
}

// The largest distance from a vertex of `a` to the polylines `b`.
double farthest_vertex(const std::vector<Polyline>& a, const std::vector<Polyline>& b) {
  double worst = 0;
  for (const Polyline& l : a)
    for (const auto& q : l) worst = std::max(worst, distance_to(b, q));
  return worst;
}

std::vector<Polyline> moved(std::vector<Polyline> ls, const Eigen::Vector2d& by) {
  for (Polyline& l : ls)
    for (auto& q : l) q += by;
  return ls;
}

InfillParams gyroid(double density, double z) { return test::sparse_infill(FillPattern::Gyroid, density, z); }

}  // namespace

TEST_CASE("gyroid curves lie inside the area and on the gyroid surface", "[toolpath][infill][gyroid]") {
  const ExPolygons ring{{square(0, 0, 30), {reversed(square(10, 12, 8))}}};
  const ExPolygons grown = offset(ring, 1e-5);
  const double density = 0.2, scale = gyroid_scale(0.45, density);
  // In surface units: where the curves run along x, along y, and where the two forms meet
  // and the curves touch (π/4, 3π/4).
  const double z = scale * GENERATE(0.2, 0.5, 0.25 * kPi, 1.3, 2.1, 0.75 * kPi, 4.0);
  const double angle = GENERATE(45.0, 10.0);
  CAPTURE(z, angle);
  InfillParams p = gyroid(density, z);
  p.angle_deg = angle;
  p.connect = GENERATE(false, true);
  const auto lines = fill_region(ring, p);
  REQUIRE(total_length(lines) > 0.5 * area(ring) * density / 0.45);  // at least half the nominal
  // The implicit function changes by at most 2√2 per unit of distance (each partial derivative
  // is at most 2): a point within d mm of the surface has |g| <= 2√2 d / scale. Vertices of a
  // piece are on the surface (up to Clipper's 1 nm grid); the midpoints of its segments
  // within the 0.0125 mm chord tolerance; the connectors are not on it.
  const double on_surface = 2.0 * std::sqrt(2.0) * 2e-6 / scale, chord = 2.0 * std::sqrt(2.0) * 0.0125 / scale;
  std::size_t segments = 0;
  for (const auto& l : lines)
    for (std::size_t i = 0; i < l.size(); ++i) {
      REQUIRE(contains(grown, l[i]));
      if (p.connect || i == 0) continue;
      const bool interior = i + 1 < l.size();
      if (interior) CHECK(std::abs(gyroid_value(l[i], z, scale, angle)) < on_surface);
      CHECK(std::abs(gyroid_value(0.5 * (l[i - 1] + l[i]), z, scale, angle)) < chord);
      ++segments;
    }
  // Points by the chord tolerance, not by count: at 20 % the curves bend over about a mm,
  // and the segments average more than 0.1 mm.
  if (!p.connect) CHECK(total_length(lines) / static_cast<double>(segments) > 0.1);
  // Connected pieces stay inside, connectors within kConnectorSlack of the bead spacing.
  const ExPolygons reach = offset(ring, kConnectorSlack * p.spacing + 1e-5);
  if (p.connect)
    for (const auto& l : lines)
      for (std::size_t i = 1; i < l.size(); ++i) REQUIRE(segment_inside(reach, l[i - 1], l[i]));
}

TEST_CASE("gyroid infill lays the material of its density", "[toolpath][infill][gyroid]") {
  // The gyroid's curves are longer per area on some layers than on others: 0.90 to 1.13 of
  // rectilinear lines at the same density with PrusaSlicer's factor 2.44, 0.955 on average
  // over a period (the surface's own geometry, computed from the exact curves). Each layer
  // is checked against that range, widened by 3 % for the 40 mm square's boundary (pieces
  // cut off, bits shorter than 0.8 spacings dropped); the period's mean to 3 %.
  const ExPolygons sq{{square(0, 0, 40), {}}};
  const double density = GENERATE(0.1, 0.2, 0.4), scale = gyroid_scale(0.45, density);
  CAPTURE(density);
  const int steps = 24;
  double sum = 0;
  for (int i = 0; i < steps; ++i) {
    const double z = 2.0 * kPi * scale * (i + 0.5) / steps;
    const double ratio = total_length(fill_region(sq, gyroid(density, z))) * 0.45 / (area(sq) * density);
    CAPTURE(z, ratio);
    CHECK(ratio > 0.90 * 0.97);
    CHECK(ratio < 1.13 * 1.03);
    sum += ratio;
  }
  CHECK(sum / steps == Approx(0.955).epsilon(0.03));
}

TEST_CASE("gyroid curves follow z and repeat every 2 pi scale, fixed to the bed", "[toolpath][infill][gyroid]") {
  const ExPolygons sq{{square(0, 0, 12), {}}};
  const double density = 0.2, scale = gyroid_scale(0.45, density), period = 2.0 * kPi * scale;
  const double z = GENERATE(0.3, 1.1, 2.9);
  CAPTURE(z);
  const auto here = fill_region(sq, gyroid(density, z));
  REQUIRE(!here.empty());
  // A period up, the same curves (to the chord tolerance: the points are refined afresh).
  const auto above = fill_region(sq, gyroid(density, z + period));
  CHECK(farthest_vertex(here, above) < 0.0125);
  CHECK(farthest_vertex(above, here) < 0.0125);
  // Half a period up, the surface is the one at z moved by half a period along x and y
  // (g(x, y, z + π) = g(x + π, y + π, z)): the curves move with z. A square well inside the
  // moved one (by more than the 0.36 mm of a dropped piece) has only curves of the moved set.
  const ExPolygons inner{{square(4, 4, 5), {}}};
  const auto half = fill_region(inner, gyroid(density, z + 0.5 * period));
  REQUIRE(!half.empty());
  CHECK(farthest_vertex(half, moved(here, {0.5 * period, 0.5 * period})) < 0.0125);
  CHECK(farthest_vertex(half, here) > 0.2);
  // Fixed to the bed: the area moved by a period gives the curves moved by it.
  const ExPolygons far{{moved({sq.front().outer}, {period, -period}).front(), {}}};
  CHECK(farthest_vertex(fill_region(far, gyroid(density, z)), moved(here, {period, -period})) < 0.0125);
}
