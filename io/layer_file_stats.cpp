#include "io/layer_file_stats.hpp"

#include <algorithm>
#include <cmath>

#include "core/point_in_polygon.hpp"
#include "core/signed_area.hpp"

namespace mlslice {

LayerScanStats layer_scan_stats(const FileLayer& layer) {
  LayerScanStats s;
  const auto& h = layer.hatch_segments;
  s.hatches = h.size();
  std::vector<double> gaps;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d d = h[i][1] - h[i][0];
    s.scan_length += d.norm();
    if (i == 0) continue;
    s.jump_length += (h[i][0] - h[i - 1][1]).norm();
    const Eigen::Vector2d e = h[i - 1][1] - h[i - 1][0];
    if (d.norm() < 1e-9 || e.norm() < 1e-9) continue;
    const Eigen::Vector2d u = d.normalized();
    if (std::abs(u.x() * e.y() - u.y() * e.x()) > 1e-3 * e.norm()) continue;  // not parallel
    const double gap = std::abs(u.x() * (h[i - 1][0] - h[i][0]).y() - u.y() * (h[i - 1][0] - h[i][0]).x());
    if (gap > 1e-6) gaps.push_back(gap);
  }
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
    s.spacing = gaps[gaps.size() / 2];
  }
  // The innermost contour pass: outer loops that enclose no other outer loop, and holes
  // that no other hole encloses (holes grow inward pass by pass).
  std::vector<const FilePolyline*> outers, holes;
  for (const FilePolyline& p : layer.polylines)
    if (p.points.size() >= 3) (p.dir == 1 ? outers : holes).push_back(&p);
  for (const FilePolyline* o : outers) {
    bool encloses = false;
    for (const FilePolyline* q : outers) encloses |= q != o && point_in_polygon(o->points, q->points.front());
    if (!encloses) s.inner_area += std::abs(signed_area(o->points));
  }
  for (const FilePolyline* o : holes) {
    bool enclosed = false;
    for (const FilePolyline* q : holes) enclosed |= q != o && point_in_polygon(q->points, o->points.front());
    if (!enclosed) s.inner_area -= std::abs(signed_area(o->points));
  }
  if (s.inner_area > 0 && s.spacing > 0) s.fill_ratio = s.scan_length * s.spacing / s.inner_area;
  return s;
}

}  // namespace mlslice
