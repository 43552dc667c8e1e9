#include "core/stray_samples.hpp"

#include <algorithm>

#include "core/sample_parts.hpp"

namespace mlslice {

StraySamples find_stray_samples(const MlsSurface& surface, double part_radius) {
  StraySamples s;
  const PointCloud& cloud = surface.cloud();
  // One neighbour query per sample: its parts, and the others within the cutoff.
  std::vector<std::uint32_t> support;
  const std::vector<std::uint32_t> label = label_sample_parts(surface, part_radius, support);
  std::vector<char> outlier(cloud.size(), 0);
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    if (support[i] < kMinSupport) outlier[i] = 1, s.outliers.push_back(i);
  // Parts of the remaining samples, their sizes and boxes.
  std::size_t labels = 0;
  for (std::uint32_t l : label) labels = std::max<std::size_t>(labels, l + 1);
  std::vector<SampleCluster> part(labels);
  std::vector<char> seen(labels, 0);
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    if (outlier[i]) continue;
    SampleCluster& c = part[label[i]];
    const Eigen::Vector3d& p = cloud.points[i];
    if (!seen[label[i]]) c.box.min = c.box.max = p;
    seen[label[i]] = 1;
    ++c.samples;
    c.centre += p;
    c.box.min = c.box.min.cwiseMin(p);
    c.box.max = c.box.max.cwiseMax(p);
  }
  std::size_t largest = 0;
  for (const SampleCluster& c : part) largest = std::max(largest, c.samples);
  std::vector<char> small(labels, 0);
  for (std::size_t l = 0; l < labels; ++l) {
    if (part[l].samples == 0) continue;
    ++s.parts;
    if (static_cast<double>(part[l].samples) >= kSmallPartFraction * static_cast<double>(largest)) continue;
    small[l] = 1;
    part[l].centre /= static_cast<double>(part[l].samples);
    s.small_clusters.push_back(part[l]);
  }
  std::stable_sort(s.small_clusters.begin(), s.small_clusters.end(),
                   [](const SampleCluster& a, const SampleCluster& b) { return a.samples > b.samples; });
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    if (!outlier[i] && small[label[i]]) s.cluster_samples.push_back(i);
  return s;
}

PointCloud without_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& drop) {
  PointCloud out;
  std::size_t k = 0;
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    if (k < drop.size() && drop[k] == i) {
      ++k;
      continue;
    }
    out.points.push_back(cloud.points[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

}  // namespace mlslice
