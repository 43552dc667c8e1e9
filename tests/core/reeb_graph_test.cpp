// The whole Morse analysis on clean analytic shapes: every check holds, the genus is the
// shape's, the Reeb graph has Table 2's degrees, and ζ(z) equals the exact number of
// contours of the analytic slice at many heights.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/morse_analysis.hpp"
#include "support/exact_slices.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

using test::exact_contours;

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
  if (exact_contours(kind, 0.0) >= 0) {  // no closed form for the tilted torus and the monkey saddle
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

TEST_CASE("a line that reaches no entity is named with where and how it ended", "[reeb]") {
  // The sphere's minimum without its maximum: the ascending line from the minimum runs to
  // the top, levels out there, and finds nothing to end at.
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.entities.entities.size() == 2);
  std::vector<CriticalPoint> only_min = {a.entities.entities.front()};
  REQUIRE(only_min[0].type == CriticalType::Min);
  const MorseSmaleComplex msc = build_morse_smale(*s.surface, HeightFunction{}, only_min);
  REQUIRE(msc.failures.size() == 1);
  const std::string& w = msc.failures[0];
  CAPTURE(w);
  CHECK(w.rfind("ascending line from entity 0 (min at z = -", 0) == 0);
  const std::string ended = ") reached no maximum: it levelled out at (";
  const std::size_t at = w.find(ended);
  REQUIRE(at != std::string::npos);
  double x = 0, y = 0, z = 0;
  REQUIRE(std::sscanf(w.c_str() + at + ended.size(), "%lf, %lf, %lf)", &x, &y, &z) == 3);
  CHECK(z == Approx(10.0).margin(s.h));  // the sphere's top (radius 10)
  CHECK(std::hypot(x, y) < 2.0 * s.h);
}
