#pragma once
// Scan statistics of a layer read from a CLI file: hatch count, scan and jump lengths, the
// hatch spacing seen in the file, and the sanity check scan length x spacing / area.
#include "io/read_layers.hpp"

namespace mlslice {

struct LayerScanStats {
  std::size_t hatches = 0;
  double scan_length = 0.0;  // mm of hatch vectors
  double jump_length = 0.0;  // mm between the end of one vector and the start of the next
  double spacing = 0.0;      // median distance between consecutive parallel vectors' lines
  double inner_area = 0.0;   // mm²: inside the innermost contour pass
  double fill_ratio = 0.0;   // scan_length x spacing / inner_area (≈ 1 for a full hatch)
};

LayerScanStats layer_scan_stats(const FileLayer& layer);

}  // namespace mlslice
