#pragma once
// The generalised winding number of an oriented point sample: which side of the sampled
// surface a point lies on, decided by the whole sample rather than by the samples within
// one kernel radius. It answers where the MLS function's sign is unreliable: past a knife
// edge, where the tangent planes of both faces call the air between them inside, and in
// walls or gaps thinner than the kernel, where the two faces' normals cancel
// (docs/morse-analysis.md, "The combinatorial surface", step 2).
//
// For samples p_i with unit outward normals n_i, each standing for a patch of area a_i,
//     w(x) = Σ_i a_i (p_i − x) · n_i / (4π |p_i − x|³),
// the solid angle the oriented patches subtend at x over 4π: about 1 inside a closed
// sampled surface, 0 outside, whatever the part's thickness, as long as x is farther from
// the surface than about the sample spacing (nearer, the sum over discrete patches is no
// longer a surface integral). Evaluated by a tree over the samples (median splits, so
// its depth is log2(n / 8) and a query's stack stays under 64 entries): a node farther than
// kFarFieldRatio times its radius contributes as the Taylor expansion of its terms about
// its area-weighted centre to second order (the method of Barill et al., "Fast winding
// numbers for soups and clouds", 2018), unmollified (within 0.02 of the mollified plain
// sum on the tests' torus), so a query costs O(log n). The second-order term
// matters for thin walls: a node holding both faces has opposite dipoles that cancel, and
// only the term in their separation gives the wall its inside.
//
// Inputs: positions (mm), unit outward normals, per-sample areas (mm², sample_areas).
// Output of `at`: w(x), dimensionless.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/spatial_index.hpp"

namespace mlslice {

// The area each sample stands for (mm²): π r² over the samples within r whose normals
// agree with its own (n_i · n_j > 1/2), so that across a wall thinner than r the far
// face's samples do not halve the near face's areas. `index` holds cloud.points; the
// cloud must have one unit normal per point.
std::vector<double> sample_areas(const PointCloud& cloud, const SpatialIndex& index, double r, unsigned threads = 0);

// Near the samples each term is mollified, (p_i − x)·n_i / (|p_i − x|² + ε_i²)^{3/2} with
// ε_i² = kWindingMollifier a_i (about the sample spacing): a flat face then still gives
// w = (1 − d/√(d² + ε²)) / 2 at a distance d in front of it, of the right sign however
// near, while the sum over discrete samples no longer swings between them; a slab of
// thickness t still reads inside at its mid-plane when t > 1.15 ε. Chosen on the 20
// corpus parts, clean and at 0.2 % noise, by the combinatorial surface's genus and
// components against the meshes' (docs/morse-analysis.md, step 2: 0.6 and 0.85 each got
// one part wrong where 0.7 got none, and no mollifier four).
constexpr double kWindingMollifier = 0.7;

class WindingNumber {
 public:
  // Copies what it needs (positions, a_i n_i, areas in tree order). Requires one unit
  // normal and one area per point.
  WindingNumber(const PointCloud& cloud, const std::vector<double>& areas, double mollifier = kWindingMollifier);
  double at(const Eigen::Vector3d& x) const;  // thread-safe

 private:
  struct Node {
    Eigen::Vector3d centre{0, 0, 0};                   // area-weighted mean position
    Eigen::Vector3d dipole{0, 0, 0};                   // Σ a_i n_i
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();  // Σ a_i (p_i − centre) n_iᵀ, the second-order term
    double radius = 0.0;                               // farthest sample from centre
    std::uint32_t begin = 0, end = 0;                  // samples [begin, end) in tree order
    std::uint32_t left = 0, right = 0;                 // children (0: a leaf)
  };
  std::vector<Eigen::Vector3d> points_;    // tree order
  std::vector<Eigen::Vector3d> weighted_;  // a_i n_i, tree order
  std::vector<double> areas_;
  double mollifier_ = 0.0;
  std::vector<Node> nodes_;
};

}  // namespace mlslice
