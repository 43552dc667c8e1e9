#pragma once
// The option shared by the commands that run the Morse analysis (analyze, slice):
// --topology paper|surface, which topology route the analysis takes first
// (core/morse_analysis.hpp, TopologyRoute; docs/morse-analysis.md).
#include <boost/program_options.hpp>
#include <string>

#include "core/morse_analysis.hpp"

namespace mlslice {

struct AnalysisOptions {
  std::string topology = "paper";  // paper | surface
};

boost::program_options::options_description analysis_options_description(AnalysisOptions& o);

// The route `o.topology` names; InputError (exact text in tests/apps) for any other value.
TopologyRoute topology_route(const AnalysisOptions& o);

}  // namespace mlslice
