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
#include <vector>

#include "core/mls_surface.hpp"

namespace mlslice {

constexpr std::size_t kOrientationProbes = 32;
// Between the pockets' 79 % and the part's loops' 97 % (measured, above).
constexpr double kSurfaceLoopFraction = 0.9;

double energy_minimum_fraction(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points);

bool is_surface_loop(const MlsSurface& surface, const std::vector<Eigen::Vector3d>& points);

}  // namespace mlslice
