#pragma once
// The separate parts of a scan seen from the samples alone: samples closer than `radius`
// are in one part (union-find over the neighbour graph). An independent check of the
// Morse analysis's component count: a surface split in two where the samples are one
// piece (or two pieces the analysis merged) is a wrong topology every other check can miss.
#include <cstddef>

#include "core/mls_surface.hpp"

namespace mlslice {

// Parts of the cloud of `surface` with neighbours within `radius` (mm, at most the
// surface's cutoff, whose neighbour search it uses).
std::size_t count_sample_parts(const MlsSurface& surface, double radius);

}  // namespace mlslice
