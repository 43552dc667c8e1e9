#pragma once
// An SVG preview of chosen FDM layers: one panel a layer, paths coloured by type
// (PrusaSlicer's colours), travels as thin grey lines.
#include <string>
#include <vector>

#include "core/print_path.hpp"

namespace mlslice {

// `which`: 1-based layer numbers. Written to a temporary name, renamed when complete.
void write_toolpath_svg(const std::string& path, const std::vector<PrintLayer>& layers,
                        const std::vector<std::size_t>& which);

}  // namespace mlslice
