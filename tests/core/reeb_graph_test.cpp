// The whole Morse analysis on clean analytic shapes: every check holds, the genus is the
// shape's, the Reeb graph has Table 2's degrees, and ζ(z) equals the exact number of
// contours of the analytic slice at many heights.
#include <catch2/catch.hpp>
#include <map>

#include "core/morse_analysis.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Exact contour counts of the analytic slices (away from the critical heights).
int exact_contours(ShapeKind kind, double z) {
  const double a = std::abs(z);
  switch (kind) {
    case ShapeKind::Sphere:
      return a < 10 ? 1 : 0;
    case ShapeKind::TorusFlat:
      return a < 4 ? 2 : 0;
    case ShapeKind::TorusStanding:
      return a < 6 ? 2 : a < 14 ? 1 : 0;
    case ShapeKind::DoubleTorus:
      return a > 22.5 ? 0 : (a > 7 && a < 13) ? 2 : 1;
    case ShapeKind::Box:
      return a < 6 ? 1 : 0;
    case ShapeKind::BoxWithHole:
      return a < 6 ? 2 : 0;
    case ShapeKind::TrefoilTube: {
      // The plane meets the tube's cross-section at t iff |c_z(t) - z| <= r sqrt(1 - T_z²);
      // each circular run of such t is one contour (the tube is thin for its curvature).
      const int n = 20000;
      std::vector<char> in(n);
      for (int i = 0; i < n; ++i) {
        const double t = 2 * kPi * i / n;
        const double cz = -10 * std::sin(3 * t);
        const Eigen::Vector3d d1(std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t),
                                 -3 * std::cos(3 * t));
        const double tz = d1.z() / d1.norm();
        in[i] = std::abs(cz - z) <= 3.0 * std::sqrt(1 - tz * tz);
      }
      int runs = 0;
      for (int i = 0; i < n; ++i) runs += in[i] && !in[(i + n - 1) % n];
      if (runs == 0 && in[0]) runs = 1;
      return runs;
    }
    default:
      return -1;
  }
}

}  // namespace

TEST_CASE("Morse analysis of the clean shapes passes every check", "[reeb]") {
  const auto kind = GENERATE(from_range(all_shape_kinds()));
  CAPTURE(shape_name(kind));
  const auto s = test::sampled_surface(kind, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  CAPTURE(a.failures);
  CHECK(a.failures.empty());
  CHECK(a.genus == s.shape->genus());
  CHECK(a.components == 1);
  CHECK(a.euler_characteristic == 2 - 2 * s.shape->genus());
  // Table 2: arcs per node.
  for (const CriticalPoint& e : a.entities.entities) {
    int up = 0, down = 0;
    for (const GraphArc& arc : a.reeb.arcs) {
      up += arc.lower == e.id;
      down += arc.upper == e.id;
    }
    CHECK(up == e.contours_above);
    CHECK(down == e.contours_below);
  }
  // Arcs keep their polylines on the surface.
  for (const GraphArc& arc : a.reeb.arcs)
    for (std::size_t i = 1; i + 1 < arc.polyline.size(); ++i) REQUIRE(s.shape->distance(arc.polyline[i]) < s.h);
  // ζ(z) against the exact slice.
  if (kind != ShapeKind::TorusTilted) {
    const BoundingBox b = s.shape->bounds();
    for (double z = b.min.z() + 0.05; z < b.max.z(); z += 0.37) {
      bool near_critical = false;
      for (const CriticalPoint& e : a.entities.entities) near_critical |= std::abs(e.height - z) < 0.3;
      if (near_critical) continue;
      CAPTURE(z);
      CHECK(contour_count(a.entities.entities, z) == exact_contours(kind, z));
    }
  }
}

TEST_CASE("the double torus of the paper's Figure 4", "[reeb]") {
  const auto s = test::sampled_surface(ShapeKind::DoubleTorus, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  const auto& e = a.entities.entities;  // f (min) ... a (max), by height
  REQUIRE(e.size() == 6);
  const CriticalType want[] = {CriticalType::Min,          CriticalType::BottomSaddle, CriticalType::TopSaddle,
                               CriticalType::BottomSaddle, CriticalType::TopSaddle,    CriticalType::Max};
  for (int i = 0; i < 6; ++i) CHECK(e[static_cast<std::size_t>(i)].type == want[i]);
  // Enhanced Reeb graph: a-b, b-c twice, c-d, d-e twice, e-f (paper's letters from the top).
  std::map<std::pair<int, int>, int> arcs;
  for (const GraphArc& arc : a.reeb.arcs) ++arcs[{arc.upper, arc.lower}];
  CHECK(arcs == std::map<std::pair<int, int>, int>{{{5, 4}, 1}, {{4, 3}, 2}, {{3, 2}, 1}, {{2, 1}, 2}, {{1, 0}, 1}});
}
