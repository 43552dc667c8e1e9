#include "core/analytic_mesh.hpp"

#include <catch2/catch.hpp>
#include <map>

using namespace mlslice;

TEST_CASE("meshes of the fixtures are closed, outward and of the right volume", "[mesh]") {
  const double pi = 3.14159265358979323846;
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::Box, ShapeKind::BoxWithHole);
  CAPTURE(shape_name(kind));
  const TriangleMesh m = mesh_shape(kind, 256);
  // Every directed edge once, and its reverse once: closed and consistently oriented.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) ++edges[{f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)]}];
  for (const auto& [e, count] : edges) {
    REQUIRE(count == 1);
    REQUIRE(edges.count({e.second, e.first}) == 1);
  }
  double exact = 0;
  switch (kind) {
    case ShapeKind::Sphere:
      exact = 4.0 / 3.0 * pi * 1000.0;
      break;
    case ShapeKind::TorusFlat:
      exact = 2 * pi * pi * 10.0 * 16.0;
      break;
    case ShapeKind::Box:
      exact = 20.0 * 16.0 * 12.0;
      break;
    default:
      exact = 30.0 * 24.0 * 12.0 - pi * 36.0 * 12.0;
  }
  // Inscribed polygons: 256 segments lose about (2π/256)²/6 = 1e-4 of a circle's area.
  CHECK(mesh_volume(m) == Approx(exact).epsilon(1e-3));
}
