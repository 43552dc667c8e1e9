#include "core/spatial_sort.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>

#include "core/analytic_shape.hpp"

using namespace mlslice;

TEST_CASE("spatial sort permutes points with their normals and groups them by cell", "[sort]") {
  Random rng(6);
  PointCloud c = sample_shape(*make_shape(ShapeKind::TorusTilted), 5000, 0.0, rng);
  const PointCloud before = c;
  spatial_sort(c, 1.5);
  REQUIRE(c.size() == before.size());
  // Same (point, normal) pairs, in another order.
  auto pairs = [](const PointCloud& p) {
    std::vector<std::array<double, 6>> v;
    for (std::size_t i = 0; i < p.size(); ++i)
      v.push_back(
          {p.points[i].x(), p.points[i].y(), p.points[i].z(), p.normals[i].x(), p.normals[i].y(), p.normals[i].z()});
    std::sort(v.begin(), v.end());
    return v;
  };
  CHECK(pairs(c) == pairs(before));
  // Consecutive points are near: far closer on average than in sampling order.
  double sorted_gap = 0, random_gap = 0;
  for (std::size_t i = 1; i < c.size(); ++i) {
    sorted_gap += (c.points[i] - c.points[i - 1]).norm();
    random_gap += (before.points[i] - before.points[i - 1]).norm();
  }
  CHECK(sorted_gap * 5 < random_gap);
}
