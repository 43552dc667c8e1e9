#pragma once
// Normal estimation, orientation and average spacing (CGAL Point Set Processing).
#include <cstddef>

#include "core/point_cloud.hpp"

namespace mlslice {

enum class NormalFit { Jet, Pca };

struct NormalEstimate {
  std::size_t components = 0;  // MST orientation passes needed (one per connected part)
  std::size_t flipped = 0;     // components whose normals were flipped by the outward rule
  std::size_t unoriented = 0;  // points no orientation pass reached
};

// Replaces cloud.normals: fit (jet or PCA over k neighbours), orient consistently with
// CGAL's MST orientation, then the outward rule. CGAL's MST starts each part at its
// highest point; we make that point's normal point up (+z), flipping the whole part if
// not. The point of largest z of a closed surface always has an outward normal with
// positive z, so this is outward for every closed part; it cannot help an open scan
// (a bowl scanned from inside), nor parts whose k-neighbour graphs touch.
//
// threads: worker threads of the fit (0: all cores; 1: this thread only, no TBB worker).
NormalEstimate estimate_normals(PointCloud& cloud, std::size_t k, NormalFit fit, unsigned threads = 0);

// Mean over all points of the mean distance to their k nearest neighbours, mm; threads
// as for estimate_normals.
double average_spacing(const PointCloud& cloud, std::size_t k = 6, unsigned threads = 0);

}  // namespace mlslice
