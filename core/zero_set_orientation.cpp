#include "core/zero_set_orientation.hpp"

#include <algorithm>

namespace mlslice {

double energy_minimum_fraction(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0.0;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / kOrientationProbes);
  std::size_t probes = 0, minima = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const MlsSample e = surface.evaluate(points[i], MlsOrder::Gradient);
    ++probes;
    if (e.status == MlsStatus::Ok && e.grad.dot(e.n) > 0) ++minima;  // Eq. (1-2): an energy minimum along n
  }
  return static_cast<double>(minima) / static_cast<double>(probes);
}

bool is_surface_loop(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points) {
  return energy_minimum_fraction(surface, points) >= kSurfaceLoopFraction;
}

}  // namespace mlslice
