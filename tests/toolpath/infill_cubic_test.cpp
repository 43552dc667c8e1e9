// Cubic infill: three sets of lines at the fill angle + 0°, 60°, 120°, each moving with z
// so that the layers stack into cubes on a corner; inside the area, at the density, and the
// same bytes for the same z.
#include "toolpath/infill_cubic.hpp"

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

InfillParams cubic(double density, double z) { return test::sparse_infill(FillPattern::Cubic, density, z); }

double total_length(const std::vector<Polyline>& ls) {
  double t = 0;
  for (const auto& l : ls) t += length(l);
  return t;
}

// The line's direction in [0, 180) degrees.
double direction_deg(const Polyline& l) {
  const Eigen::Vector2d d = l.back() - l.front();
  return std::fmod(std::atan2(d.y(), d.x()) * 180.0 / kPi + 360.0, 180.0);
}

}  // namespace

TEST_CASE("cubic: three line sets at 0, 60 and 120 degrees to the fill angle, moving with z",
          "[toolpath][infill][cubic]") {
  InfillParams p = cubic(0.2, 1.4);
  p.angle_deg = 45.0;
  const auto sets = cubic_line_sets(p);
  const double shift = std::sqrt(0.5) * 1.4;
  CHECK(sets[0].angle_deg == 45.0);
  CHECK(sets[1].angle_deg == 105.0);
  CHECK(sets[2].angle_deg == 165.0);
  for (const CubicLineSet& s : sets) CHECK(s.spacing == Approx(3 * 0.45 / 0.2));
  CHECK(sets[0].offset == Approx(shift));
  CHECK(sets[1].offset == Approx(-shift));
  CHECK(sets[2].offset == Approx(shift));
  // The three sets trace planes n·p - (d offset / dz) z = c; their normals are mutually
  // perpendicular, the faces of a cube (standing on a corner: each at 54.7° to the bed).
  std::vector<Eigen::Vector3d> normals;
  for (const CubicLineSet& s : sets) {
    const double a = s.angle_deg * kPi / 180.0;
    normals.push_back(Eigen::Vector3d(-std::sin(a), std::cos(a), -s.offset / 1.4).normalized());
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(std::acos(std::abs(normals[i].z())) * 180.0 / kPi == Approx(54.7356).margin(1e-3));
    for (int j = i + 1; j < 3; ++j) CHECK(std::abs(normals[i].dot(normals[j])) < 1e-12);
  }
}

TEST_CASE("cubic lines lie inside the area, on their sets' grids moved by z", "[toolpath][infill][cubic]") {
  const ExPolygons ring{{square(0, 0, 30), {reversed(square(9, 11, 8))}}};
  const ExPolygons grown = offset(ring, 1e-5);
  const double z = GENERATE(0.2, 0.4, 3.0, 7.7);
  CAPTURE(z);
  InfillParams p = cubic(0.2, z);
  p.angle_deg = GENERATE(45.0, 20.0);
  const auto lines = fill_region(ring, p);
  const auto sets = cubic_line_sets(p);
  int per_set[3] = {0, 0, 0};
  for (const auto& l : lines) {
    for (const auto& q : l) REQUIRE(contains(grown, q));
    REQUIRE(l.size() == 2);
    // One of the three directions, at (k + 1/2) spacing + offset along its normal.
    int set = -1;
    for (int i = 0; i < 3; ++i) {
      const double d = std::abs(direction_deg(l) - std::fmod(sets[i].angle_deg, 180.0));
      if (std::min(d, 180.0 - d) < 1e-4) set = i;
    }
    REQUIRE(set >= 0);
    ++per_set[set];
    const double a = sets[set].angle_deg * kPi / 180.0;
    const double s = l.front().dot(Eigen::Vector2d(-std::sin(a), std::cos(a)));
    const double phase = (s - sets[set].offset) / sets[set].spacing - 0.5;
    CHECK(std::abs(phase - std::round(phase)) < 1e-5);
  }
  for (int n : per_set) CHECK(n > 5);
  // Connected, every connector stays inside.
  p.connect = true;
  for (const auto& l : fill_region(ring, p))
    for (std::size_t i = 1; i < l.size(); ++i) REQUIRE(segment_inside(grown, l[i - 1], l[i]));
}

TEST_CASE("cubic infill lays the material of its density", "[toolpath][infill][cubic]") {
  // Three sets at three times the spacing: the length of rectilinear lines, area / (s /
  // density), up to one spacing's worth of each set's lines at the 40 mm square's boundary
  // (3 % as for rectilinear; the sets' spacing is 3 times larger, their lines a third as many).
  const ExPolygons sq{{square(0, 0, 40), {}}};
  const double density = GENERATE(0.1, 0.2, 0.4);
  const double z = GENERATE(0.2, 1.0, 5.5);
  CAPTURE(density, z);
  const double ratio = total_length(fill_region(sq, cubic(density, z))) * 0.45 / (area(sq) * density);
  CHECK(ratio == Approx(1.0).epsilon(0.03));
}

TEST_CASE("gyroid and cubic layers with the same z give the same paths, whatever the layer index",
          "[toolpath][infill][cubic][gyroid]") {
  const ExPolygons ring{{square(0, 0, 25), {reversed(square(8, 8, 6))}}};
  InfillParams p = cubic(0.25, 2.6);
  p.pattern = GENERATE(FillPattern::Cubic, FillPattern::Gyroid);
  CAPTURE(to_string(p.pattern));
  p.connect = true;
  p.layer = 2;
  const auto a = fill_region(ring, p);
  p.layer = 13;
  const auto b = fill_region(ring, p);
  REQUIRE(!a.empty());
  CHECK(a == b);
  // A layer higher, the pattern has moved.
  p.z += 0.2;
  CHECK(fill_region(ring, p) != a);
}
