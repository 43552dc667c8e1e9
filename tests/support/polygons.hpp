#pragma once
// Small polygons for the toolpath/ tests.
#include <algorithm>

#include "toolpath/polygon_set.hpp"

namespace mlslice::test {

// Counter-clockwise, lower-left corner (x, y), side a.
inline Polygon square(double x, double y, double a) { return {{x, y}, {x + a, y}, {x + a, y + a}, {x, y + a}}; }

// Counter-clockwise, lower-left corner (x, y), w wide (along x) and d deep (along y).
inline Polygon rectangle(double x, double y, double w, double d) {
  return {{x, y}, {x + w, y}, {x + w, y + d}, {x, y + d}};
}

inline Polygon reversed(Polygon p) {
  std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace mlslice::test
