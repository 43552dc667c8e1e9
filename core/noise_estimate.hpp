#pragma once
// Scanner noise seen from the MLS surface: the spread of the samples' signed distances to
// the surface along its normal. The mean of those distances is the MLS shrinkage (a bias,
// about H h²/2), so the standard deviation about the mean is the noise estimate.
#include "core/mls_surface.hpp"

namespace mlslice {

struct NoiseEstimate {
  double sigma = 0.0;       // standard deviation of the signed offsets, mm
  double mean = 0.0;        // their mean (the shrinkage), mm
  std::size_t samples = 0;  // projections that converged
};

// Projects up to `probes` samples (evenly spread over the cloud's order).
constexpr std::size_t kNoiseProbes = 2000;  // enough for sigma within a few %, cheap at any size
NoiseEstimate estimate_noise(const MlsSurface& surface, std::size_t probes = kNoiseProbes, unsigned threads = 0);

}  // namespace mlslice
