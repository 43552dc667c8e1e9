#pragma once
// The rungs of the recovery of a layer whose ζ(z) comes from the combinatorial surface
// (its level-set loops, core/combinatorial_topology.hpp) that work on one plane's loops
// alone, when the contours marched from one seed per loop do not number ζ: the loops say
// where the zero set is, so what marching misses is its own fault, and each rung uses the
// loops to put it right or declines. (The rungs that look at the plane h past a flat face,
// and the ladder's order, are core/slicer.cpp's recover_with_loops.)
//
// Inputs: the MLS surface (h in mm), the slicing plane, the loops at the plane's height
// (points in mm, each within a grid cell, 0.75 h, of the zero set) and the marched
// contours. Outputs: contours on the plane, oriented as marching orients them (along
// d × ∇g: counter-clockwise around outer boundaries seen from +d). Used by core/slicer.cpp.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/combinatorial_topology.hpp"
#include "core/contour_march.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

// A marched contour and a loop are the same where they come within this many h: the loop
// lies within a grid cell (0.75 h) of the zero set, the contour on it.
constexpr double kLoopMatchFactor = 1.0;
// Points along a loop at which it is compared with a contour.
constexpr std::size_t kLoopProbes = 16;
// A loop shorter than this many h is no outline to bridge: the combinatorial surface's
// loops with no MLS zero set under them (between the letters of a text, a few cells
// across) and the wobbles of a flat face's rounding are that short.
constexpr double kBridgeMinLength = 8.0;

// Seeds along every loop, a quarter h apart: finer than the 0.5 h within which
// march_from_seeds takes a seed as already marched, so a loop whose first point refined
// onto a neighbouring contour gets another chance from each of them.
std::vector<Eigen::Vector3d> dense_loop_seeds(const std::vector<LevelLoop>& loops, double h);

// Whether the contour passes near the loop: within kLoopMatchFactor h at one of
// kLoopProbes to 2 kLoopProbes points along it (every (size / kLoopProbes)-th).
bool loop_near_contour(const LevelLoop& l, const Contour& c, double h);

// Whether the contour follows the loop: within kLoopMatchFactor h at 90 % (kFollowShare)
// or more of kLoopProbes points along it.
bool loop_follows_contour(const LevelLoop& l, const Contour& c, double h);

// A loop taken onto plane ∩ surface point by point (refine_on_plane), for a loop marching
// did not follow (it broke off where the zero set has a gap wider than its leaps).
// `contour` is empty (no points) where the loop is shorter than 8 h or fewer than 70 % of
// its points refine within h of where they start. `as_loop`: the refined points folded
// over one another (two branches of the zero set within reach), so the contour is the
// loop itself moved onto the plane, a simple polygon within a grid cell of the zero set.
struct BridgedLoop {
  Contour contour;
  bool as_loop = false;
};
BridgedLoop bridge_loop(const MlsSurface& surface, const SlicePlane& plane, const LevelLoop& l);

// Every loop that no contour passes near (loop_near_contour), bridged and appended to
// `contours` unless it would cross one of them. A loop too short to bridge (under
// kBridgeMinLength h) is taken as the loop itself only with `short_loops` (the caller's
// word that the loops' count is settled about the plane: a small piece between two
// tunnels, which the MLS surface rounds away, measured on the corpus's tunnelled cube; the
// loops between a text's letters, with no zero set under them, come and go within a band).
// Counts what was taken.
struct BridgeCount {
  std::size_t bridged = 0;  // loops appended
  std::size_t as_loop = 0;  // of those, taken as the loop itself (BridgedLoop::as_loop)
};
BridgeCount bridge_unfollowed_loops(const MlsSurface& surface, const SlicePlane& plane,
                                    const std::vector<LevelLoop>& loops, std::vector<Contour>& contours,
                                    bool short_loops);

// Where the kernel is wider than a gap between two pieces of the part, the MLS zero set
// joins them and one marched contour follows two or more loops (most of each loop's probes
// lie near it). Such a contour is no loop's own: it is replaced by the loops it follows,
// each bridged (bridge_loop), or the loop itself where a bridged loop would cross another
// contour (both sides of the gap refined onto the one joined zero set). A loop too short to
// bridge (under kBridgeMinLength h: a cone's tip beside another part) is taken as the loop
// itself only with `short_loops` (the caller's word that the loops' count is settled about
// the plane: next to a flat face the rounding of its edge gives short loops of its own).
// Declines where two loops one contour follows run alongside each other (a pocket inside a
// thin wall beside the wall's own loop, not two pieces), where a contour follows no loop,
// where a loop to take as itself does not tell its turn, and unless the result has exactly
// `zeta` contours and none crossing; then `contours` is left as it was and `split` is 0.
// Measured in docs/real-parts.md ("Pieces joined across a gap").
struct SplitCount {
  std::size_t split = 0;        // contours replaced
  std::size_t loops_taken = 0;  // loops put in their place
  std::size_t as_loop = 0;      // of those, the loop itself
};
SplitCount split_merged_contours(const MlsSurface& surface, const SlicePlane& plane,
                                 const std::vector<LevelLoop>& loops, int zeta, std::vector<Contour>& contours,
                                 bool short_loops);

}  // namespace mlslice
