#include "core/zero_set_orientation.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/parallel_for.hpp"
#include "core/spread_indices.hpp"

namespace mlslice {

namespace {

// Eq. (1-2): a zero of g is on the surface where the energy has a minimum along n(x).
bool is_energy_minimum(const MlsSurface& surface, const Eigen::Vector3d& x) {
  const MlsSample e = surface.evaluate(x, MlsOrder::Gradient);
  return e.status == MlsStatus::Ok && e.grad.dot(e.n) > 0;
}

}  // namespace

double energy_minimum_fraction(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0.0;
  const std::vector<std::size_t> probes = spread_indices(points.size(), kOrientationProbes);
  std::size_t minima = 0;
  for (const std::size_t i : probes) minima += is_energy_minimum(surface, points[i]);
  return static_cast<double>(minima) / static_cast<double>(probes.size());
}

bool is_surface_loop(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points) {
  return energy_minimum_fraction(surface, points) >= kSurfaceLoopFraction;
}

PocketArea pocket_area(const MlsSurface& surface, const CombinatorialAnalysis& combinatorial, unsigned threads) {
  const CombinatorialSurface& cs = combinatorial.surface;
  const SurfaceTopology& topology = combinatorial.topology;
  std::vector<char> off(cs.vertices.size(), 0);
  parallel_for(cs.vertices.size(), threads,
               [&](std::size_t i) { off[i] = !is_energy_minimum(surface, cs.vertices[i]); });
  PocketArea out;
  for (const auto& t : cs.triangles) {
    if (!off[t[0]] || !off[t[1]] || !off[t[2]]) continue;
    if (topology.components[topology.vertex_component[t[0]]].negligible) continue;
    const Eigen::Vector3d& a = cs.vertices[t[0]];
    out.area += 0.5 * (cs.vertices[t[1]] - a).cross(cs.vertices[t[2]] - a).norm();
    out.at = a;
  }
  return out;
}

}  // namespace mlslice
