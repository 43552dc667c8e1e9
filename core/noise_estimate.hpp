#pragma once
// Scanner noise, estimated from the samples themselves: the spread of each sample's
// distance to the plane fitted to its neighbours on the same sheet.
//
// For a probe sample q with normal v_q: the samples within h of q across v_q (and within
// 2 h along it) whose normals are within 30° of v_q (the same face of a thin wall or of a
// sharp edge; the other side's opposite normals and the neighbouring face across a crease
// are left out), the plane through their centroid normal to their mean normal (q itself
// left out of the centroid), and q's signed distance e to it. Noise σ moves e by about
// σ √(1 + 1/k) for k neighbours in the fit; the estimate is the median absolute deviation
// of e about its median, scaled to a Gaussian's σ (× 1.4826) and divided by that factor.
// The median keeps the few probes next to a crease, a facet's edge or a thin feature from
// raising it. Measured on the standing torus (20k samples, h = 0.47 and 0.71 mm): σ = 0.05,
// 0.1, 0.2 mm read within 6 %, 0.4 mm as 0.35-0.39.
//
// (The spread of the samples about the MLS surface, core/surface_fit.hpp, takes the MLS
// surface's rounding of every sharp edge and its loss of thin sheets for noise: measured
// 0.04-0.14 mm on clean CAD parts of the corpus, 0.83 mm on the clean heat sink; this
// reads 0 to 0.009 mm on all of them, and 0.30-0.31 mm for their 0.3 mm noise.)
#include "core/mls_surface.hpp"

namespace mlslice {

struct NoiseEstimate {
  double sigma = 0.0;       // robust standard deviation of the offsets e, mm
  double mean = 0.0;        // their mean, mm (positive where the part is convex: curvature, not noise)
  std::size_t samples = 0;  // probes with enough same-sheet neighbours for a plane
};

// Uses up to `probes` samples, evenly spread over the cloud's order, and the surface's
// spatial index and h (the neighbourhood radius).
constexpr std::size_t kNoiseProbes = 2000;  // enough for sigma within a few %, cheap at any size
NoiseEstimate estimate_noise(const MlsSurface& surface, std::size_t probes = kNoiseProbes, unsigned threads = 0);

}  // namespace mlslice
