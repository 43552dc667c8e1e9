#pragma once
// Second-order correction of the MLS shrinkage (a departure from the paper, which takes the
// zero set of g as the surface). Where the sampled surface curves, the zero of Eq. (2) sits
// at the θ-weighted mean height of the neighbours over the tangent plane, not on the
// surface: about κ h²/2 inside a sphere of curvature κ (docs/mls-surface.md). With the
// shape operator fitted to the sample normals (weighted least squares) and the weighted
// second moments of the neighbours' tangential offsets, the offset to the sampled surface
// is estimated and removed. Point noise enters only through those second moments, so the
// correction does not add the variance of fitting a quadric to the points.
#include <Eigen/Core>
#include <vector>

#include "core/contour_march.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

enum class BiasStatus { Ok, NoSurface, Clamped };

struct BiasEstimate {
  BiasStatus status = BiasStatus::NoSurface;
  double offset = 0.0;                               // along `normal`, from x to the sampled surface
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // ∇g / |∇g|
  double fit = 0.0;  // R² of the linear model of the sample normals (the correction fades from 0.75 to 0.6)
};

// x: a point of the MLS zero set. The offset is clamped to ±max_offset_factor h (at sharp
// edges the quadratic model behind it does not hold); status Clamped says so.
BiasEstimate mls_bias(const MlsSurface& surface, const Eigen::Vector3d& x, double max_offset_factor = 0.25);

struct BiasCorrectionStats {
  std::size_t corrected = 0;  // vertices moved
  std::size_t clamped = 0;    // of those, offsets clamped
  std::size_t skipped = 0;    // left where they were: no surface, or the surface nearly parallel to the plane
  double max_shift = 0.0;     // the largest in-plane move (mm)
};

// Moves each contour vertex within the plane, along the in-plane normal, onto the
// estimated sampled surface: offset / sin(angle between surface and plane), exact for a
// sphere's slices. Vertices where the surface is within 6° of parallel to the plane (at an
// extremum) are left, the move fades out between 12° and 6°, and it is capped at h/2.
BiasCorrectionStats correct_bias(const MlsSurface& surface, const SlicePlane& plane, std::vector<Contour>& contours);

}  // namespace mlslice
