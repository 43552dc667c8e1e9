#pragma once
// Step 4-5 of the Morse analysis: refined critical points are merged (same point),
// clustered (within 3 h of each other and within the persistence threshold in height)
// and each cluster becomes one entity. A single
// non-degenerate point is an ordinary critical point. Any other cluster is a region —
// a flat face, a circle of maxima, or a noise cluster — and is classified by the
// contours just below and just above it (paper, "Identify degenerate region": compare
// the region with its wedges):
//   b_below contours at z0 - δ and b_above at z0 + δ pass by the region;
//   Δ = b_above - b_below (contour change going up), and χ of the region, taken as a
//   genus-0 piece of surface bounded by b_below + b_above curves, is 2 - b_below - b_above.
// A region with b_below = b_above = 1 changes nothing (Δ = 0, χ = 0): a cluster of noise
// (max-saddle or min-saddle pairs closer than h) or a gently sloping flat; it is cancelled
// and reported. This is the spatial half of the noise handling; the height half is the
// persistence cancellation in morse_smale.hpp.
#include "core/contour_march.hpp"
#include "core/critical_points.hpp"

namespace mlslice {

struct EntityOptions {
  double merge_factor = 0.01;  // refined points closer than this x h are the same point
  double link_factor = 3.0;    // points closer than this x h ...
  double persistence = 0.0;    // ... and closer in height than this (mm; 0: 0.5 h) share a cluster
  double delta_factor = 1.0;   // the planes z0 ± δ, δ >= this x h
  unsigned threads = 0;
  MarchOptions march{0.0};  // chord_tol 0: 0.05 h (contours next to regions are only counted)
};

struct CancelledCluster {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double height = 0;
  std::vector<CriticalType> members;
  std::string reason;
};

struct EntityResult {
  std::vector<CriticalPoint> entities;  // ids 0..n-1, sorted by height, then position
  std::vector<CancelledCluster> cancelled;
  std::vector<std::string> warnings;
  std::size_t unique_points = 0;
};

EntityResult build_critical_entities(const MlsSurface& surface, const HeightFunction& f,
                                     const std::vector<RefinedPoint>& refined, const EntityOptions& options = {});

// The closed contours of the plane that pass within `radius` of any of `near` (seeded
// from the samples there). Pieces that do not close (the plane touches a critical point,
// or an artefact sheet near a sharp edge) are not returned; they are counted in `open`.
// threads: workers for the seeding integral lines (0: all cores; 1 from inside a loop
// that is already parallel, so that loops do not multiply threads).
std::vector<Contour> contours_near(const MlsSurface& surface, const SlicePlane& plane,
                                   const std::vector<Eigen::Vector3d>& near, double radius, const MarchOptions& march,
                                   int& open, unsigned threads);

}  // namespace mlslice
