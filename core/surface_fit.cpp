#include "core/surface_fit.hpp"

#include <cmath>

#include "core/mls_projection.hpp"
#include "core/parallel_for.hpp"

namespace mlslice {

SurfaceFit measure_surface_fit(const MlsSurface& surface, std::size_t probes, unsigned threads) {
  SurfaceFit out;
  const PointCloud& cloud = surface.cloud();
  const std::size_t n = std::min(probes, cloud.size());
  if (n == 0) return out;
  std::vector<double> offset(n, 0.0);
  std::vector<char> ok(n, 0);
  parallel_for(n, threads, [&](std::size_t k) {
    const Eigen::Vector3d& q = cloud.points[k * cloud.size() / n];
    const Projection p = project_to_surface(surface, q);
    if (p.status != ProjectionStatus::Converged) return;
    offset[k] = (q - p.point).dot(p.normal);
    ok[k] = 1;
  });
  double sum = 0, sum2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!ok[k]) continue;
    sum += offset[k];
    sum2 += offset[k] * offset[k];
    ++out.samples;
  }
  if (out.samples == 0) return out;
  out.mean = sum / static_cast<double>(out.samples);
  out.spread = std::sqrt(std::max(0.0, sum2 / static_cast<double>(out.samples) - out.mean * out.mean));
  return out;
}

}  // namespace mlslice
