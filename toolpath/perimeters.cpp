#include "toolpath/perimeters.hpp"

#include <cmath>

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

Perimeters make_perimeters(const ExPolygons& region, int count, double width, double spacing) {
  Perimeters out;
  ExPolygons current = region;  // the area still to fill
  for (int i = 0; i < count && !current.empty(); ++i) {
    // The external loop's edge on the contour; each next loop one bead spacing further in.
    const ExPolygons centre = offset(current, i == 0 ? -0.5 * width : -0.5 * spacing, JoinType::Miter);
    if (i == 0) {
      // What the first centre line cannot reach: the region minus the centre line's area
      // grown back by half a width. Reported when it is more than a sliver.
      const ExPolygons reached = offset(centre, 0.5 * width, JoinType::Round);
      const ExPolygons lost = opening(difference(region, reached), 0.25 * width);
      for (const ExPolygon& e : lost) {
        out.thin_area += area(e);
        Eigen::Vector2d c = Eigen::Vector2d::Zero();
        for (const auto& p : e.outer) c += p;
        out.thin_at.push_back(c / static_cast<double>(e.outer.size()));
      }
    }
    for (const ExPolygon& e : centre) {
      out.loops.push_back({e.outer, i, false});
      for (const Polygon& h : e.holes) out.loops.push_back({h, i, true});
    }
    current = offset(centre, -0.5 * spacing, JoinType::Miter);
  }
  out.inner = current;
  return out;
}

double bead_spacing(double width, double height) { return width - height * (1.0 - 3.14159265358979323846 / 4.0); }

}  // namespace mlslice
