#pragma once
// The separate parts of a scan seen from the samples alone: samples closer than `radius`
// are in one part (union-find over the neighbour graph). An independent check of the
// Morse analysis's component count: a surface split in two where the samples are one
// piece (or two pieces the analysis merged) is a wrong topology every other check can miss.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mls_surface.hpp"

namespace mlslice {

// Parts of the cloud of `surface` with neighbours within `radius` (mm, at most the
// surface's cutoff, whose neighbour search it uses).
std::size_t count_sample_parts(const MlsSurface& surface, double radius);

// The part of every sample (0, 1, ... numbered in the order of each part's first sample),
// by the same rule.
std::vector<std::uint32_t> label_sample_parts(const MlsSurface& surface, double radius);

// The same, and in `support` every sample's number of other samples within the surface's
// cutoff (the one neighbour query per sample gives both).
std::vector<std::uint32_t> label_sample_parts(const MlsSurface& surface, double radius,
                                              std::vector<std::uint32_t>& support);

// The part of the sample nearest to `x` among those within the surface's cutoff, or -1 if
// none is.
int nearest_sample_part(const MlsSurface& surface, const std::vector<std::uint32_t>& labels,
                        const Eigen::Vector3d& x);

}  // namespace mlslice
