#include "core/polygon_crossing.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/random.hpp"

using namespace mlslice;
using Poly = std::vector<Eigen::Vector2d>;

namespace {

Poly square(double x, double y, double a) { return {{x, y}, {x + a, y}, {x + a, y + a}, {x, y + a}}; }

Poly circle(double cx, double cy, double r, int n) {
  Poly p;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / n;
    p.emplace_back(cx + r * std::cos(t), cy + r * std::sin(t));
  }
  return p;
}

}  // namespace

TEST_CASE("simple and nested polygons do not cross", "[polygon]") {
  CHECK_FALSE(polygons_cross({square(0, 0, 1)}));
  CHECK_FALSE(polygons_cross({square(0, 0, 4), square(1, 1, 1), square(2.5, 2.5, 1)}));
  CHECK_FALSE(polygons_cross({circle(0, 0, 10, 5000), circle(0, 0, 9.99, 5000)}));
}

TEST_CASE("self-intersections, overlaps and touching are found", "[polygon]") {
  CHECK(polygons_cross({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}));  // a bow tie
  CHECK(polygons_cross({square(0, 0, 2), square(1, 1, 2)}));
  CHECK(polygons_cross({square(0, 0, 1), square(1, 0.25, 1)}));  // edges overlapping on x = 1
  // A vertex of one circle pushed just across the other, among thousands of edges.
  Poly a = circle(0, 0, 10, 4000), b = circle(0, 0, 9.99, 4000);
  CHECK_FALSE(polygons_cross({a, b}));
  b[1234] *= 10.02 / 9.99;
  CHECK(polygons_cross({a, b}));
  // A loop that folds back over itself once.
  Poly c = circle(0, 0, 5, 1000);
  std::swap(c[100], c[400]);
  CHECK(polygons_cross({c}));
}
