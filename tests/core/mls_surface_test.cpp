// MlsSurface's reused neighbour lists (neighbours_near): the same evaluations, bit for bit,
// as a fresh search at every query, on any order of queries and with two surfaces taking
// turns on one thread.
#include "core/mls_surface.hpp"

#include <catch2/catch.hpp>

#include "core/random.hpp"
#include "core/uniform_grid_index.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

// g and ∇g at x from a fresh search at the cutoff, as MlsSurface::evaluate did before it
// reused its lists.
MlsSample fresh(const MlsSurface& s, const Eigen::Vector3d& x) {
  std::vector<std::uint32_t> near;
  s.neighbours(x, near);
  return evaluate_mls<double>(x, near, s.cloud().points, s.cloud().normals, s.kernel(), MlsOrder::Hessian);
}

void check_same(const MlsSample& a, const MlsSample& b) {
  CHECK(a.status == b.status);
  CHECK(a.neighbours == b.neighbours);
  CHECK(a.g == b.g);
  CHECK(a.grad == b.grad);
  CHECK(a.hess == b.hess);
}

}  // namespace

TEST_CASE("reused neighbour lists give the same MLS values bit for bit, in steps and jumps, two surfaces in turn",
          "[mls]") {
  const auto torus = test::sampled_surface(ShapeKind::TorusStanding, 20000);
  const auto sphere = test::sampled_surface(ShapeKind::Sphere, 8000);
  Random rng(3);
  const double h = torus.h;
  Eigen::Vector3d x = torus.cloud.points[0];
  for (int i = 0; i < 600; ++i) {
    // Small steps (within the reuse margin), leaps past it, and now and then the other
    // surface's query on the same thread.
    const double reach = i % 7 == 0 ? 3.0 * h : 0.2 * h;
    x += reach * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (i % 50 == 0) x = torus.cloud.points[static_cast<std::size_t>(rng.uniform(0, 19999))];
    CAPTURE(i);
    check_same(torus.surface->evaluate(x, MlsOrder::Hessian), fresh(*torus.surface, x));
    if (i % 5 == 0) {
      const Eigen::Vector3d y = sphere.cloud.points[static_cast<std::size_t>(i) % sphere.cloud.size()];
      check_same(sphere.surface->evaluate(y, MlsOrder::Hessian), fresh(*sphere.surface, y));
    }
  }
}
