#include "io/cgal_kd_tree_index.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "core/random.hpp"
#include "core/uniform_grid_index.hpp"

using namespace mlslice;

TEST_CASE("kd-tree and grid return the same neighbours as brute force", "[kdtree]") {
  Random rng(8);
  std::vector<Eigen::Vector3d> pts(4000);
  for (auto& p : pts) p = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 3.0;
  const CgalKdTreeIndex tree(pts);
  const UniformGridIndex grid(pts, 1.2);
  std::vector<std::uint32_t> a, b;
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d c(rng.normal() * 3, rng.normal() * 3, rng.normal() * 3);
    tree.radius_search(c, 1.2, a);
    grid.radius_search(c, 1.2, b);
    std::vector<std::uint32_t> want;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - c).norm() <= 1.2) want.push_back(i);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    REQUIRE(a == want);
    REQUIRE(b == want);
  }
}
