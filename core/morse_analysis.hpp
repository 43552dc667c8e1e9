#pragma once
// The whole Morse analysis of the height function on an MLS surface: candidates and
// refinement, degenerate regions and noise clusters, integral lines, Morse-Smale complex,
// enhanced Reeb graph, with the consistency checks run on every analysis; and the
// combinatorial surface of the same function (core/combinatorial_topology.hpp), whose
// topology and level sets stand in where the critical points fail their checks (flat
// faces, creases, facets: docs/morse-analysis.md).
#include <string>
#include <utility>
#include <vector>

#include "core/combinatorial_topology.hpp"
#include "core/reeb_graph.hpp"

namespace mlslice {

// Which topology is tried first (docs/morse-analysis.md, "Which one the analysis uses").
enum class TopologyRoute {
  // The paper's: the critical points, their Morse-Smale complex and Reeb graph; the
  // combinatorial surface where their checks fail.
  CriticalPointsFirst,
  // The combinatorial surface when it is closed and its own checks hold (χ of each
  // component, area away from the samples, pocket area); then the critical points are
  // not computed (MorseAnalysis::entities and reeb stay empty). Otherwise as above.
  CombinatorialFirst,
};

struct MorseOptions {
  HeightFunction f;
  CandidateOptions candidates;
  EntityOptions entities;
  CombinatorialOptions combinatorial;
  TopologyRoute route = TopologyRoute::CriticalPointsFirst;
  unsigned threads = 0;
};

// Where a layer's ζ(z) comes from. The critical points when every one of the paper's
// checks holds on them: then their heights are Newton-exact and ζ is right up to a plane
// through a saddle (paper Figure 5), as the analytic tests measure. Otherwise (or where a
// winding-number combinatorial surface that holds its checks disagrees with them) the
// combinatorial surface, whose count is right by construction away from critical heights
// (within about a grid cell of one it may be off by the event: docs/morse-analysis.md).
enum class ZetaSource { CriticalPoints, CombinatorialSurface };

struct MorseAnalysis {
  CandidateReport candidates;
  EntityResult entities;
  MorseSmaleComplex morse_smale;
  ReebGraph reeb;
  int euler_characteristic = 0;  // Σ euler of the entities
  int components = 0;            // of the Reeb graph
  int genus = 0;                 // (2C - χ) / 2
  std::size_t sample_parts = 0;  // parts of the samples, neighbours within kSamplePartsRadius h
  double noise_sigma = 0.0;       // the samples' spread about the surface (core/noise_estimate.hpp), mm
  double samples_within_h = 0.0;  // mean samples within h of a sample
  double noise_wander = 0.0;      // σ / (h √samples_within_h): kMaxNoiseWander
  // Failed checks: χ odd or genus negative, genus against the Reeb graph's cycle rank,
  // node degrees (Table 2), ζ(z) against the arcs crossing z, line ends, the components
// against the parts of the samples. Empty: all hold.
  std::vector<std::string> failures;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timing;  // seconds per stage
  // The combinatorial surface: genus, components and ζ(z) by construction.
  std::shared_ptr<const CombinatorialAnalysis> combinatorial;
  // Its area (mm²) that is no part of the MLS surface (core/zero_set_orientation.hpp,
  // pocket_area), and a point of it.
  double pocket_area = 0.0;
  Eigen::Vector3d pocket_at = Eigen::Vector3d::Zero();
  ZetaSource zeta_source = ZetaSource::CriticalPoints;
  // False where TopologyRoute::CombinatorialFirst settled the topology without them.
  bool critical_points_computed = true;
  HeightFunction f;  // the height the analysis was made for (MorseOptions::f)
};

// Samples closer than this many h are one part: beyond 2 h two sheets' samples do not
// share a neighbourhood of the MLS kernel's main lobe, within it the surface may join them.
constexpr double kSamplePartsRadius = 2.0;

// The largest wander σ / (h √k) of the MLS zero set (σ the samples' noise, k the samples
// within h) at which the analysis trusts its topology. Measured (the accuracy test's
// fixtures, whose topology holds: sphere, tori, double torus at 20k points, trefoil at
// 90k, noise 0-1 % of the size): 0.05 h at most; the noisy torus of the CLI test at
// h = 0.8 mm (5000 points, σ 0.4 mm, 4.8 samples within h) 0.19 h, and its combinatorial
// surface has genus 27 (true: 1). The threshold sits between, a factor 2 from each.
constexpr double kMaxNoiseWander = 0.1;
// The most area (in h²) the combinatorial surface may have farther than kFarRadius h from
// every sample (SurfaceTopology::far_area). Measured at 100k points: at most 0.66 h² on
// the parts it gets right (the eight corpus parts clean and five at 0.2 % noise, Debian's
// example002, 006, 018 and candleStand); 7.0 h² on the heat sink, whose surface runs past
// its blade's edge to the samples' box (genus 36 for 0 without this check), and 50 h² on
// Debian's LetterBlock (genus 4 for 0 with every other check holding).
constexpr double kMaxFarArea = 2.0;
// The most pocket area (in h²) the combinatorial surface may have: pockets of g inside
// walls thinner than the kernel, energy maxima along n, whose tubes the surface's genus
// counts as handles. Measured at 100k points, clean: at most 15.3 h² on the parts whose
// genus is the mesh's (candleStand 15.3, example002 9.9, text 7.6, boss_plate 6.8, the
// others below 3); 31.6 h² on Debian's example001 (genus 10 for 5), 81 h² on sign (6 for
// 0) and 86 h² on example016 (12 for 16), the first two with every other check holding.
// The threshold sits between, a factor 1.5 from each side.
constexpr double kMaxPocketArea = 20.0;
constexpr std::size_t kNoiseDensityProbes = 200;

MorseAnalysis analyse_morse(const MlsSurface& surface, const MorseOptions& options);

// The heights (mm, along analysis.f) between which the surface lies: its lowest and
// highest critical entities, or without them (TopologyRoute::CombinatorialFirst) the
// lowest and highest vertex of the combinatorial surface's components that count. Those
// vertices lie on grid edges, so this range is within a grid cell (0.75 h) inside the
// surface's at a rounded end (measured on the bundled double torus: 0.013 mm). `valid` is
// false when the analysis has neither.
struct HeightRange {
  bool valid = false;
  double low = 0.0, high = 0.0;
};
HeightRange surface_height_range(const MorseAnalysis& analysis);

// The step of analyse_morse that reconciles the critical points' result (genus,
// components, failures already in `a`) with the combinatorial surface's and the samples'
// parts (a.sample_parts), and chooses a.zeta_source (docs/morse-analysis.md, "Which one
// the analysis uses"). Public so that tests can give it results made by hand.
void settle_topology(MorseAnalysis& a);

}  // namespace mlslice
