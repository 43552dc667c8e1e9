// Overhang perimeters: a 20 mm square under a layer 5 mm wider along +x gets exactly the part
// of its perimeter loops beyond the lower layer grown by half the nozzle as overhang, in the
// loop's order, with the bridging flow; none where supported, on the first layer, or with
// overhangs off.
#include "toolpath/overhangs.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/polygons.hpp"
#include "toolpath/fdm_toolpaths.hpp"
#include "toolpath/perimeters.hpp"

using namespace mlslice;
using test::rectangle;
using test::square;

namespace {

constexpr double kHeight = 0.2;

// Five layers of a 20 mm square, then five 25 mm wide along x (overhanging by 5 mm on +x).
std::vector<FdmLayerInput> ledge() {
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 10; ++k)
    in.push_back({kHeight * (k + 1), kHeight, {{k < 5 ? square(90, 90, 20) : rectangle(90, 90, 25, 20), {}}}, {}});
  return in;
}

double role_length(const PrintLayer& l, PathRole role) {
  double len = 0;
  for (const ExtrusionPath& p : l.paths)
    if (p.role == role) len += length(p.points) + (p.closed ? (p.points.back() - p.points.front()).norm() : 0.0);
  return len;
}

// The part of a w × d rectangle's loop (left side at x0) with x beyond `edge`.
double beyond(double x0, double w, double d, double edge) { return d + 2.0 * (x0 + w - edge); }

}  // namespace

TEST_CASE("split_overhangs: a loop cut at the support's edge, in its order and direction", "[toolpath][overhang]") {
  const ExPolygons support{{square(0, 0, 10), {}}};
  // Wholly inside, wholly outside: one run each.
  auto runs = split_overhangs(square(1, 1, 5), support);
  REQUIRE(runs.size() == 1);
  CHECK_FALSE(runs[0].overhang);
  CHECK(runs[0].points.size() == 4);
  runs = split_overhangs(square(20, 1, 5), support);
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].overhang);
  // Across x = 10: from (8, 2) along +x out to (14, 2), up, back in along y = 6.
  runs = split_overhangs(rectangle(8, 2, 6, 4), support);
  REQUIRE(runs.size() == 3);
  CHECK_FALSE(runs[0].overhang);
  CHECK(runs[1].overhang);
  CHECK_FALSE(runs[2].overhang);
  CHECK(runs[0].points.front().isApprox(Eigen::Vector2d(8, 2)));
  CHECK(runs[0].points.back().isApprox(Eigen::Vector2d(10, 2)));
  CHECK(runs[1].points.front().isApprox(Eigen::Vector2d(10, 2)));
  CHECK(runs[1].points.back().isApprox(Eigen::Vector2d(10, 6)));
  CHECK(length(runs[1].points) == Approx(4 + 4 + 4));
  CHECK(runs[2].points.back().isApprox(Eigen::Vector2d(8, 2)));  // back at the loop's start
}

TEST_CASE("a layer overhanging the one below by a 5 mm strip: exactly that part of its loops is overhang",
          "[toolpath][overhang]") {
  FdmToolpathSettings s;
  s.perimeters = 2;
  const auto layers = plan_fdm_toolpaths(ledge(), s);
  const double w = s.extrusion_width, sp = bead_spacing(w, kHeight);
  const double edge = 110.0 + 0.5 * s.bridges.nozzle_diameter;  // the lower layer grown by half the nozzle
  // The loops' centre lines: w/2 inside the contour, the next a spacing further in.
  const double in0 = 0.5 * w, in1 = 0.5 * w + sp;
  const double expected =
      beyond(90 + in0, 25 - 2 * in0, 20 - 2 * in0, edge) + beyond(90 + in1, 25 - 2 * in1, 20 - 2 * in1, edge);
  CHECK(role_length(layers[5], PathRole::OverhangPerimeter) == Approx(expected).margin(1e-3));
  // The loops keep their whole length: the perimeters with overhangs off are as long.
  FdmToolpathSettings off = s;
  off.overhangs = false;
  const auto plain = plan_fdm_toolpaths(ledge(), off);
  const double all = role_length(plain[5], PathRole::ExternalPerimeter) + role_length(plain[5], PathRole::Perimeter);
  CHECK(role_length(layers[5], PathRole::ExternalPerimeter) + role_length(layers[5], PathRole::Perimeter) +
            role_length(layers[5], PathRole::OverhangPerimeter) ==
        Approx(all).margin(1e-3));
  // In place: the perimeter paths chain into two loops (each run starting where the one
  // before it ended, the last back at the first's start), the overhangs with the bridging
  // flow (a round thread of the nozzle's diameter).
  const BridgeFlow flow = bridge_flow(s.bridges, w, sp);
  std::vector<const ExtrusionPath*> per;
  for (const ExtrusionPath& p : layers[5].paths)
    if (p.role == PathRole::ExternalPerimeter || p.role == PathRole::Perimeter || p.role == PathRole::OverhangPerimeter)
      per.push_back(&p);
  int loops = 0, overhangs = 0;
  for (std::size_t i = 0; i < per.size(); ++loops) {
    const Eigen::Vector2d start = per[i]->points.front();
    std::size_t j = i;
    while (j + 1 < per.size() && (per[j + 1]->points.front() - per[j]->points.back()).norm() < 1e-9 &&
           (per[j]->points.back() - start).norm() > 1e-9)
      ++j;
    CHECK(j > i);  // every loop of the layer is cut
    CHECK((per[j]->points.back() - start).norm() < 1e-9);
    for (std::size_t n = i; n <= j; ++n) {
      CHECK_FALSE(per[n]->closed);
      if (per[n]->role != PathRole::OverhangPerimeter) continue;
      ++overhangs;
      CHECK(per[n]->width == Approx(flow.width));
      CHECK(per[n]->round_bead);
    }
    i = j + 1;
  }
  CHECK(loops == 2);
  CHECK(overhangs >= 2);
}

TEST_CASE("no overhang perimeters where supported, on the first layer, or with overhangs off", "[toolpath][overhang]") {
  FdmToolpathSettings s;
  const auto layers = plan_fdm_toolpaths(ledge(), s);
  for (std::size_t k : {0, 1, 4, 6, 9}) {
    CAPTURE(k);
    CHECK(role_length(layers[k], PathRole::OverhangPerimeter) == 0.0);
  }
  // A first layer has nothing under it, yet no overhangs.
  const std::vector<FdmLayerInput> one{{kHeight, kHeight, {{square(90, 90, 20), {}}}, {}}};
  CHECK(role_length(plan_fdm_toolpaths(one, s)[0], PathRole::OverhangPerimeter) == 0.0);
  s.overhangs = false;
  const auto off = plan_fdm_toolpaths(ledge(), s);
  CHECK(role_length(off[5], PathRole::OverhangPerimeter) == 0.0);
  for (const ExtrusionPath& p : off[5].paths)
    if (p.role == PathRole::ExternalPerimeter || p.role == PathRole::Perimeter) CHECK(p.closed);
}
