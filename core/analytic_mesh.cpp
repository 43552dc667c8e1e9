#include "core/analytic_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mlslice {

namespace {

constexpr double kPi = 3.14159265358979323846;

int add(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p);
  return static_cast<int>(m.vertices.size()) - 1;
}

// A closed grid over (u, v) ∈ [0, 2π)², both directions periodic.
TriangleMesh torus_grid(double R, double r, int nu, int nv) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      add(m, {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

TriangleMesh uv_sphere(double r, int n) {
  TriangleMesh m;
  const int rings = n / 2;
  const int south = add(m, {0, 0, -r});
  for (int k = 1; k < rings; ++k) {
    const double phi = -kPi / 2 + kPi * k / rings;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * i / n;
      add(m, {r * std::cos(phi) * std::cos(t), r * std::cos(phi) * std::sin(t), r * std::sin(phi)});
    }
  }
  const int north = add(m, {0, 0, r});
  auto id = [&](int k, int i) { return 1 + (k - 1) * n + (i + n) % n; };
  for (int i = 0; i < n; ++i) m.faces.push_back({south, id(1, i + 1), id(1, i)});
  for (int k = 1; k + 1 < rings; ++k)
    for (int i = 0; i < n; ++i) {
      m.faces.push_back({id(k, i), id(k, i + 1), id(k + 1, i + 1)});
      m.faces.push_back({id(k, i), id(k + 1, i + 1), id(k + 1, i)});
    }
  for (int i = 0; i < n; ++i) m.faces.push_back({north, id(rings - 1, i), id(rings - 1, i + 1)});
  return m;
}

// The rectangle |x| <= a, |y| <= b, with a hole of radius R (R = 0: none), between
// z = -c and z = c. The faces' rings are joined by rays from the centre, with the
// rectangle's corners among them.
TriangleMesh box_with_hole(double a, double b, double c, double R, int n) {
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * kPi * i / n);
  for (double t : {std::atan2(b, a), std::atan2(b, -a), std::atan2(-b, -a) + 2 * kPi, std::atan2(-b, a) + 2 * kPi})
    angles.push_back(t);
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }),
               angles.end());
  const int m = static_cast<int>(angles.size());
  TriangleMesh mesh;
  std::vector<int> rect[2], hole[2];
  for (int s = 0; s < 2; ++s) {
    const double z = s == 0 ? -c : c;
    for (double t : angles) {
      const double dx = std::cos(t), dy = std::sin(t);
      const double k = std::min(std::abs(dx) > 1e-15 ? a / std::abs(dx) : INFINITY,
                                std::abs(dy) > 1e-15 ? b / std::abs(dy) : INFINITY);
      rect[s].push_back(add(mesh, {k * dx, k * dy, z}));
      if (R > 0) hole[s].push_back(add(mesh, {R * dx, R * dy, z}));
    }
  }
  const int centre_bottom = R > 0 ? -1 : add(mesh, {0, 0, -c}), centre_top = R > 0 ? -1 : add(mesh, {0, 0, c});
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    // Outer walls, outward.
    mesh.faces.push_back({rect[0][i], rect[0][j], rect[1][j]});
    mesh.faces.push_back({rect[0][i], rect[1][j], rect[1][i]});
    if (R > 0) {
      // Top (normal +z) and bottom (normal -z) annuli; the hole's wall faces the axis.
      mesh.faces.push_back({hole[1][i], rect[1][i], rect[1][j]});
      mesh.faces.push_back({hole[1][i], rect[1][j], hole[1][j]});
      mesh.faces.push_back({hole[0][i], rect[0][j], rect[0][i]});
      mesh.faces.push_back({hole[0][i], hole[0][j], rect[0][j]});
      mesh.faces.push_back({hole[0][i], hole[1][j], hole[0][j]});
      mesh.faces.push_back({hole[0][i], hole[1][i], hole[1][j]});
    } else {
      mesh.faces.push_back({centre_top, rect[1][i], rect[1][j]});
      mesh.faces.push_back({centre_bottom, rect[0][j], rect[0][i]});
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh mesh_shape(ShapeKind kind, int segments) {
  switch (kind) {
    case ShapeKind::Sphere:
      return uv_sphere(10.0, segments);
    case ShapeKind::TorusFlat:
      return torus_grid(10.0, 4.0, segments, segments / 2);
    case ShapeKind::Box:
      return box_with_hole(10.0, 8.0, 6.0, 0.0, 4);
    case ShapeKind::BoxWithHole:
      return box_with_hole(15.0, 12.0, 6.0, 6.0, segments);
    default:
      throw std::invalid_argument("no mesh for the shape '" + shape_name(kind) +
                                  "', expected sphere, torus-flat, box or box-hole");
  }
}

double mesh_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& f : mesh.faces)
    v += mesh.vertices[static_cast<std::size_t>(f[0])].dot(
             mesh.vertices[static_cast<std::size_t>(f[1])].cross(mesh.vertices[static_cast<std::size_t>(f[2])])) /
         6.0;
  return v;
}

}  // namespace mlslice
