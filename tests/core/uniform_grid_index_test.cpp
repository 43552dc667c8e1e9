#include "core/uniform_grid_index.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "core/random.hpp"

using namespace mlslice;

TEST_CASE("grid radius search returns exactly the points within the radius", "[grid]") {
  Random rng(1);
  std::vector<Eigen::Vector3d> pts(5000);
  for (auto& p : pts) p = Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-2, 2), rng.uniform(0, 30));
  const double radius = GENERATE(0.3, 1.0, 2.5);
  const UniformGridIndex grid(pts, 1.0);
  std::vector<std::uint32_t> got;
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3d c(rng.uniform(-7, 7), rng.uniform(-4, 4), rng.uniform(-2, 32));
    grid.radius_search(c, radius, got);
    std::vector<std::uint32_t> want;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - c).norm() <= radius) want.push_back(i);
    std::sort(got.begin(), got.end());
    REQUIRE(got == want);
  }
}

TEST_CASE("grid with a huge extent stays bounded", "[grid]") {
  std::vector<Eigen::Vector3d> pts = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e6, 1e6, 1e6)};
  const UniformGridIndex grid(pts, 1e-3);
  CHECK(grid.cell_size() > 1.0);
  std::vector<std::uint32_t> got;
  grid.radius_search(Eigen::Vector3d(0, 0, 0), 0.5, got);
  CHECK(got == std::vector<std::uint32_t>{0});
}
