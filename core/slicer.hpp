#pragma once
// Topologically guaranteed slicing (paper, "Topologically enhanced slicing algorithm"):
// seeds where the enhanced Reeb graph's arcs cross each plane, contours marched along
// plane ∩ surface, and the count checked against ζ(z) on every layer.
#include <Eigen/Core>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/morse_analysis.hpp"

namespace mlslice {

// Plane heights z_origin + (k + 1/2) H for every k whose plane lies inside [zmin, zmax].
std::vector<double> layer_heights(double zmin, double zmax, double layer_height, double z_origin);

struct SliceContour {
  std::vector<Eigen::Vector2d> points;  // closed (first point not repeated), in the plane's (u, v) frame
  double area = 0.0;                    // signed: > 0 counter-clockwise seen from +d
  bool outer = true;                    // from the nesting depth (even: outer, odd: hole)
  int parent = -1;                      // index of the innermost contour containing it
};

// Ok: the marched count equals ζ(z) (after the combinatorial surface's recovery, too,
// where every sample near the plane agrees with the contours: core/slicer.cpp,
// settle_recovered); Recovered: it does after a recovery step; Mismatch:
// it does not; Unverified: the counts agree but the Morse analysis failed its checks, so
// ζ(z) certifies nothing (measured on the corpus: 4 layers of the 16-part file matched a
// wrong ζ and would have been certified ok, docs/real-parts.md).
// NearEvent: the combinatorial surface's count changes within kEventBand h of the plane
// (a hole closing, a part starting, a flat face), and the marched count is one of the
// counts there (core/slicer.cpp, note_near_event): there the
// count is the MLS surface's, and the scanned part's event may lie on the other side of
// the plane, closer than the sampling resolves (measured on the corpus: the stairs'
// duct closing, the perforated plate's hole rims next to its faces); a layer whose count
// agrees is Ok again where every sample near the plane agrees with its contours
// (core/sample_coverage.hpp, samples_agree; core/slicer.cpp, settle_near_event); with
// critical points for ζ, when a layer whose count agrees lies within kEventWanders
// wanders of the noise of a minimum or maximum (core/slicer.cpp, note_near_extremum);
// also when a layer whose count agrees has a contour with no sample beside it at its
// height (core/sample_coverage.hpp, unsupported_contours: the MLS surface reaches past a
// face).
// Uncovered: samples near the plane lie far from every contour, or deep inside them
// (core/sample_coverage.hpp, uncovered_samples and buried_samples): the MLS surface lost
// the feature they sample or closed a hole, whatever the count.
enum class LayerStatus { Ok, Recovered, Mismatch, Unverified, NearEvent, Uncovered };

// Half the height band about a plane in which a change of the contour count makes the
// layer NearEvent, relative to h.
constexpr double kEventBand = 0.25;
// With critical points for ζ, the band about an extremum's height, in wanders of the MLS
// zero set through the noise (σ / √k for k samples within h: core/morse_analysis.hpp):
// three of them, as for three standard deviations; only above kMinEventWander (h), the
// noise estimate's own floor on clean curved samples being 0.0009 h (the sampled sphere)
// and a scan with 0.2 % noise 0.03 h (the corpus).
constexpr double kEventWanders = 3.0;
constexpr double kMinEventWander = 0.01;
std::string to_string(LayerStatus status);

struct Layer {
  double z = 0.0;         // the requested height
  double z_sliced = 0.0;  // the height sliced (put through saddles, or moved off a critical height: slicer.cpp)
  int saddles = 0;        // non-degenerate saddles on the plane, marched through (paper Figure 5)
  int zeta = 0;           // ζ(z_sliced) from the Reeb graph or the combinatorial surface; for a layer the
                          // flat-face rung recovered, the count h past the face (its warning says so)
  LayerStatus status = LayerStatus::Ok;
  std::vector<SliceContour> contours;
  std::size_t vertices = 0;
  int open_pieces = 0;      // marched pieces that did not close
  double bias_shift = 0.0;  // the largest in-plane move of the MLS-bias correction (mm)
  std::vector<std::string> warnings;
};

struct SliceOptions {
  // chord_tol: --chord-tol (default 0.005 mm); open pieces joined at kJoinGapFactor h.
  MarchOptions march = [] {
    MarchOptions m;
    m.join_gap_factor = kJoinGapFactor;
    return m;
  }();
  bool bias_correction = true;  // core/bias_correction.hpp; --no-bias-correction
  unsigned threads = 0;
  // Called after each layer with (layers done, total), from any thread, one call at a time.
  std::function<void(std::size_t, std::size_t)> progress;
};

Layer slice_layer(const MlsSurface& surface, const MorseAnalysis& analysis, const HeightFunction& f, double z,
                  const SliceOptions& options);

// Slices every height; layers are independent and sliced in parallel, with the same
// result for any thread count.
std::vector<Layer> slice_layers(const MlsSurface& surface, const MorseAnalysis& analysis, const HeightFunction& f,
                                const std::vector<double>& heights, const SliceOptions& options);

}  // namespace mlslice
