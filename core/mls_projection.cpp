#include "core/mls_projection.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

const char* to_string(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::Converged:
      return "converged";
    case ProjectionStatus::NoNeighbours:
      return "no sample within the cutoff radius";
    case ProjectionStatus::NotConverged:
      return "did not converge";
    case ProjectionStatus::FalseSheet:
      return "stopped on the false zero sheet of g";
  }
  return "unknown";
}

Projection project_to_surface(const MlsSurface& surface, const Eigen::Vector3d& start,
                              const ProjectionOptions& options) {
  Projection out;
  const double h = surface.h();
  const double cap = options.max_step_factor * h;
  Eigen::Vector3d x = start;
  int it = 0;

  // Phase 1: weighted-centroid plane.
  for (; it < options.max_iterations; ++it) {
    const MlsSample e = surface.evaluate(x, MlsOrder::Value);
    if (e.status != MlsStatus::Ok) {
      out.status = ProjectionStatus::NoNeighbours;  // evaluate_mls's only failure
      out.point = x;
      out.iterations = it;
      return out;
    }
    const double delta = (x - e.centroid).dot(e.n);
    x -= std::clamp(delta, -cap, cap) * e.n;
    if (std::abs(delta) < 0.05 * h) {
      ++it;
      break;
    }
  }

  // Phase 2: Newton on g.
  for (; it < options.max_iterations; ++it) {
    const MlsSample e = surface.evaluate(x, MlsOrder::Gradient);
    if (e.status != MlsStatus::Ok) {
      out.status = ProjectionStatus::NoNeighbours;  // evaluate_mls's only failure
      break;
    }
    const double gg = e.grad.squaredNorm();
    if (!(gg > 0.0)) break;
    Eigen::Vector3d dx = -(e.g / gg) * e.grad;
    const double len = dx.norm();
    if (len > cap) dx *= cap / len;
    x += dx;
    if (len < options.tolerance * h) {
      out.iterations = it + 1;
      out.point = x;
      out.normal = e.grad / std::sqrt(gg);
      out.residual = std::abs(e.g) / std::sqrt(gg);
      out.status = on_true_sheet(e, x, h) ? ProjectionStatus::Converged : ProjectionStatus::FalseSheet;
      return out;
    }
  }
  out.point = x;
  out.iterations = it;
  return out;
}

}  // namespace mlslice
