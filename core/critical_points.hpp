#pragma once
// Steps 1-3 of the Morse analysis: candidates (Eq. 7), refinement of the Lagrange
// system (Eq. 6) by Gauss-Newton with the Jacobian of Eq. (8), classification by the
// bordered Hessian (Eq. 9, Table 1) and the sign of λ (Table 2).
#include "core/critical_point.hpp"
#include "core/height_function.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

struct CandidateOptions {
  // Pre-filter: only samples whose own normal is within this angle of ±d are projected.
  // It can miss a critical point only where every nearby sample normal is off by more
  // (estimated normals noisier than 30°, or features narrower than the spacing).
  double prefilter_degrees = 30.0;
  double phi_epsilon = 0.05;  // Eq. (7): φ < ε keeps a candidate (the normal within 13° of d)
  // Departure from the paper (which refines every candidate): of the candidates in one
  // cube of this side (relative to h), facing the same way (up or down), only the one of
  // smallest φ is refined. Candidates that close converge to the same critical point, or
  // to the same degenerate region (a flat face gave 35k–68k candidates on the corpus at
  // 100k points, every one refined, 2.9–6 s). Half an h keeps a region's extent finely
  // enough for its rim test (members within 1.5 h, critical_entities.cpp); 0 refines all.
  double thin_cell_factor = 0.5;
  unsigned threads = 0;       // 0: all cores
};

enum class RefineStatus { Converged, NotConverged, LeftSurface };

struct RefinedPoint {
  RefineStatus status = RefineStatus::NotConverged;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double lambda = 0.0;  // with ∇g scaled to unit length at the start
  int iterations = 0;
};

struct CandidateReport {
  std::size_t samples = 0;
  std::size_t prefiltered = 0;  // passed the sample-normal filter
  std::size_t candidates = 0;   // φ < ε after projection
  std::size_t refined = 0;      // candidates refined (one per cell, CandidateOptions::thin_cell_factor)
  std::size_t converged = 0;
  std::vector<Eigen::Vector3d> not_converged;  // candidates whose refinement failed
  double seconds_candidates = 0, seconds_refine = 0;
};

// Solves ∇f + λ∇g = 0, g = 0 (Eq. 6) from `start`.
RefinedPoint refine_critical_point(const MlsSurface& surface, const HeightFunction& f, const Eigen::Vector3d& start);

// Classifies a refined point: signature of the bordered Hessian (Eq. 9), restricted
// Hessian eigen-decomposition, type from Table 1 and the sign of λ (Table 2: λ > 0 top
// saddle, λ < 0 bottom saddle). `degenerate` is set when the restricted Hessian is
// singular relative to its scale.
CriticalPoint classify_critical_point(const MlsSurface& surface, const HeightFunction& f, const RefinedPoint& p);

// Candidates from every (pre-filtered) sample, thinned to one per cell, refined; converged
// results in sample order (duplicates not merged).
std::vector<RefinedPoint> find_critical_candidates(const MlsSurface& surface, const HeightFunction& f,
                                                   const CandidateOptions& options, CandidateReport& report);

}  // namespace mlslice
