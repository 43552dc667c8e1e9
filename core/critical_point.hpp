#pragma once
// Critical points of the height function restricted to the MLS surface (paper section
// "Topological analysis for Morse functions defined on MLS surfaces").
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mlslice {

// Table 2. Going up through the point: Max removes a contour, TopSaddle merges two,
// BottomSaddle splits one, Min creates one.
enum class CriticalType { Max, TopSaddle, BottomSaddle, Min };

std::string to_string(CriticalType type);

// Contour change and Euler contribution of an ordinary (non-degenerate) critical point.
int delta_contours(CriticalType type);  // Table 2: -1, -1, +1, +1
int euler_index(CriticalType type);     // +1 extrema, -1 saddles
inline bool is_saddle(CriticalType type) { return type == CriticalType::TopSaddle || type == CriticalType::BottomSaddle; }

struct CriticalPoint {
  int id = -1;
  CriticalType type = CriticalType::Max;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double height = 0.0;                               // f(position)
  double lambda = 0.0;                               // Lagrange multiplier of Eq. (6), with ∇g scaled to unit length
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // ∇g / |∇g|
  // Eigen-decomposition of the Hessian of f restricted to the surface, in the tangent
  // plane: eigenvalues ascending, with their (3-D) unit eigenvectors.
  Eigen::Vector2d eigenvalues = Eigen::Vector2d::Zero();
  Eigen::Vector3d eigenvectors[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int signature = 0;  // of the bordered Hessian, Eq. (9): -2 max, 0 saddle, +2 min
  // A degenerate entity is a region of adjacent critical points treated as one (paper,
  // "Slicing under degeneracy"): its members, and its boundary contours just above and
  // below.
  bool degenerate = false;
  std::vector<Eigen::Vector3d> members;
  std::vector<std::vector<Eigen::Vector3d>> boundary;  // contours_below first, then above
  double boundary_below_height = 0.0;                  // the planes those contours lie in
  double boundary_above_height = 0.0;
  int contours_below = 0;  // contours just below the entity that end at it
  int contours_above = 0;  // contours just above that start at it
  int delta_contours = 0;  // contours_above - contours_below
  int euler = 0;           // contribution to χ
};

// A non-degenerate saddle: the paper's Figure 5 case.
inline bool is_ordinary_saddle(const CriticalPoint& e) { return !e.degenerate && is_saddle(e.type); }

}  // namespace mlslice
