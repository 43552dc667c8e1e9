// The toolpaths of a box with a hole, layer by layer: every extrusion inside the contour
// (the bead's edge no more than half a width out), infill inside the inner boundary, solid
// layers at the bottom and top (the first top one bridged over the sparse infill), and a
// skirt on the first layer only.
#include "toolpath/fdm_toolpaths.hpp"

#include <catch2/catch.hpp>

#include "support/polygons.hpp"
#include "toolpath/perimeters.hpp"
#include "toolpath/polygon_ops.hpp"

using namespace mlslice;
using test::reversed;
using test::square;

TEST_CASE("box with a hole: paths inside the part, solid bottom and top, skirt", "[toolpath][fdm]") {
  const ExPolygons ring{{square(90, 90, 20), {reversed(square(97, 97, 6))}}};
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 12; ++k) in.push_back({0.2 * (k + 1), 0.2, ring, {}});
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.top_solid_layers = 3;
  s.bottom_solid_layers = 3;
  s.fill_density = 0.2;
  const auto layers = plan_fdm_toolpaths(in, s);
  REQUIRE(layers.size() == 12);
  const double w = s.extrusion_width, sp = bead_spacing(w, 0.2);
  // The bead's edge within the contour: centre lines at least w/2 inside (to Clipper's grid).
  const ExPolygons centre_ok = offset(ring, -0.5 * w + 1e-5);
  // Infill inside the inner boundary of the perimeters, grown by the overlap.
  const double inner_inset = 0.5 * w + (s.perimeters - 0.5) * sp;
  const ExPolygons infill_ok = offset(ring, -inner_inset - 0.5 * sp + s.infill_overlap * sp + 1e-5);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CAPTURE(k);
    double solid_len = 0, sparse_len = 0, bridge_len = 0;
    int skirts = 0, external = 0;
    for (const ExtrusionPath& p : layers[k].paths) {
      if (p.role == PathRole::Skirt) {
        ++skirts;
        continue;
      }
      external += p.role == PathRole::ExternalPerimeter;
      for (const auto& q : p.points) REQUIRE(contains(centre_ok, q));
      const bool infill = p.role == PathRole::SolidInfill || p.role == PathRole::TopSolidInfill ||
                          p.role == PathRole::InternalInfill || p.role == PathRole::BridgeInfill;
      if (infill)
        for (const auto& q : p.points) REQUIRE(contains(infill_ok, q));
      double len = 0;
      for (std::size_t i = 1; i < p.points.size(); ++i) len += (p.points[i] - p.points[i - 1]).norm();
      if (p.role == PathRole::InternalInfill) sparse_len += len;
      if (p.role == PathRole::SolidInfill || p.role == PathRole::TopSolidInfill) solid_len += len;
      // The first solid layer over sparse infill is bridged (0.45 mm apart): the same area.
      if (p.role == PathRole::BridgeInfill) solid_len += len * bridge_flow(s.bridges, w, sp).spacing / sp;
      if (p.role == PathRole::BridgeInfill) bridge_len += len;
    }
    CHECK((bridge_len > 0) == (k == 9));
    CHECK(skirts == (k == 0 ? 1 : 0));
    CHECK(external == 2);  // around the outside and around the hole
    const bool solid = k < 3 || k >= 9;
    if (solid) {
      CHECK(sparse_len == 0.0);
      // 100 %: the inner area over one bead spacing, within the ends' losses.
      const double inner = std::pow(20 - 2 * inner_inset, 2) - std::pow(6 + 2 * inner_inset, 2);
      CHECK(solid_len == Approx(inner / sp).epsilon(0.06));
    } else {
      CHECK(solid_len == 0.0);
      CHECK(sparse_len > 0.0);
    }
  }
  // Inner perimeters before the external one (PrusaSlicer's default).
  const auto& paths = layers[5].paths;
  auto first = [&](PathRole r) {
    for (std::size_t i = 0; i < paths.size(); ++i)
      if (paths[i].role == r) return i;
    return paths.size();
  };
  CHECK(first(PathRole::Perimeter) < first(PathRole::ExternalPerimeter));
}

TEST_CASE("toolpaths do not depend on the thread count", "[toolpath][fdm]") {
  const ExPolygons ring{{square(0, 0, 20), {reversed(square(7, 7, 6))}}};
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 8; ++k) in.push_back({0.2 * (k + 1), 0.2, ring, {}});
  FdmToolpathSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = plan_fdm_toolpaths(in, one), b = plan_fdm_toolpaths(in, two);
  for (std::size_t k = 0; k < a.size(); ++k) {
    REQUIRE(a[k].paths.size() == b[k].paths.size());
    for (std::size_t i = 0; i < a[k].paths.size(); ++i) REQUIRE(a[k].paths[i].points == b[k].paths[i].points);
  }
}
