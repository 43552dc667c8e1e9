#pragma once
// Steps 6-8 of the Morse analysis: integral lines from the saddles form the Morse-Smale
// complex; pruning rules #1-#3 of the paper ("Generation of enhanced Reeb graph") turn it
// into the enhanced Reeb graph, whose arcs keep their polylines on the surface; ζ(z)
// counts the contours at any height.
#include <string>
#include <vector>

#include "core/critical_entities.hpp"
#include "core/integral_line.hpp"

namespace mlslice {

// An arc between two entities (ids), with its polyline from the upper end downward. For
// arcs re-linked by the pruning, the polyline starts where the original line crossed the
// height of the new upper node.
struct GraphArc {
  int upper = -1;
  int lower = -1;
  std::vector<Eigen::Vector3d> polyline;
};

struct MorseSmaleComplex {
  std::vector<GraphArc> arcs;  // saddle-extremum arcs, plus min-max arcs of saddle-free parts
  std::size_t lines_traced = 0;
  std::vector<std::string> failures;  // lines that reached no entity
};

struct ReebGraph {
  std::vector<GraphArc> arcs;
  std::size_t components = 0;
  std::vector<std::string> failures;  // node-degree rules of Table 2 that do not hold
};

MorseSmaleComplex build_morse_smale(const MlsSurface& surface, const HeightFunction& f,
                                    const std::vector<CriticalPoint>& entities, unsigned threads = 0);

// threads: workers of the lobe search at saddles (0: all cores).
ReebGraph build_reeb_graph(const MlsSurface& surface, const HeightFunction& f,
                           const std::vector<CriticalPoint>& entities, const MorseSmaleComplex& msc,
                           unsigned threads = 0);

// ζ(z): the number of contours at height z from the entities below it, with Table 2's
// signs (a minimum or bottom saddle adds one, a top saddle or maximum removes one; a
// degenerate entity its own Δ). The paper prints ζ = M + S_b - S_t - m, M and m swapped.
int contour_count(const std::vector<CriticalPoint>& entities, double z);

// The number of arcs of the graph that cross height z (the same count from the graph).
int arcs_crossing(const ReebGraph& graph, const std::vector<CriticalPoint>& entities, double z);

}  // namespace mlslice
