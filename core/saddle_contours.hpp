#pragma once
// Contours of a plane through non-degenerate saddles (paper Figure 5 and "Topologically
// enhanced slicing algorithm"). At a saddle on the plane, plane ∩ surface is a figure-8:
// four branches meet there and t_p vanishes, so marching "naturally stops when it reaches
// sufficiently close to" it. The sub-contours between saddles are marched and merged
// through each saddle into closed loops that touch at the saddle point.
//
// Which two of a saddle's four branches a loop joins decides the count. The loops are
// those just below a top saddle (two contours about to merge, Table 2) and just above a
// bottom saddle (two just split), each pinched to the saddle point: then ζ on the plane is
// ζ below it plus one per bottom saddle on it, and every loop is simple.
//
// Departure from the paper's wording: its seeds are "far away from" the saddle, marched
// clockwise and counter-clockwise until both ends stop at it. Here each sub-contour is
// marched once, from where it leaves a saddle (the branch's crossing with a circle of
// radius r around it) until it reaches the next saddle: the same sub-contours, each marched
// once, with no search for a far seed.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/contour_march.hpp"

namespace mlslice {

struct PlaneSaddle {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // on the plane
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // ∇g / |∇g| at x (±d)
  bool top = true;                                   // TopSaddle (merge) or BottomSaddle (split)
};

struct SaddleContours {
  bool ok = false;
  std::string failure;                 // why not, when !ok
  std::vector<Contour> loops;          // closed, each running once through one saddle or more
  std::vector<Eigen::Vector3d> pinch;  // the saddle points the loops share (vertices of them)
  double radius = 0.0;                 // of the circle where the branches were found (mm)
  double stop_radius = 0.0;            // marching stops this close to a saddle (0.75 radius)
};

// `plane.saddles` and `plane.stop_radius` are set by this function from `saddles`.
SaddleContours march_through_saddles(const MlsSurface& surface, SlicePlane plane,
                                     const std::vector<PlaneSaddle>& saddles, const MarchOptions& march);

}  // namespace mlslice
