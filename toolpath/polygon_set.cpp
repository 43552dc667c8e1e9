#include "toolpath/polygon_set.hpp"

#include "core/point_in_polygon.hpp"
#include "core/signed_area.hpp"

namespace mlslice {

double area(const Polygon& p) { return signed_area(p); }

double area(const ExPolygon& p) {
  double a = std::abs(area(p.outer));
  for (const Polygon& h : p.holes) a -= std::abs(area(h));
  return a;
}

double area(const ExPolygons& ps) {
  double a = 0.0;
  for (const ExPolygon& p : ps) a += area(p);
  return a;
}

double length(const Polyline& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

std::vector<Polygon> boundaries(const ExPolygons& ps) {
  std::vector<Polygon> out;
  for (const ExPolygon& p : ps) {
    out.push_back(p.outer);
    out.insert(out.end(), p.holes.begin(), p.holes.end());
  }
  return out;
}

bool contains(const ExPolygons& ps, const Eigen::Vector2d& q) {
  for (const ExPolygon& p : ps) {
    if (p.outer.size() < 3 || !point_in_polygon(p.outer, q)) continue;
    bool in_hole = false;
    for (const Polygon& h : p.holes) in_hole |= h.size() >= 3 && point_in_polygon(h, q);
    if (!in_hole) return true;
  }
  return false;
}

}  // namespace mlslice
