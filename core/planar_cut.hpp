#pragma once
// Cutting a scan at a plane and closing it there: PrusaSlicer's --cut (keep what lies above
// the plane), for scans with no bottom (taken on a turntable or a table). The cross-section
// a little below the cut (kCutMargin h: the cap's plane), marched on the MLS surface of the
// whole scan, is filled with the samples of a flat face facing down (the cap), and the
// samples below the cap's plane are dropped. What is left is a closed surface whose lowest
// face is the cap: a degenerate minimum bounded by the contours there, which the
// open-boundary test, the Morse analysis and ζ(z) then see like any flat bottom; the layers
// start at the cut (docs/input.md, "Open bottoms: --cut").
#include <cstddef>
#include <optional>

#include "core/contour_march.hpp"
#include "core/height_function.hpp"
#include "core/mls_surface.hpp"
#include "core/open_boundary.hpp"
#include "core/point_cloud.hpp"

namespace mlslice {

enum class CutStatus {
  Ok,
  NotNeeded,         // --cut auto on a closed scan: nothing cut
  NoCrossSection,    // the plane meets no surface (it lies below or above the part)
  OpenCrossSection,  // a marched piece of the cross-section did not close
};

struct PlanarCut {
  CutStatus status = CutStatus::NoCrossSection;
  double z = 0.0;           // the cut's height f = z (mm): the print starts here
  double z_cap = 0.0;       // the cap's plane, kCutMargin h below
  PointCloud cloud;         // the samples at or above the cap's plane, then the cap's
  std::size_t dropped = 0;  // samples below the cap's plane
  std::size_t cap_samples = 0;
  std::size_t contours = 0;  // closed contours of the cross-section
  int open_pieces = 0;       // marched pieces that did not close
  double cap_area = 0.0;     // mm², the filled area of the cross-section
};

// The cap lies this many h below the cut. The MLS surface rounds the edge where the cap
// meets the side (it does at every sharp edge): measured on the standing torus cut open
// below (20k points, h 0.47 mm), with the cap at the cut the layers within 1.3 h above it
// were up to 0.42 mm (0.9 h) off the true surface, those above 1.5 h at most 0.02 mm as on
// the closed torus. The rounding stays below the print's first layer this way.
constexpr double kCutMargin = 2.0;
// For samples uniform by area, CGAL's 6-neighbour spacing a and the areal density ρ obey
// a ≈ 0.84 / √ρ (measured on the sampled standing torus: a = 0.235 mm at 12.7 samples/mm²),
// so a grid 1.19 a apart has their density; a scanner's square grid of pitch s measures
// a ≈ 0.975 s, so 1.03 a repeats it. 1.1 a lies within 17 % of either density.
constexpr double kCapGridFactor = 1.1;

// Cuts `surface`'s cloud (normals required) at the plane f = z and caps it kCutMargin h below.
// `spacing` (mm): the scan's average spacing (mean distance to 6 nearest neighbours, as
// CGAL measures it); the cap's samples lie on a square grid kCapGridFactor x that apart.
// On a status other than Ok, `cloud` is empty.
PlanarCut cut_and_cap(const MlsSurface& surface, const HeightFunction& f, double z, double spacing,
                      const MarchOptions& march = {});

// --cut auto: open-boundary samples lying above kAutoCutLowest of the part's height (from
// its lowest point) are elsewhere (a hole in a side, which no cut mends). With fewer than
// kOpenBoundaryMinSamples of them (the open-boundary test's own verdict for "closed"), the
// height is the highest of the others plus `support` (mm, the MLS kernel's cutoff: the cap's
// contour then lies where every sample within reach is a sample of the part, none of the
// boundary's) plus kCutMargin h.
constexpr double kAutoCutLowest = 0.5;
enum class AutoCutStatus {
  Ok,
  Elsewhere,    // kOpenBoundaryMinSamples or more boundary samples above the lower part
  NothingLeft,  // the cut would lie at or above the part's top
};
struct AutoCut {
  AutoCutStatus status = AutoCutStatus::Elsewhere;
  double z = 0.0;       // Ok, NothingLeft: the height found (mm)
  double bottom = 0.0;  // the part's lowest and highest f (mm)
  double top = 0.0;
};
AutoCut auto_cut_height(const PointCloud& cloud, const OpenBoundary& boundary, const HeightFunction& f, double support,
                        double h);

}  // namespace mlslice
