#pragma once
// The whole Morse analysis of the height function on an MLS surface: candidates and
// refinement, degenerate regions and noise clusters, integral lines, Morse-Smale complex,
// enhanced Reeb graph, with the consistency checks run on every analysis.
#include <string>
#include <utility>
#include <vector>

#include "core/reeb_graph.hpp"

namespace mlslice {

struct MorseOptions {
  HeightFunction f;
  CandidateOptions candidates;
  EntityOptions entities;
  unsigned threads = 0;
};

struct MorseAnalysis {
  CandidateReport candidates;
  EntityResult entities;
  MorseSmaleComplex morse_smale;
  ReebGraph reeb;
  int euler_characteristic = 0;  // Σ euler of the entities
  int components = 0;            // of the Reeb graph
  int genus = 0;                 // (2C - χ) / 2
  std::size_t sample_parts = 0;  // parts of the samples, neighbours within kSamplePartsRadius h
  // Failed checks: χ odd or genus negative, genus against the Reeb graph's cycle rank,
  // node degrees (Table 2), ζ(z) against the arcs crossing z, line ends, the components
// against the parts of the samples. Empty: all hold.
  std::vector<std::string> failures;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timing;  // seconds per stage
};

// Samples closer than this many h are one part: beyond 2 h two sheets' samples do not
// share a neighbourhood of the MLS kernel's main lobe, within it the surface may join them.
constexpr double kSamplePartsRadius = 2.0;

MorseAnalysis analyse_morse(const MlsSurface& surface, const MorseOptions& options);

}  // namespace mlslice
