// Fragments of a plane's level-set loops (core/loop_fragments.hpp): a short loop beside a
// longer one is left out, one as short far from any other is kept, as is a long loop beside
// another, a short one beside a shorter one and one inside a longer loop's box far from its
// points; the loops kept keep their order.
#include "core/loop_fragments.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace mlslice;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A circle in the plane z = 0 with a point every `step` mm (about a grid cell), its length
// the polygon's.
LevelLoop circle(const Eigen::Vector2d& centre, double radius, double step) {
  LevelLoop l;
  const int n = std::max(4, static_cast<int>(std::ceil(2.0 * kPi * radius / step)));
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n;
    l.points.emplace_back(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t), 0.0);
  }
  for (int k = 0; k < n; ++k) l.length += (l.points[(k + 1) % n] - l.points[k]).norm();
  return l;
}

constexpr double kH = 1.2;      // mm
constexpr double kCell = 0.75;  // mm (not 0.75 h, so that a mix-up of h and cell shows)

}  // namespace

TEST_CASE("loop fragments: a short loop a cell from a longer one is left out, far from it kept", "[fragments]") {
  // A 20 mm circle; a bead of radius 0.5 mm (3.1 mm long, under 8 h) whose nearest point is
  // 0.8 mm (about a cell) outside it, and an equal one 5 mm outside.
  std::vector<LevelLoop> loops{circle({0, 0}, 10.0, kCell), circle({11.3, 0}, 0.5, 0.3), circle({15.5, 0}, 0.5, 0.3)};
  drop_fragments(loops, kH, kCell);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].length > 60.0);
  CHECK(loops[1].points.front().x() == Approx(16.0));  // the far bead, in its place
}

TEST_CASE("loop fragments: the reach is 1.5 cells and the length 8 h", "[fragments]") {
  const LevelLoop big = circle({0, 0}, 10.0, 0.1);
  SECTION("a bead just inside the reach goes, one just beyond it stays") {
    for (const auto& [gap, left] : {std::pair{1.4 * kCell, 1u}, std::pair{1.6 * kCell, 2u}}) {
      std::vector<LevelLoop> loops{big, circle({10.0 + gap + 0.5, 0}, 0.5, 0.05)};
      drop_fragments(loops, kH, kCell);
      CHECK(loops.size() == left);
    }
  }
  SECTION("a bead inside the big loop's box, far from its points, stays") {
    std::vector<LevelLoop> loops{big, circle({0, 0}, 0.5, 0.05)};
    drop_fragments(loops, kH, kCell);
    CHECK(loops.size() == 2);
  }
  SECTION("a loop a cell from the big one goes under 8 h long and stays from 8 h on") {
    // 8 h = 9.6 mm; the loops are 8.8 and 10.0 mm around.
    for (const auto& [r, left] : {std::pair{1.4, 1u}, std::pair{1.6, 2u}}) {
      std::vector<LevelLoop> loops{big, circle({10.0 + kCell + r, 0}, r, 0.05)};
      CAPTURE(r, loops[1].length);
      REQUIRE((loops[1].length < kFragmentLength * kH) == (left == 1u));
      drop_fragments(loops, kH, kCell);
      CHECK(loops.size() == left);
    }
  }
  SECTION("two short loops side by side: the shorter goes, the longer stays") {
    std::vector<LevelLoop> loops{circle({0, 0}, 0.4, 0.05), circle({1.4, 0}, 0.6, 0.05)};
    drop_fragments(loops, kH, kCell);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].length > 3.0);
  }
}
