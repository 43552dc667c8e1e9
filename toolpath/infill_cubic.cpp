#include "toolpath/infill_cubic.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

namespace {

// Lines move along their normals by z cot(54.74°) = z / √2: the faces of a cube standing on
// a corner (its diagonal vertical) are at arccos(1/√3) = 54.74° to the bed.
const double kShiftPerHeight = std::sqrt(0.5);
// The three face families' horizontal normals are 120° apart (0°, 120° and 240° from the first
// set's normal, all moving the same way); the middle set's normal (60°) is the opposite of
// 240°, so that set moves the other way.
constexpr int kShiftSign[3] = {1, -1, 1};
constexpr double kSetAngleDeg[3] = {0.0, 60.0, 120.0};

}  // namespace

std::array<CubicLineSet, 3> cubic_line_sets(const InfillParams& p) {
  const double density = std::min(p.density, 1.0);
  std::array<CubicLineSet, 3> sets;
  for (int i = 0; i < 3; ++i) {
    sets[i].angle_deg = p.angle_deg + kSetAngleDeg[i];
    sets[i].spacing = 3.0 * p.spacing / density;  // each set lays a third of the material
    sets[i].offset = kShiftSign[i] * kShiftPerHeight * p.z;
  }
  return sets;
}

std::vector<Polyline> cubic_fill(const ExPolygons& area, const InfillParams& p) {
  if (area.empty() || !(p.density > 0) || !(p.spacing > 0)) return {};
  std::vector<Polyline> lines;
  for (const CubicLineSet& set : cubic_line_sets(p)) {
    auto set_lines = parallel_lines(area, set.spacing, set.angle_deg, set.offset);
    lines.insert(lines.end(), set_lines.begin(), set_lines.end());
  }
  // All three sets joined together, as PrusaSlicer joins them: the line ends of the three
  // sets alternate along the boundary, so a connector goes to the nearest end of any set, up
  // to two of rectilinear's spacings (spacing / density) long.
  return p.connect ? connect_lines(std::move(lines), area, 2.0 * p.spacing / std::min(p.density, 1.0),
                                   kConnectorSlack * p.spacing)
                   : lines;
}

}  // namespace mlslice
