#pragma once
// Marching along the intersection of the MLS surface with a plane {x : d·x = height}
// (paper, "Topologically enhanced slicing algorithm"). The marching direction is
// t_p = n_H × n_S (n_H = d the plane normal, n_S = ∇g/|∇g|), i.e. the paper's
// n_p = n_H × (n_S × n_H) turned by a right angle in the plane: with outward normals this
// runs counter-clockwise seen from +d around outer boundaries and clockwise around holes.
// Every step is corrected back onto the plane and g = 0 by Newton within the plane.
#include <cstdint>
#include <vector>

#include "core/height_function.hpp"
#include "core/mls_surface.hpp"

namespace mlslice {

struct SlicePlane {
  SlicePlane() = default;
  SlicePlane(const HeightFunction& f_, double height_) : f(f_), height(height_) {}
  HeightFunction f;
  double height = 0.0;
  // Non-degenerate saddles lying on the plane (paper Figure 5): marching "naturally stops
  // when it reaches sufficiently close to" one of them, here within `stop_radius` (mm).
  std::vector<Eigen::Vector3d> saddles;
  double stop_radius = 0.0;
  // Non-degenerate saddles just off the plane: there plane ∩ surface has two branches only
  // `gap` apart (a neck), and a step or a seed test longer than that could jump from one
  // to the other. Near them (within max(4 gap, h/2)) steps are capped at gap/4 and seeds
  // are taken as new unless within gap/4 of a marched contour.
  struct NearSaddle {
    Eigen::Vector3d x;
    double gap;
  };
  std::vector<NearSaddle> near_saddles;
};

// The longest step and the seed-test radius allowed at x (see SlicePlane::near_saddles).
double neck_limit(const SlicePlane& plane, const Eigen::Vector3d& x, double h, double otherwise);

// Where the slicer joins open pieces (MarchOptions::join_gap_factor): at the tips of acute
// wedges of material (18-19 degrees, the corpus LetterBlock, 100k points, h = 1.92 mm) the
// ends of the pieces on either side of a tip were 0.9-2.9 h apart, the march having run
// along a fold of the zero set before it was lost.
constexpr double kJoinGapFactor = 4.0;

struct MarchOptions {
  double chord_tol = 0.005;      // mm: chord error bound, also the floor on vertex spacing
  double max_step_factor = 0.5;  // longest step, relative to h
  std::size_t max_points = 2000000;
  double max_gap_factor = 2.0;  // an open piece whose ends are closer than this x h is closed
  // march_from_seeds: open pieces whose ends meet within this x h are joined into closed
  // contours (contour_march.cpp, join_open_pieces); 0, the default: never. The slicer
  // joins at kJoinGapFactor (SliceOptions); the analysis does not (with joined pieces its
  // contours by a degenerate region made the corpus text block genus 3 for 1).
  double join_gap_factor = 0.0;
};

enum class PlanePointStatus { Ok, NoSurface, Tangent };

struct PlanePoint {
  PlanePointStatus status = PlanePointStatus::NoSurface;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d grad = Eigen::Vector3d::Zero();  // ∇g at x
};

// Newton within the plane from a start near the surface: x ← x − g ∇_p g / |∇_p g|²
// (∇_p g the in-plane part of ∇g), steps capped at 0.5 h. Tangent: the surface is
// (nearly) parallel to the plane there, as at a critical point.
PlanePoint refine_on_plane(const MlsSurface& surface, const SlicePlane& plane, const Eigen::Vector3d& start);

enum class ContourStatus { Closed, Open, Failed };

enum class MarchEnd { Closed, AtSaddle, Lost };

struct MarchResult {
  MarchEnd end = MarchEnd::Lost;
  int saddle = -1;  // AtSaddle: the index into plane.saddles
};

// One direction of marching from `start` (on plane ∩ surface) along sign · t_p, appending
// the vertices after `start` to `out`: until the loop closes on `start`, a step comes
// within plane.stop_radius of one of plane.saddles (that step is not taken), or no step
// can be taken (Lost).
MarchResult march_one_way(const MlsSurface& surface, const SlicePlane& plane, const PlanePoint& start, double sign,
                          const MarchOptions& options, std::vector<Eigen::Vector3d>& out);

struct Contour {
  ContourStatus status = ContourStatus::Failed;
  std::vector<Eigen::Vector3d> points;  // closed: first point not repeated
  double length = 0.0;
  double gap = 0.0;        // > 0: closed across a gap (the widest, if joined from pieces) this long (mm)
  bool at_saddle = false;  // Open: a march stopped next to a saddle on the plane (never joined)
};

// Marches from `seed` (a point near plane ∩ surface) forward until the loop closes; if it
// cannot (it runs into a point where the plane is tangent to the surface, as at a saddle
// on the plane, or leaves the samples), it marches backward from the seed too and returns
// the two halves joined as an Open contour (paper Figure 5: seeds far from the saddle,
// sub-contours merged by the caller).
Contour march_contour(const MlsSurface& surface, const SlicePlane& plane, const Eigen::Vector3d& seed,
                      const MarchOptions& options = {});

// Marches a contour from each seed that does not lie on a contour already marched (within
// 0.5 h) or on one of `known` (closed contours), in seed order. With
// march.join_gap_factor > 0, pieces that do not close are then joined where their ends
// meet (a contour so joined is closed across chords; `gap` is the widest). Returns
// `known` followed by the closed contours; the pieces that still do not close (the plane
// touches a critical point, or an artefact sheet near a sharp edge) are counted in `open`.
std::vector<Contour> march_from_seeds(const MlsSurface& surface, const SlicePlane& plane,
                                      const std::vector<Eigen::Vector3d>& seeds, const MarchOptions& march, int& open,
                                      const std::vector<Contour>& known = {});

// Seeds from the samples for a plane f = z: the samples within kSeedSlab h of it on faces
// more than about 45° from parallel to it (|n·d| < kSeedFaceParallel), nearest first, as
// indices into the cloud. A face parallel to the plane meets it nowhere, and seeds nothing
// (measured: 30k face samples made a recovery take 3 s at 100k points).
constexpr double kSeedSlab = 0.5;
constexpr double kSeedFaceParallel = 0.7;
std::vector<std::uint32_t> seed_samples_near_plane(const PointCloud& cloud, const HeightFunction& f, double z,
                                                   double h);

// Appends the points of the closed polygon c with extra points on its edges, so that no
// two consecutive ones are more than `step` apart (for neighbour tests against a contour).
void densify_contour(const Contour& c, double step, std::vector<Eigen::Vector3d>& out);

// Distance from p to the polyline (closed contours include the closing segment).
double distance_to_contour(const Contour& c, const Eigen::Vector3d& p);

}  // namespace mlslice
