#include "core/planar_cut.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/signed_area.hpp"

namespace mlslice {

namespace {

// The points of a square grid `spacing` apart (cell centres of the polygons' box) that lie
// inside the polygons by the even-odd rule, row by row: a row's crossings with the edges,
// sorted, bound the runs inside.
std::vector<Eigen::Vector2d> grid_inside(const std::vector<std::vector<Eigen::Vector2d>>& polys, double spacing) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = Eigen::Vector2d::Constant(-INFINITY);
  for (const auto& p : polys)
    for (const Eigen::Vector2d& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  std::vector<Eigen::Vector2d> out;
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) return out;
  const long rows = static_cast<long>(std::ceil((hi.y() - lo.y()) / spacing));
  const long cols = static_cast<long>(std::ceil((hi.x() - lo.x()) / spacing));
  std::vector<double> xs;
  for (long r = 0; r < rows; ++r) {
    const double y = lo.y() + (static_cast<double>(r) + 0.5) * spacing;
    xs.clear();
    for (const auto& p : polys)
      for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y() > y) != (p[j].y() > y))
          xs.push_back(p[i].x() + (y - p[i].y()) * (p[j].x() - p[i].x()) / (p[j].y() - p[i].y()));
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const long first = std::max(0L, static_cast<long>(std::ceil((xs[k] - lo.x()) / spacing - 0.5)));
      for (long c = first; c < cols; ++c) {
        const double x = lo.x() + (static_cast<double>(c) + 0.5) * spacing;
        if (x >= xs[k + 1]) break;
        out.emplace_back(x, y);
      }
    }
  }
  return out;
}

}  // namespace

PlanarCut cut_and_cap(const MlsSurface& surface, const HeightFunction& f, double z, double spacing,
                      const MarchOptions& march) {
  PlanarCut cut;
  cut.z = z;
  cut.z_cap = z - kCutMargin * surface.h();
  const double zc = cut.z_cap;
  const PointCloud& cloud = surface.cloud();
  // 1. The cross-section at the cap's plane, marched on the surface of the whole scan.
  std::vector<Eigen::Vector3d> seeds;
  for (const std::uint32_t i : seed_samples_near_plane(cloud, f, zc, surface.h()))
    seeds.push_back(f.onto(cloud.points[i], zc));
  const std::vector<Contour> contours = march_from_seeds(surface, SlicePlane{f, zc}, seeds, march, cut.open_pieces);
  cut.contours = contours.size();
  if (cut.open_pieces > 0) {
    cut.status = CutStatus::OpenCrossSection;
    return cut;
  }
  if (contours.empty()) return cut;
  // 2. The samples at or above the cap's plane.
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!(f(cloud.points[i]) >= zc)) {
      ++cut.dropped;
      continue;
    }
    cut.cloud.points.push_back(cloud.points[i]);
    cut.cloud.normals.push_back(cloud.normals[i]);
  }
  // 3. The cap: the cross-section filled with samples, normal -d (outward: down). The
  // marched contours run counter-clockwise around outer boundaries and clockwise around
  // holes (core/contour_march.hpp), so their signed areas sum to the filled area.
  Eigen::Vector3d u, v;
  f.frame(u, v);
  std::vector<std::vector<Eigen::Vector2d>> polys;
  for (const Contour& c : contours) {
    polys.emplace_back();
    for (const Eigen::Vector3d& p : c.points) polys.back().emplace_back(p.dot(u), p.dot(v));
    cut.cap_area += signed_area(polys.back());
  }
  for (const Eigen::Vector2d& q : grid_inside(polys, kCapGridFactor * spacing)) {
    cut.cloud.points.push_back(q.x() * u + q.y() * v + zc * f.d);
    cut.cloud.normals.push_back(-f.d);
  }
  cut.cap_samples = cut.cloud.size() - (cloud.size() - cut.dropped);
  cut.status = CutStatus::Ok;
  return cut;
}

AutoCut auto_cut_height(const PointCloud& cloud, const OpenBoundary& boundary, const HeightFunction& f, double support,
                        double h) {
  AutoCut cut;
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector3d& p : cloud.points) lo = std::min(lo, f(p)), hi = std::max(hi, f(p));
  cut.bottom = lo;
  cut.top = hi;
  const double lowest_part = lo + kAutoCutLowest * (hi - lo);
  std::size_t elsewhere = 0;
  double highest = -INFINITY;
  for (const std::uint32_t i : boundary.samples) {
    const double z = f(cloud.points[i]);
    if (z > lowest_part)
      ++elsewhere;
    else
      highest = std::max(highest, z);
  }
  if (elsewhere >= kOpenBoundaryMinSamples || !std::isfinite(highest)) return cut;
  cut.z = highest + support + kCutMargin * h;
  cut.status = cut.z < hi ? AutoCutStatus::Ok : AutoCutStatus::NothingLeft;
  return cut;
}

}  // namespace mlslice
