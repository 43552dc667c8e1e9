#pragma once
// How well the MLS surface at a given h fits its samples: the spread of the samples'
// signed distances to the surface along its normal (projections of evenly spread probes).
// The mean of those distances is the MLS shrinkage (about H h²/2), so the standard
// deviation about the mean is the spread.
//
// It is not a noise estimate (core/noise_estimate.hpp is): besides noise it grows where
// the surface rounds a sharp edge or loses a thin feature (measured at h = 2 spacings:
// 0.04-0.14 mm on clean CAD parts of the corpus at 0.33-0.72 mm spacing, 0.83 mm on the
// clean heat sink, 0.3 mm noise read as about 0.3). The command line's automatic h uses
// it for that reason: where the surface at 2 spacings fits the samples badly, for noise or
// for sharp features, 3 spacings measured better (docs/mls-surface.md, "Choosing h").
#include <cstddef>

#include "core/mls_surface.hpp"

namespace mlslice {

struct SurfaceFit {
  double spread = 0.0;      // standard deviation of the signed offsets, mm
  double mean = 0.0;        // their mean (the shrinkage), mm
  std::size_t samples = 0;  // projections that converged
};

constexpr std::size_t kFitProbes = 2000;  // enough for the spread within a few %, cheap at any size
SurfaceFit measure_surface_fit(const MlsSurface& surface, std::size_t probes = kFitProbes, unsigned threads = 0);

}  // namespace mlslice
