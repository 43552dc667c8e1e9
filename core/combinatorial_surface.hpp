#pragma once
// A combinatorial surface of the sampled part: a triangle mesh whose topology is that of
// the solid the oriented samples bound wherever the grid below resolves it, lying on the
// MLS zero set {g = 0} (Eq. 2) where that follows the part, built so that the Morse analysis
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
// The side of a grid corner x (CornerSide::WindingNumber, the default): inside where the
// samples' generalised winding number exceeds 1/2 (winding_number.hpp). It is decided by
// the whole sample, so past a knife edge, in walls and gaps thinner than the kernel and
// in holes narrower than it, where the MLS function's sign is lost, the corner still gets
// the part's side (measured: the mesh's genus and components on 19 of the 20 corpus
// parts, clean and at 0.2 % noise, against 11 clean and 9 noisy with the MLS rule;
// docs/morse-analysis.md). Walls and gaps thinner than about a cell are beyond it.
// The value at the corner, which places the vertices along the grid edges, is the MLS
// rule's where its sign is that side: the distance n(x)·(x − c(x)) to the weighted-
// centroid plane, with g's sign (Eq. 2) within half an h of that plane (g changes sign
// again on the false sheet at about h, mls_evaluate.hpp), or, where the normals in reach
// cancel or no sample is in reach, the mean signed distance to the nearest samples'
// tangent planes. Where the MLS rule's sign is not the side, ±0.01 h: the surface passes
// next to such a corner and otherwise keeps to the MLS zero set. CornerSide::Mls takes the
// MLS rule alone (the surface then follows {g = 0}, false sheets and lost fins included).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mls_surface.hpp"

namespace mlslice {

// Which rule gives a grid corner its side of the surface (see the comment above).
enum class CornerSide {
  WindingNumber,  // inside where the samples' winding number exceeds 1/2 (winding_number.hpp)
  Mls,            // the MLS rule alone: g's sign near the surface, the centroid plane's farther out
};

struct CombinatorialOptions {
  double cell_factor = 0.75;      // grid cell side, relative to h
  std::size_t max_cubes = 40000000;  // the band may not grow past this (memory: ~100 bytes a cube)
  unsigned threads = 0;
  CornerSide side = CornerSide::WindingNumber;
};

enum class CombinatorialStatus {
  Ok,
  TooLarge,  // the band needed more than max_cubes cubes (a cell far smaller than the part)
};

struct CombinatorialSurface {
  CombinatorialStatus status = CombinatorialStatus::Ok;
  CornerSide side = CornerSide::Mls;                  // the rule the corners' sides came from
  double cell = 0.0;                                  // grid cell side (mm)
  double h = 0.0;                                     // the MLS surface's h (mm)
  std::vector<Eigen::Vector3d> vertices;              // on grid edges, where the interpolant vanishes
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices (not consistently oriented)
  std::size_t cubes = 0;                              // cubes in the band
  std::size_t corners = 0;                            // MLS evaluations
};

CombinatorialSurface build_combinatorial_surface(const MlsSurface& surface, const CombinatorialOptions& options);

}  // namespace mlslice
