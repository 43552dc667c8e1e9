#include "core/sample_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/spread_indices.hpp"
#include "core/uniform_grid_index.hpp"

namespace mlslice {

std::vector<std::uint32_t> slab_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h) {
  std::vector<std::uint32_t> slab;
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    if (std::abs(f(cloud.points[i]) - zs) < kCoverSlab * h) slab.push_back(i);
  return slab;
}

std::size_t uncovered_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                              const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  return uncovered_samples(cloud, slab_samples(cloud, f, zs, h), f, zs, h, contours, where);
}

std::size_t unsupported_contours(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                                 const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  return unsupported_contours(cloud, slab_samples(cloud, f, zs, h), f, zs, h, contours, where);
}

std::vector<std::uint32_t> uncovered_sample_indices(const PointCloud& cloud, const std::vector<std::uint32_t>& slab,
                                                    const HeightFunction& f, double zs, double h,
                                                    const std::vector<Contour>& contours) {
  std::vector<Eigen::Vector3d> along;  // contour points at most kCoverStep h apart
  for (const Contour& c : contours) densify_contour(c, kCoverStep * h, along);
  std::unique_ptr<UniformGridIndex> index;
  if (!along.empty()) index = std::make_unique<UniformGridIndex>(along, kCoverRadius * h);
  std::vector<std::uint32_t> out;
  for (const std::uint32_t i : slab) {
    if (!cloud.normals.empty() && std::abs(cloud.normals[i].dot(f.d)) >= kFaceParallel) continue;
    if (index && has_point_within(*index, f.onto(cloud.points[i], zs), kCoverRadius * h)) continue;
    out.push_back(i);
  }
  return out;
}

std::size_t uncovered_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                              double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  const std::vector<std::uint32_t> out = uncovered_sample_indices(cloud, slab, f, zs, h, contours);
  if (!out.empty()) where = cloud.points[out.front()];
  return out.size();
}

std::size_t unsupported_contours(const PointCloud& cloud, const std::vector<std::uint32_t>& slab,
                                 const HeightFunction& f, double zs, double h, const std::vector<Contour>& contours,
                                 Eigen::Vector3d& where) {
  std::vector<Eigen::Vector3d> beside;  // the slab's samples, whatever their faces, on the plane
  beside.reserve(slab.size());
  for (const std::uint32_t i : slab) beside.push_back(f.onto(cloud.points[i], zs));
  std::unique_ptr<UniformGridIndex> index;
  if (!beside.empty()) index = std::make_unique<UniformGridIndex>(beside, kCoverRadius * h);
  std::size_t count = 0;
  for (const Contour& c : contours) {
    if (c.points.empty()) continue;
    const std::vector<std::size_t> probes = spread_indices(c.points.size(), kBesideProbes);
    std::size_t supported = 0;
    for (const std::size_t k : probes) supported += index && has_point_within(*index, c.points[k], kCoverRadius * h);
    if (static_cast<double>(supported) >= kBesideFraction * static_cast<double>(probes.size())) continue;
    if (count++ == 0) where = c.points.front();
  }
  return count;
}

}  // namespace mlslice
