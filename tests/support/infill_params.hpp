#pragma once
// The sparse-infill parameters the infill tests start from: a pattern at a density and a
// layer height z (mm), 0.45 mm beads, lines not joined.
#include "toolpath/infill.hpp"

namespace mlslice::test {

inline InfillParams sparse_infill(FillPattern pattern, double density, double z) {
  InfillParams p;
  p.pattern = pattern;
  p.density = density;
  p.spacing = 0.45;
  p.z = z;
  p.connect = false;
  return p;
}

}  // namespace mlslice::test
