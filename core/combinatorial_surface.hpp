#pragma once
// A combinatorial surface of the MLS zero set: a triangle mesh whose topology is that of
// {g = 0} (Eq. 2) wherever the grid below resolves it, built so that the Morse analysis
// can count level-set components, χ and genus by construction instead of from the smooth
// critical-point equations, which have no isolated solutions on flat faces and creases
// (docs/morse-analysis.md, "The combinatorial surface").
//
// Construction: a sparse grid of cubes of side `cell` covering a band about the samples,
// closed so that every cube face the zero set crosses has both its cubes; the sign of the
// MLS function at each grid corner; each cube cut into the six tetrahedra of Kuhn's
// triangulation (consistent across cube faces) and the zero set of the piecewise-linear
// interpolant taken in each tetrahedron ("marching tetrahedra"). The result is a
// 2-manifold without boundary whatever the signs (no ambiguous cases, unlike marching
// cubes), so V − E + F is its Euler characteristic exactly.
//
// The sign used at a corner x: inside (negative) where g(x) < 0, taken only within half
// an h of the weighted-centroid plane, where g has the sign of the distance to the
// surface; farther out, the sign of that distance n(x)·(x − c(x)) itself (g changes sign
// again on the false sheet at about h, mls_evaluate.hpp). Where the normals in reach
// cancel (a hole narrower than the kernel) or no sample is in reach, the mean signed
// distance to the nearest samples' tangent planes.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mls_surface.hpp"

namespace mlslice {

struct CombinatorialOptions {
  double cell_factor = 0.75;      // grid cell side, relative to h
  std::size_t max_cubes = 40000000;  // the band may not grow past this (memory: ~100 bytes a cube)
  unsigned threads = 0;
};

enum class CombinatorialStatus {
  Ok,
  TooLarge,  // the band needed more than max_cubes cubes (a cell far smaller than the part)
};

struct CombinatorialSurface {
  CombinatorialStatus status = CombinatorialStatus::Ok;
  double cell = 0.0;                                  // grid cell side (mm)
  double h = 0.0;                                     // the MLS surface's h (mm)
  std::vector<Eigen::Vector3d> vertices;              // on grid edges, where the interpolant vanishes
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices (not consistently oriented)
  std::size_t cubes = 0;                              // cubes in the band
  std::size_t corners = 0;                            // MLS evaluations
};

CombinatorialSurface build_combinatorial_surface(const MlsSurface& surface, const CombinatorialOptions& options);

}  // namespace mlslice
