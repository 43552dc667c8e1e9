#pragma once
// Whether a closed loop of g's zero set lies on the MLS surface or is an artefact of it.
//
// The surface of Amenta–Kil is where g vanishes *and* the energy e(y, n(x)) of Eq. (4) has
// a minimum along n(x) (Eq. 1–2), i.e. where ∇g · n(x) > 0. A zero of g with ∇g · n < 0 is
// an energy maximum: a false sheet, or a pocket of the wrong sign inside a wall or a gap
// thinner than the kernel (there the two faces' opposite normals nearly cancel in Eq. 3).
// Point by point the sign is not reliable next to sharp edges, where n(x) and ∇g part
// (core/mls_evaluate.hpp, on_true_sheet); over a whole loop it is: on the corpus text
// block at 100k points every loop of the part had the sign right at 97 % or more of its
// probes, every pocket loop along its 1.75 mm rim at 79 % or less (docs/slicing.md).
//
// Input: the loop's points (mm, any order along it). Output: the fraction of up to
// kOrientationProbes probes, evenly spread along the points, where the MLS evaluates and
// ∇g · n(x) > 0; a loop is the surface's when that fraction is at least kSurfaceLoopFraction.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/combinatorial_topology.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

constexpr std::size_t kOrientationProbes = 32;
// Between the pockets' 79 % and the part's loops' 97 % (measured, above).
constexpr double kSurfaceLoopFraction = 0.9;

// The fraction (0..1) of the probes along `points` that are energy minima along n; 0 for
// no points.
double energy_minimum_fraction(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points);

// Whether that fraction is at least kSurfaceLoopFraction.
bool is_surface_loop(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points);

// The same test over a whole combinatorial surface: the area (mm²) of the triangles of
// its counted components whose three vertices are all energy maxima along n (or where the
// MLS does not evaluate), the pockets of g inside walls thinner than the kernel, and a
// vertex of one (mm). Every vertex is evaluated once (about 0.35 s for the 257k vertices
// of the corpus chamfered block on 2 threads).
struct PocketArea {
  double area = 0.0;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
};
PocketArea pocket_area(const MlsSurface& surface, const CombinatorialAnalysis& combinatorial, unsigned threads = 0);

}  // namespace mlslice
