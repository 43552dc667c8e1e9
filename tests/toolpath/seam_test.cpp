// Seams: where each perimeter loop starts. Aligned hides it in a concave corner, else puts
// it at the back like Rear; Nearest follows the nozzle; Random is reproducible.
#include "toolpath/seam.hpp"

#include <catch2/catch.hpp>
#include <set>

#include "support/polygons.hpp"
#include "toolpath/fdm_toolpaths.hpp"

using namespace mlslice;

namespace {

// The polygon with every edge cut into pieces of at most `step` mm (scanned contours are
// finely sampled, corners included).
std::vector<Eigen::Vector2d> densify(const Polygon& p, double step) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[i], b = p[(i + 1) % p.size()];
    const int n = 1 + static_cast<int>((b - a).norm() / step);
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

// An L: the 20 x 20 square without its upper-right 10 x 10 quarter, counter-clockwise; its
// one concave corner (seen from outside) is (10, 10).
const Polygon kEll = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};

}  // namespace

TEST_CASE("seam_vertex: each rule on an L, a hole and a circle", "[toolpath][seam]") {
  const auto ell = densify(kEll, 0.1);
  const Eigen::Vector2d nozzle(19, 1), rear = rear_reference({0, 0}, {20, 20});
  CHECK(rear == Eigen::Vector2d(10, 40));
  // Aligned: the concave corner.
  CHECK((ell[seam_vertex(ell, SeamPosition::Aligned, nozzle, rear, 0)] - Eigen::Vector2d(10, 10)).norm() < 0.15);
  // Rear: the vertex nearest (10, 40), the back edge's left end (10, 20).
  CHECK((ell[seam_vertex(ell, SeamPosition::Rear, nozzle, rear, 0)] - Eigen::Vector2d(10, 20)).norm() < 0.15);
  // Nearest: next to the nozzle.
  CHECK((ell[seam_vertex(ell, SeamPosition::Nearest, nozzle, rear, 0)] - Eigen::Vector2d(19, 0)).norm() < 0.15);
  // Random: the same for the same salt, spread over the loop for others.
  const std::size_t r = seam_vertex(ell, SeamPosition::Random, nozzle, rear, 42);
  CHECK(r == seam_vertex(ell, SeamPosition::Random, nozzle, rear, 42));
  std::set<std::size_t> seen;
  for (std::uint64_t salt = 0; salt < 20; ++salt) seen.insert(seam_vertex(ell, SeamPosition::Random, nozzle, rear, salt));
  CHECK(seen.size() >= 15);
  // A loop around a square hole runs clockwise (material on its left): seen from inside
  // the hole every corner is concave, and Aligned takes one of them.
  const auto hole = densify(test::reversed(test::square(5, 5, 4)), 0.1);
  const Eigen::Vector2d at = hole[seam_vertex(hole, SeamPosition::Aligned, nozzle, rear, 0)];
  bool at_corner = false;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(5, 5), Eigen::Vector2d(9, 5), Eigen::Vector2d(9, 9), Eigen::Vector2d(5, 9)})
    at_corner |= (at - c).norm() < 0.15;
  CHECK(at_corner);
  // A convex loop (a circle, radius 5 about (10, 10)): no concave corner, Aligned = Rear, the
  // top of the circle.
  std::vector<Eigen::Vector2d> circle;
  for (int k = 0; k < 360; ++k)
    circle.emplace_back(10 + 5 * std::cos(k * M_PI / 180), 10 + 5 * std::sin(k * M_PI / 180));
  const std::size_t a = seam_vertex(circle, SeamPosition::Aligned, nozzle, rear, 0);
  CHECK(a == seam_vertex(circle, SeamPosition::Rear, nozzle, rear, 0));
  CHECK((circle[a] - Eigen::Vector2d(10, 15)).norm() < 0.1);
  CHECK_THROWS_WITH(parse_seam_position("spiral"),
                    "unknown seam position 'spiral', expected aligned, nearest, rear or random");
}

TEST_CASE("aligned seams line up from layer to layer, and rear ones too along a flat back face", "[toolpath][seam]") {
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 10; ++k) in.push_back({0.2 * (k + 1), 0.2, ExPolygons{{densify(kEll, 0.2), {}}}, {}});
  FdmToolpathSettings s;
  s.skirts = 0;
  for (SeamPosition rule : {SeamPosition::Aligned, SeamPosition::Rear}) {
    CAPTURE(to_string(rule));
    s.seam_position = rule;
    const auto layers = plan_fdm_toolpaths(in, s);
    // Where the external perimeter starts (its centre line w/2 = 0.225 mm inside): the
    // concave corner, moved into the material from (10, 10), or the back edge's vertex
    // nearest the reference's x = 10.
    const Eigen::Vector2d expected =
        rule == SeamPosition::Aligned ? Eigen::Vector2d(9.775, 9.775) : Eigen::Vector2d(9.775, 19.775);
    int external = 0;
    for (const PrintLayer& l : layers)
      for (const ExtrusionPath& p : l.paths)
        if (p.role == PathRole::ExternalPerimeter) {
          ++external;
          CHECK((p.points.front() - expected).norm() < 1e-6);
        }
    CHECK(external == 10);
  }
}
