// The combinatorial surface and its topology: exact χ, genus and level-set loops on
// meshes whose answer is known, and on the surfaces built from sampled analytic shapes.
#include "core/combinatorial_topology.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "core/analytic_mesh.hpp"
#include "core/morse_analysis.hpp"
#include "support/exact_slices.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

CombinatorialSurface from_mesh(const TriangleMesh& mesh, double cell) {
  CombinatorialSurface s;
  s.cell = cell;
  s.h = 0.01;  // nothing in these meshes is negligible
  s.vertices = mesh.vertices;
  for (const auto& f : mesh.faces)
    s.triangles.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[1]),
                           static_cast<std::uint32_t>(f[2])});
  return s;
}

// An octahedron with vertices at z = -1, 0 (four) and +1.
CombinatorialSurface octahedron() {
  CombinatorialSurface s;
  s.cell = 1.0;
  s.h = 0.01;
  s.vertices = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t a = 1 + k, b = 1 + (k + 1) % 4;
    s.triangles.push_back({0, b, a});
    s.triangles.push_back({5, a, b});
  }
  return s;
}

}  // namespace

TEST_CASE("combinatorial topology: an octahedron is one sphere, its level sets one loop, ties above", "[combinatorial]") {
  const CombinatorialSurface s = octahedron();
  const SurfaceEdges e = surface_edges(s);
  const SurfaceTopology t = surface_topology(s, e);
  CHECK(e.edges.size() == 12);
  CHECK(t.boundary_edges == 0);
  CHECK(t.nonmanifold_edges == 0);
  REQUIRE(t.components.size() == 1);
  CHECK(t.euler == 2);
  CHECK(t.genus == 0);
  const LevelSetIndex levels(s, e, t, HeightFunction{});
  CHECK(levels.loops(-1.5).empty());
  CHECK(levels.loops(1.5).empty());
  for (double z : {-0.5, 0.0, 0.5}) {
    CAPTURE(z);
    const std::vector<LevelLoop> loops = levels.loops(z);
    REQUIRE(loops.size() == 1);
    CHECK(loops[0].points.size() == 4);
    for (const Eigen::Vector3d& p : loops[0].points) CHECK(p.z() == Approx(z));
  }
  // At z = 0 the four equator vertices count as above: the loop runs on the lower edges,
  // at the equator itself, a square of side √2.
  CHECK(levels.loops(0.0)[0].length == Approx(4.0 * std::sqrt(2.0)));
  // At the top vertex's own height it counts as above too: the plane cuts nothing above it.
  CHECK(levels.loops(1.0).size() == 1);
}

TEST_CASE("combinatorial topology: meshes of the analytic shapes have their genus and exact level sets", "[combinatorial]") {
  const ShapeKind kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::Box, ShapeKind::BoxWithHole);
  CAPTURE(shape_name(kind));
  const TriangleMesh mesh = mesh_shape(kind, 64);
  const CombinatorialSurface s = from_mesh(mesh, 1.0);
  const SurfaceEdges e = surface_edges(s);
  const SurfaceTopology t = surface_topology(s, e);
  CHECK(t.boundary_edges == 0);
  CHECK(t.counted == 1);
  CHECK(t.genus == make_shape(kind)->genus());
  CHECK(t.euler == 2 - 2 * t.genus);
  const LevelSetIndex levels(s, e, t, HeightFunction{});
  const BoundingBox b = make_shape(kind)->bounds();
  for (double z = b.min.z() + 0.05; z < b.max.z(); z += 0.37) {
    CAPTURE(z);
    CHECK(static_cast<int>(levels.loops(z).size()) == test::exact_contours(kind, z));
  }
}

TEST_CASE("combinatorial surface of sampled shapes: closed, their genus, near the surface, ζ exact", "[combinatorial]") {
  const auto kind = GENERATE(from_range(all_shape_kinds()));
  CAPTURE(shape_name(kind));
  const auto s = test::sampled_surface(kind, 20000);
  const auto c = analyse_combinatorial(*s.surface, HeightFunction{}, CombinatorialOptions{});
  REQUIRE(c->surface.status == CombinatorialStatus::Ok);
  CHECK(c->topology.boundary_edges == 0);
  CHECK(c->topology.nonmanifold_edges == 0);
  CHECK(c->topology.counted == 1);
  CHECK(c->topology.genus == s.shape->genus());
  // The vertices lie within a grid cell of the sampled surface; on the boxes within h more,
  // because the MLS zero set itself rounds their sharp edges over about h (measured in
  // "boxes: the sharp edges are rounded over about h").
  double worst = 0.0;
  for (const Eigen::Vector3d& v : c->surface.vertices) worst = std::max(worst, s.shape->distance(v));
  const bool sharp = kind == ShapeKind::Box || kind == ShapeKind::BoxWithHole;
  CHECK(worst < (sharp ? s.h + c->surface.cell : c->surface.cell));
  if (test::exact_contours(kind, 0.0) < 0) return;  // no closed form (tilted torus, monkey saddle)
  // ζ(z) of the combinatorial surface against the exact slice, away from the critical
  // heights: within 0.3 mm of them the MLS surface and the shape may differ by O(h²); on
  // the boxes within h + a cell of their flat faces, where the MLS zero set rounds the
  // edges over about h and the grid's vertices lie a fraction of a cell off it (the
  // slicer calls such layers near_event, core/slicer.hpp).
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  const BoundingBox b = s.shape->bounds();
  const double band = sharp ? s.h + c->surface.cell : 0.3;
  for (double z = b.min.z() + 0.05; z < b.max.z(); z += 0.37) {
    bool near_critical = false;
    for (const CriticalPoint& e : a.entities.entities) near_critical |= std::abs(e.height - z) < band;
    if (near_critical) continue;
    CAPTURE(z);
    CHECK(static_cast<int>(c->levels->loops(z).size()) == test::exact_contours(kind, z));
  }
}

TEST_CASE("combinatorial surface: two shapes in one cloud are two components",
          "[combinatorial]") {
  // Two spheres 2 mm apart (radius 10, centres 22 mm apart): two components of genus 0.
  const auto sphere = make_shape(ShapeKind::Sphere);
  Random rng(11);
  PointCloud cloud = sample_shape(*sphere, 10000, 0.0, rng);
  PointCloud other = sample_shape(*sphere, 10000, 0.0, rng);
  for (std::size_t i = 0; i < other.size(); ++i) {
    cloud.points.push_back(other.points[i] + Eigen::Vector3d(22, 0, 0));
    cloud.normals.push_back(other.normals[i]);
  }
  const double h = 2.0 * 0.84 * std::sqrt(sphere->area() / 10000.0);
  UniformGridIndex index(cloud.points, 3.0 * h);
  MlsSurface surface(cloud, index, h);
  const auto c = analyse_combinatorial(surface, HeightFunction{}, CombinatorialOptions{});
  CHECK(c->topology.boundary_edges == 0);
  CHECK(c->topology.counted == 2);
  CHECK(c->topology.genus == 0);
  CHECK(c->levels->loops(0.0).size() == 2);
  CHECK(c->levels->loops(0.0)[0].component != c->levels->loops(0.0)[1].component);
}

TEST_CASE("combinatorial surface: a boss's top too small for the flat triangles is a face by its samples",
          "[combinatorial]") {
  // The box (20 x 16 x 12, its top at z = 6; h 0.46 mm at 20k points) with a boss of
  // radius 1 mm and height 1 mm on its top, sampled at the box's density (13 samples a
  // mm²): 42 samples on the boss's top, at z = 7 to rounding. Its top is about 4 h across,
  // a few grid cells: the triangles flat at its height are too few for a face.
  auto s = test::sampled_surface(ShapeKind::Box, 20000);
  PointCloud cloud;
  for (std::size_t i = 0; i < s.cloud.size(); ++i) {
    const Eigen::Vector3d& p = s.cloud.points[i];
    if (p.z() > 6.0 - 1e-9 && p.head<2>().norm() < 1.0) continue;  // under the boss
    cloud.points.push_back(p);
    cloud.normals.push_back(s.cloud.normals[i]);
  }
  const double density = 20000.0 / s.shape->area();
  Random rng(11);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < static_cast<int>(density * pi); ++k) {  // the top, by area
    const double r = std::sqrt(rng.uniform()), a = rng.uniform(0.0, 2.0 * pi);
    cloud.points.emplace_back(r * std::cos(a), r * std::sin(a), 7.0);
    cloud.normals.emplace_back(0.0, 0.0, 1.0);
  }
  for (int k = 0; k < static_cast<int>(density * 2.0 * pi); ++k) {  // the side
    const double a = rng.uniform(0.0, 2.0 * pi), z = rng.uniform(6.0, 7.0);
    cloud.points.emplace_back(std::cos(a), std::sin(a), z);
    cloud.normals.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  const UniformGridIndex index(cloud.points, 3.0 * s.h);
  const MlsSurface surface(cloud, index, s.h);
  const auto c = analyse_combinatorial(surface, HeightFunction{}, CombinatorialOptions{});
  // The faces: exactly the box's bottom and top and the boss's top, at the samples'
  // heights; by the triangles, not the boss's top.
  REQUIRE(c->face_heights.size() == 3);
  CHECK(c->face_heights[0] == Approx(-6.0).margin(1e-6 * s.h));
  CHECK(c->face_heights[1] == Approx(6.0).margin(1e-6 * s.h));
  CHECK(c->face_heights[2] == Approx(7.0).margin(1e-6 * s.h));
  CHECK(std::none_of(c->flat_heights.begin(), c->flat_heights.end(),
                     [&](double z) { return std::abs(z - 7.0) < 0.25 * s.h; }));
}

TEST_CASE("combinatorial surface: the flat faces across the height are found, and no others", "[combinatorial]") {
  // The box (20 x 16 x 12, centred) has its flat faces at z = ±6; its vertical faces put
  // rows of vertices at every grid plane's height but no triangle flat (the header). The
  // sphere and the flat torus (whose top and bottom circles are degenerate, not faces)
  // have none.
  for (const ShapeKind kind : {ShapeKind::Box, ShapeKind::BoxWithHole, ShapeKind::Sphere, ShapeKind::TorusFlat}) {
    CAPTURE(shape_name(kind));
    const auto s = test::sampled_surface(kind, 20000);
    const auto c = analyse_combinatorial(*s.surface, HeightFunction{}, CombinatorialOptions{});
    const bool boxed = kind == ShapeKind::Box || kind == ShapeKind::BoxWithHole;
    if (!boxed) {
      CHECK(c->flat_heights.empty());
      CHECK(c->face_heights.empty());
      continue;
    }
    // Both faces are found; any other flat height lies within 0.05 h of one: over the box
    // with a hole's top face a few corners 0.044 h above it, by the hole's rim, are inside
    // by the winding number and outside by g, and the vertices on their edges, 0.01 h
    // from them, lie in their grid plane (morse-analysis.md, step 2; with the MLS rule's
    // sides only the two faces, measured).
    const BoundingBox b = s.shape->bounds();
    auto found = [&](double z) {
      for (double f : c->flat_heights)
        if (std::abs(f - z) < 1e-3 * s.h) return true;
      return false;
    };
    CHECK(found(b.min.z()));
    CHECK(found(b.max.z()));
    for (double f : c->flat_heights) {
      CAPTURE(f);
      CHECK(std::min(std::abs(f - b.min.z()), std::abs(f - b.max.z())) < 0.05 * s.h);
    }
    // By the samples, the two faces exactly, those heights by the triangles with them.
    REQUIRE(c->face_heights.size() == 2);
    CHECK(c->face_heights[0] == Approx(b.min.z()).margin(1e-6 * s.h));
    CHECK(c->face_heights[1] == Approx(b.max.z()).margin(1e-6 * s.h));
  }
}
