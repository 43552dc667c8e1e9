#include "toolpath/layer_regions.hpp"

#include <cmath>

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

LayerRegions layer_regions(const Layer& layer, double min_width, const Eigen::Vector2d& shift) {
  LayerRegions out;
  std::vector<Polygon> polys;
  for (const SliceContour& c : layer.contours) {
    if (c.outer != (c.area > 0)) out.even_odd = true;
    Polygon p;
    p.reserve(c.points.size());
    for (const auto& q : c.points) p.push_back(q + shift);
    polys.push_back(std::move(p));
  }
  const ExPolygons all = union_polygons(polys, out.even_odd ? FillRule::EvenOdd : FillRule::NonZero);
  const double min_area = min_width * min_width;
  for (const ExPolygon& e : all) {
    if (std::abs(area(e.outer)) < min_area) {
      ++out.slivers_dropped;
      continue;
    }
    ExPolygon kept{e.outer, {}};
    for (const Polygon& h : e.holes) {
      if (std::abs(area(h)) < min_area)
        ++out.slivers_dropped;
      else
        kept.holes.push_back(h);
    }
    out.regions.push_back(std::move(kept));
  }
  return out;
}

}  // namespace mlslice
