// The toolpaths of a box with a hole, layer by layer: every extrusion inside the contour
// (the bead's edge no more than half a width out), infill inside the inner boundary, solid
// layers at the bottom and top (the first top one bridged over the sparse infill), and a
// skirt on the first layer only.
#include "toolpath/fdm_toolpaths.hpp"

#include <catch2/catch.hpp>
#include <cmath>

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

namespace {

// Counter-clockwise circle of radius r about (cx, cy), n vertices.
Polygon circle(double cx, double cy, double r, int n = 180) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    p.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return p;
}

// The total length of a layer's paths of one role, mm.
double role_length(const PrintLayer& layer, PathRole role) {
  double len = 0;
  for (const ExtrusionPath& p : layer.paths)
    if (p.role == role)
      for (std::size_t i = 1; i < p.points.size(); ++i) len += (p.points[i] - p.points[i - 1]).norm();
  return len;
}

// A cone: n layers of height h, the radius falling from 12 mm by dr a layer.
std::vector<FdmLayerInput> cone(int n, double h, double dr) {
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < n; ++k) in.push_back({h * (k + 1), h, {{circle(100, 100, 12 - dr * k), {}}}, {}});
  return in;
}

}  // namespace

TEST_CASE("a cone's solid layers lie along its sloped wall as a band about 3 lines wide", "[toolpath][fdm]") {
  // 20 layers of 0.3 mm, the radius falling 0.4 mm a layer (a wall 53 degrees from the
  // vertical): each layer's top solid layers reach 3 x 0.4 mm in from its contour, only
  // about 0.3 mm past the perimeters.
  const int n = 20;
  const double h = 0.3, dr = 0.4;
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.fill_density = 0.15;
  const auto layers = plan_fdm_toolpaths(cone(n, h, dr), s);
  const double w = s.extrusion_width, sp = bead_spacing(w, h);
  const double fill_inset = 0.5 * w + (s.perimeters - 0.5) * sp + 0.5 * sp - s.infill_overlap * sp;
  for (int k = s.bottom_solid_layers; k < n - s.top_solid_layers; ++k) {
    CAPTURE(k);
    const double solid_len = role_length(layers[static_cast<std::size_t>(k)], PathRole::SolidInfill);
    const double sparse_len = role_length(layers[static_cast<std::size_t>(k)], PathRole::InternalInfill);
    // The band: from the infill area's edge 3 widths further in than the solid layers reach.
    const double outer = 12 - dr * k - fill_inset, reach = 12 - dr * (k + s.top_solid_layers);
    const double inner = reach - 3 * w;
    const double band = M_PI * (outer * outer - inner * inner);
    CHECK(solid_len * sp > 0.8 * band);
    CHECK(solid_len * sp < 1.2 * band);
    CHECK(sparse_len > 0.0);  // the middle stays sparse
  }
}

TEST_CASE("a hollow part (0 % infill) drops the thin shells along a slope and keeps the wide ones", "[toolpath][fdm]") {
  // The cone at 0 %: the solid layers' band along its wall is about 0.3 mm past the
  // perimeters, narrower than 2 widths: no solid infill between the bottom and top layers
  // (at 15 % the band is widened instead).
  const int n = 20;
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.fill_density = 0.0;
  const auto hollow = plan_fdm_toolpaths(cone(n, 0.3, 0.4), s);
  for (int k = s.bottom_solid_layers; k < n - s.top_solid_layers; ++k) {
    CAPTURE(k);
    CHECK(role_length(hollow[static_cast<std::size_t>(k)], PathRole::SolidInfill) == 0.0);
    CHECK(role_length(hollow[static_cast<std::size_t>(k)], PathRole::InternalInfill) == 0.0);
  }
  CHECK(role_length(hollow[0], PathRole::SolidInfill) > 0.0);  // the bottom layers stay solid
  s.fill_density = 0.15;
  CHECK(role_length(plan_fdm_toolpaths(cone(n, 0.3, 0.4), s)[8], PathRole::SolidInfill) > 0.0);
  // A 20 mm square under a 10 mm one: the ledge's 5 mm wide share is kept on the layers
  // under it (the lowest one bridged over the empty interior).
  s.fill_density = 0.0;
  std::vector<FdmLayerInput> step;
  for (int k = 0; k < 20; ++k)
    step.push_back({0.3 * (k + 1), 0.3, {{k < 10 ? square(90, 90, 20) : square(95, 95, 10), {}}}, {}});
  const auto ledge = plan_fdm_toolpaths(step, s);
  CHECK(role_length(ledge[7], PathRole::BridgeInfill) > 0.0);
  CHECK(role_length(ledge[8], PathRole::SolidInfill) * bead_spacing(s.extrusion_width, 0.3) > 0.8 * (400 - 100));
  CHECK(role_length(ledge[5], PathRole::SolidInfill) == 0.0);
}

TEST_CASE("a slope whose solid layers reach only the infill's boundary still gets the widened band",
          "[toolpath][fdm]") {
  // A cone falling 0.27 mm a layer: the top solid layers reach 3 x 0.27 = 0.81 mm in from a
  // layer's contour, past the infill's boundary (0.71 mm in: the perimeters' inner edge
  // grown by the overlap, PrusaSlicer's fill_expolygons) but not as far as its lines'
  // centres (half a spacing further in). PrusaSlicer finds the share in the boundary and
  // widens it by 3 widths: a band from the lines' edge to 0.81 + 3 widths in.
  const int n = 24;
  const double h = 0.3, dr = 0.27;
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.fill_density = 0.15;
  const auto layers = plan_fdm_toolpaths(cone(n, h, dr), s);
  const double w = s.extrusion_width, sp = bead_spacing(w, h);
  const double inner_edge = 0.5 * w + (s.perimeters - 0.5) * sp;
  const double lines = inner_edge + 0.5 * sp - s.infill_overlap * sp;  // where the lines' centres end
  for (int k = s.bottom_solid_layers; k < n - s.top_solid_layers; ++k) {
    CAPTURE(k);
    const double r = 12 - dr * k;
    const double outer = r - lines, inner = r - s.top_solid_layers * dr - 3 * w;
    const double band = M_PI * (outer * outer - inner * inner);
    const double solid = role_length(layers[static_cast<std::size_t>(k)], PathRole::SolidInfill) * sp;
    CHECK(solid > 0.7 * band);
    CHECK(solid < 1.4 * band);
  }
}

TEST_CASE(
    "ensure vertical shell thickness: solid infill along a cone's wall as wide as the slope leaves the shell thin",
    "[toolpath][fdm][shells]") {
  // The same cone: the infill area of layer k is infill on the next two layers (the top
  // solid layers but one) only 2 x 0.4 mm in from its edge; that band is solid, grown by
  // 0.3 x 1.05 spacings (PrusaSlicer's opening).
  const int n = 20;
  const double h = 0.3, dr = 0.4;
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.fill_density = 0.15;
  s.ensure_vertical_shell_thickness = true;
  const auto layers = plan_fdm_toolpaths(cone(n, h, dr), s);
  const double w = s.extrusion_width, sp = bead_spacing(w, h);
  const double fill_inset = 0.5 * w + (s.perimeters - 0.5) * sp + 0.5 * sp - s.infill_overlap * sp;
  for (int k = s.bottom_solid_layers; k < n - s.top_solid_layers; ++k) {
    CAPTURE(k);
    const double outer = 12 - dr * k - fill_inset;
    const double inner = outer - (s.top_solid_layers - 1) * dr - 0.3 * 1.05 * sp;
    const double band = M_PI * (outer * outer - inner * inner);
    // The lines' length x spacing against the band's area; the connectors along a narrow
    // band's edges add length.
    const double solid = role_length(layers[static_cast<std::size_t>(k)], PathRole::SolidInfill) * sp;
    CHECK(solid > 0.8 * band);
    CHECK(solid < 1.4 * band);
    // Every solid line inside the band (to a rounded corner's 0.01 mm).
    for (const ExtrusionPath& p : layers[static_cast<std::size_t>(k)].paths)
      if (p.role == PathRole::SolidInfill)
        for (const auto& q : p.points) {
          const double r = (q - Eigen::Vector2d(100, 100)).norm();
          CHECK(r < outer + 0.01);
          CHECK(r > inner - 0.01);
        }
    CHECK(role_length(layers[static_cast<std::size_t>(k)], PathRole::InternalInfill) > 0.0);
  }
  // Off (the default): the solid layers' thin band widened by 3 widths instead, a wider band.
  s.ensure_vertical_shell_thickness = false;
  const auto off = plan_fdm_toolpaths(cone(n, h, dr), s);
  CHECK(role_length(off[8], PathRole::SolidInfill) > 1.5 * role_length(layers[8], PathRole::SolidInfill));
}

TEST_CASE("ensure vertical shell thickness: each layer's shells follow its own height and not the last layer's",
          "[toolpath][fdm][shells]") {
  // The cone, once with every layer 0.3 mm and once with a last layer of 0.05 mm. The
  // shells of a layer more than the solid layers below the top see neither the last
  // layer's region nor its height: they come out the same.
  const int n = 20;
  const double h = 0.3, dr = 0.4;
  FdmToolpathSettings s;
  s.perimeters = 2;
  s.fill_density = 0.15;
  s.ensure_vertical_shell_thickness = true;
  std::vector<FdmLayerInput> thin_top = cone(n, h, dr);
  thin_top.back().height = 0.05;
  thin_top.back().z = thin_top[thin_top.size() - 2].z + 0.05;
  const auto plain = plan_fdm_toolpaths(cone(n, h, dr), s);
  const auto varied = plan_fdm_toolpaths(thin_top, s);
  for (int k = 0; k < n - s.top_solid_layers - 1; ++k) {
    CAPTURE(k);
    const std::size_t i = static_cast<std::size_t>(k);
    CHECK(role_length(varied[i], PathRole::SolidInfill) == Approx(role_length(plain[i], PathRole::SolidInfill)));
    CHECK(role_length(varied[i], PathRole::InternalInfill) == Approx(role_length(plain[i], PathRole::InternalInfill)));
  }
}

TEST_CASE("ensure vertical shell thickness: a box is solid in its top and bottom layers only",
          "[toolpath][fdm][shells]") {
  const ExPolygons ring{{square(90, 90, 20), {reversed(square(97, 97, 6))}}};
  std::vector<FdmLayerInput> in;
  for (int k = 0; k < 12; ++k) in.push_back({0.3 * (k + 1), 0.3, ring, {}});
  FdmToolpathSettings s;
  s.ensure_vertical_shell_thickness = true;
  const auto on = plan_fdm_toolpaths(in, s);
  s.ensure_vertical_shell_thickness = false;
  const auto off = plan_fdm_toolpaths(in, s);
  for (std::size_t k = 0; k < in.size(); ++k) {
    CAPTURE(k);
    const bool solid = k < 3 || k >= 9;
    double filled = 0;
    for (PathRole r : {PathRole::SolidInfill, PathRole::TopSolidInfill, PathRole::BridgeInfill})
      filled += role_length(on[k], r);
    CHECK((filled > 0) == solid);
    CHECK((role_length(on[k], PathRole::InternalInfill) > 0) == !solid);
    // The same infill as without the rule (to Clipper's rounding).
    for (PathRole r :
         {PathRole::SolidInfill, PathRole::TopSolidInfill, PathRole::BridgeInfill, PathRole::InternalInfill})
      CHECK(role_length(on[k], r) == Approx(role_length(off[k], r)).epsilon(0.005).margin(1e-6));
  }
}
