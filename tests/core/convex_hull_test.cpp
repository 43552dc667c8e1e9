#include "core/convex_hull.hpp"

#include <catch2/catch.hpp>

using namespace mlslice;

TEST_CASE("the convex hull keeps the corners, counter-clockwise, and drops inner and collinear points", "[hull]") {
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}, {2, 2}};
  const auto h = convex_hull(points);
  REQUIRE(h.size() == 4);
  CHECK(h[0] == Eigen::Vector2d(0, 0));
  CHECK(h[1] == Eigen::Vector2d(2, 0));
  CHECK(h[2] == Eigen::Vector2d(2, 2));
  CHECK(h[3] == Eigen::Vector2d(0, 2));
  CHECK(convex_hull({{1, 1}, {1, 1}}).size() == 1);
}
