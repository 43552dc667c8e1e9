#pragma once
// Projection of an arbitrary point onto the MLS surface g = 0 (Eq. 2).
//
// g also vanishes about h away from the surface: f(d) = 2d(1 - d²/h²) is zero at
// d = ±h, where the energy of Eq. (4) along n has a maximum instead of a minimum.
// Plain Newton on g lands on that false sheet from many starts half an h away
// (docs/mls-surface.md, "Measured facts"). We therefore project in two phases:
//  1. onto the weighted-centroid plane {y : (y - c(x))·n(x) = 0}, c = Σθ_i q_i / Σθ_i,
//     repeated until the move is below 0.05 h. The centroid plane has no false sheet:
//     it is a (biased) local fit, reliable from anywhere inside the support;
//  2. Newton on g along ∇g from there, each step capped at 0.5 h, until the step is
//     below `tolerance` · h. The result is accepted only on the true sheet (within 0.5 h
//     of the weighted-centroid plane; the false sheet is about h away, see on_true_sheet
//     in mls_evaluate.hpp); a stop on the false sheet is reported as such.
#include "core/mls_surface.hpp"

namespace mlslice {

enum class ProjectionStatus { Converged, NoNeighbours, NotConverged, FalseSheet };

const char* to_string(ProjectionStatus status);

struct ProjectionOptions {
  int max_iterations = 60;       // both phases together
  double tolerance = 1e-10;      // final Newton step, relative to h
  double max_step_factor = 0.5;  // cap on each step, relative to h
};

struct Projection {
  ProjectionStatus status = ProjectionStatus::NotConverged;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // ∇g/|∇g| at the result
  int iterations = 0;
  double residual = 0.0;  // |g| / |∇g| at the result: a distance estimate
};

Projection project_to_surface(const MlsSurface& surface, const Eigen::Vector3d& start,
                              const ProjectionOptions& options = {});

}  // namespace mlslice
