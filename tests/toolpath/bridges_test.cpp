// Bridges on analytic layers: an arch (two pillars under a slab) is bridged across its gap,
// the lines anchored on both pillars and none where the pillars carry the slab; the
// direction search finds the gap's direction however the arch is turned; a box's first
// solid layer over sparse infill is an internal bridge.
#include "toolpath/bridges.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/polygons.hpp"
#include "toolpath/bridge_direction.hpp"
#include "toolpath/fdm_toolpaths.hpp"
#include "toolpath/perimeters.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::rectangle;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The arch's layers: pillars x 0-10 and 20-30 (y 0-20) for `pillar_layers`, then the slab
// x 0-30 for `slab_layers`; 0.2 mm layers.
std::vector<FdmLayerInput> arch(int pillar_layers, int slab_layers) {
  std::vector<FdmLayerInput> in;
  const ExPolygons pillars{{rectangle(0, 0, 10, 20), {}}, {rectangle(20, 0, 10, 20), {}}};
  const ExPolygons slab{{rectangle(0, 0, 30, 20), {}}};
  for (int k = 0; k < pillar_layers + slab_layers; ++k)
    in.push_back({0.2 * (k + 1), 0.2, k < pillar_layers ? pillars : slab, {}});
  return in;
}

ExPolygons turned(const ExPolygons& r, double deg) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  ExPolygons out = r;
  for (ExPolygon& e : out) {
    for (auto& p : e.outer) p = Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    for (auto& h : e.holes)
      for (auto& p : h) p = Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  }
  return out;
}

std::vector<const ExtrusionPath*> bridges_of(const PrintLayer& l) {
  std::vector<const ExtrusionPath*> out;
  for (const ExtrusionPath& p : l.paths)
    if (p.role == PathRole::BridgeInfill) out.push_back(&p);
  return out;
}

}  // namespace

TEST_CASE("an arch: the slab over the gap is a bridge across it, anchored on both pillars", "[toolpath][bridge]") {
  FdmToolpathSettings s;  // thick bridges, automatic angle, 2 perimeters
  // Solid infill: no internal bridges over the pillars' sparse infill (tested below).
  s.fill_density = 1.0;
  const auto layers = plan_fdm_toolpaths(arch(5, 4), s);
  REQUIRE(layers.size() == 9);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CAPTURE(k);
    CHECK(bridges_of(layers[k]).empty() == (k != 5));  // only the slab's first layer is over air
  }
  const auto bridges = bridges_of(layers[5]);
  REQUIRE(!bridges.empty());
  const BridgeFlow flow = bridge_flow(s.bridges, s.extrusion_width, bead_spacing(s.extrusion_width, 0.2));
  CHECK(flow.width == Approx(0.4));
  CHECK(flow.spacing == Approx(0.45));
  double lo = INFINITY, hi = -INFINITY, across = 0.0;
  std::vector<double> line_y;
  for (const ExtrusionPath* p : bridges) {
    CHECK(p->width == Approx(0.4));
    CHECK(p->round_bead);
    for (std::size_t i = 1; i < p->points.size(); ++i) {
      const Eigen::Vector2d a = p->points[i - 1], b = p->points[i];
      lo = std::min({lo, a.x(), b.x()}), hi = std::max({hi, a.x(), b.x()});
      if ((b - a).norm() < 2.0) continue;     // a connector between lines
      CHECK(std::abs(b.y() - a.y()) < 1e-6);  // along x: across the gap
      // Anchored: each line runs from one pillar over the gap onto the other.
      CHECK(std::min(a.x(), b.x()) < 10.0 - 1.0);
      CHECK(std::max(a.x(), b.x()) > 20.0 + 1.0);
      across += (b - a).norm();
      line_y.push_back(a.y());
    }
  }
  // Reaching kBridgeAnchorMargin onto each pillar, and no farther (the rest is supported).
  CHECK(lo == Approx(10.0 - kBridgeAnchorMargin).margin(1e-3));
  CHECK(hi == Approx(20.0 + kBridgeAnchorMargin).margin(1e-3));
  // Lines every spacing over the depth inside the perimeters.
  std::sort(line_y.begin(), line_y.end());
  for (std::size_t i = 1; i < line_y.size(); ++i) CHECK(line_y[i] - line_y[i - 1] == Approx(flow.spacing).margin(1e-6));
  const double sp = bead_spacing(s.extrusion_width, 0.2);
  const double depth = 20.0 - 2 * (0.5 * s.extrusion_width + 1.5 * sp) - 2 * (0.5 * sp - s.infill_overlap * sp);
  CHECK(static_cast<double>(line_y.size()) == Approx(depth / flow.spacing).margin(1.0));
  CHECK(across == Approx(line_y.size() * (10.0 + 2 * kBridgeAnchorMargin)).epsilon(1e-6));
  // The slab's first layer is no top surface.
  for (const ExtrusionPath& p : layers[5].paths) CHECK(p.role != PathRole::TopSolidInfill);
}

TEST_CASE("an arch at 20 %: the slab's first solid layer over the pillars' sparse infill is bridged too",
          "[toolpath][bridge]") {
  FdmToolpathSettings s;
  const auto layers = plan_fdm_toolpaths(arch(5, 4), s);
  // Layer 5: over the gap (external); layer 6, the first solid layer over the pillars'
  // sparse infill (layer 5 is sparse over the pillars, not within 3 of the top or bottom).
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CAPTURE(k);
    CHECK(bridges_of(layers[k]).empty() == (k != 5 && k != 6));
  }
  // Layer 6's bridges lie over the pillars only, outside the margin layer 5 bridged.
  for (const ExtrusionPath* p : bridges_of(layers[6]))
    for (const auto& q : p->points)
      CHECK((q.x() < 10.0 - kBridgeAnchorMargin + 1e-3 || q.x() > 20.0 + kBridgeAnchorMargin - 1e-3));
}

TEST_CASE("the bridge direction crosses the gap however the arch is turned", "[toolpath][bridge]") {
  const ExPolygons pillars{{rectangle(0, 0, 10, 20), {}}, {rectangle(20, 0, 10, 20), {}}};
  const ExPolygons gap{{rectangle(10, 0, 10, 20), {}}};
  for (double turn : {0.0, 30.0, 90.0, 137.0}) {
    CAPTURE(turn);
    const ExPolygons bridge = turned(gap, turn), below = turned(pillars, turn);
    const std::optional<double> a = detect_bridge_direction(bridge, below, 0.4);
    REQUIRE(a);
    const double off = std::fmod(std::abs(*a - turn) + 90.0, 180.0) - 90.0;  // the same line either way
    CHECK(std::abs(off) < 0.5);
    const BridgeCoverage along = bridge_coverage(bridge, below, 0.4, turn + 90.0);
    const BridgeCoverage best = bridge_coverage(bridge, below, 0.4, *a);
    CHECK(along.anchored == 0.0);  // along the gap no line rests on both pillars
    // Across: a line every 0.4 mm over the 20 mm depth, each the gap plus half a spacing a side.
    CHECK(best.anchored == Approx(20.0 / 0.4 * 10.4).epsilon(0.03));
    CHECK(best.longest == Approx(10.4).epsilon(1e-3));
  }
}

TEST_CASE("a bridge resting on nothing, or on one side only, has no direction", "[toolpath][bridge]") {
  const ExPolygons gap{{rectangle(10, 0, 10, 20), {}}};
  CHECK_FALSE(detect_bridge_direction(gap, {}, 0.4));
  // A balcony: one pillar on its left.
  CHECK_FALSE(detect_bridge_direction(gap, ExPolygons{{rectangle(0, 0, 10, 20), {}}}, 0.4));
}

TEST_CASE("a given bridge angle of 90 degrees lays the lines along y", "[toolpath][bridge]") {
  FdmToolpathSettings s;
  s.bridges.angle_deg = 90.0;
  const auto layers = plan_fdm_toolpaths(arch(3, 2), s);
  const auto bridges = bridges_of(layers[3]);
  REQUIRE(!bridges.empty());
  for (const ExtrusionPath* p : bridges)
    for (std::size_t i = 1; i < p->points.size(); ++i)
      if ((p->points[i] - p->points[i - 1]).norm() > 2.0)
        CHECK(std::abs(p->points[i].x() - p->points[i - 1].x()) < 1e-6);  // along y
}

TEST_CASE("thin bridges: flat beads of the extrusion width, the flow ratio on their section", "[toolpath][bridge]") {
  FdmToolpathSettings s;
  s.bridges.thick = false;
  s.bridges.flow_ratio = 0.8;
  const auto layers = plan_fdm_toolpaths(arch(3, 2), s);
  const auto bridges = bridges_of(layers[3]);
  REQUIRE(!bridges.empty());
  for (const ExtrusionPath* p : bridges) {
    CHECK(p->width == Approx(s.extrusion_width));
    CHECK_FALSE(p->round_bead);
    CHECK(p->flow_ratio == Approx(0.8));
  }
  // Thick at a ratio of 2: threads of 0.4 × √2 mm.
  const BridgeSettings thick{true, 0.0, 2.0, true, 0.4};
  CHECK(bridge_flow(thick, 0.45, 0.4).width == Approx(0.4 * std::sqrt(2.0)));
  CHECK(bridge_flow(thick, 0.45, 0.4).spacing == Approx(0.4 * std::sqrt(2.0) + 0.05));
}

TEST_CASE("a box's first solid layer over its sparse infill is an internal bridge", "[toolpath][bridge]") {
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 12; ++k) in.push_back({0.2 * (k + 1), 0.2, ExPolygons{{test::square(0, 0, 20), {}}}, {}});
  FdmToolpathSettings s;  // 3 top and 3 bottom solid layers, 20 % sparse
  const auto layers = plan_fdm_toolpaths(in, s);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CAPTURE(k);
    CHECK(bridges_of(layers[k]).empty() == (k != 9));  // the first top solid layer only
  }
  double bridged = 0.0;
  for (const ExtrusionPath* p : bridges_of(layers[9])) bridged += length(p->points);
  // The whole inner area, at the bridge spacing (lines along the layer's solid angle).
  const double sp = bead_spacing(0.45, 0.2), inner = 20.0 - 2 * (0.225 + 1.5 * sp + 0.5 * sp - 0.25 * sp);
  CHECK(bridged == Approx(inner * inner / 0.45).epsilon(0.05));
  // No bridge over solid infill: at 100 % nothing is bridged.
  s.fill_density = 1.0;
  for (const PrintLayer& l : plan_fdm_toolpaths(in, s)) CHECK(bridges_of(l).empty());
}

TEST_CASE("over air: only the part with no layer below it, slivers dropped", "[toolpath][bridge]") {
  const ExPolygons slab{{rectangle(0, 0, 30, 20), {}}};
  const ExPolygons pillars{{rectangle(0, 0, 10, 20), {}}, {rectangle(20, 0, 10, 20), {}}};
  CHECK(area(over_air(slab, pillars, 0.45)) == Approx(200.0).margin(1e-6));
  // A layer 0.02 mm wider than the one below (a wobble) is not over air.
  const ExPolygons wider{{rectangle(-0.02, 0, 30.04, 20), {}}};
  CHECK(over_air(wider, slab, 0.45).empty());
  CHECK(over_air(slab, slab, 0.45).empty());
}
