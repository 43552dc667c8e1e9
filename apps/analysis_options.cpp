#include "apps/analysis_options.hpp"

#include "core/input_error.hpp"

namespace mlslice {

namespace po = boost::program_options;

po::options_description analysis_options_description(AnalysisOptions& o) {
  po::options_description d("Analysis options");
  d.add_options()("topology", po::value(&o.topology)->default_value("paper"),
                  "paper: the critical points first, the combinatorial surface where their checks fail; "
                  "surface: the combinatorial surface first, when it is closed and its checks hold, and no "
                  "critical points then (faster; no flat-face boundaries for the layers next to flat faces)");
  return d;
}

TopologyRoute topology_route(const AnalysisOptions& o) {
  if (o.topology == "paper") return TopologyRoute::CriticalPointsFirst;
  if (o.topology == "surface") return TopologyRoute::CombinatorialFirst;
  throw InputError("--topology: expected paper or surface, got '" + o.topology + "'");
}

}  // namespace mlslice
