#include "core/winding_number.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "core/parallel_for.hpp"

namespace mlslice {
namespace {

// A node is taken as its expansion when x is farther from its centre than this many
// times its radius: the first neglected term is then about (1/ratio)² of the node's own
// (Barill et al. use 2).
constexpr double kFarFieldRatio = 3.0;
// Samples per leaf: below this, the exact sum costs less than descending further.
constexpr std::uint32_t kLeafSize = 8;
// Normals agreeing at least this much (cosine) belong to the same face for the areas.
constexpr double kSameFaceCosine = 0.5;
constexpr double kPi = 3.14159265358979323846;
constexpr double kFourPi = 4.0 * kPi;

double dipole_term(const Eigen::Vector3d& d, const Eigen::Vector3d& weighted_normal, double eps2) {
  const double r2 = d.squaredNorm() + eps2;
  if (r2 == 0.0) return 0.0;  // the sample itself, unmollified: its own patch subtends no net angle
  return d.dot(weighted_normal) / (kFourPi * r2 * std::sqrt(r2));
}

// A node's terms Σ a_i (D + δ_i)·n_i / |D + δ_i|³ (D = centre − x, δ_i = p_i − centre) to
// second order: D·N / |D|³ + (tr M / |D|³ − 3 Dᵀ M D / |D|⁵), N = Σ a_i n_i,
// M = Σ a_i δ_i n_iᵀ (the gradient of n·D / |D|³ is n / |D|³ − 3 (n·D) D / |D|⁵), over 4π.
double far_field(const Eigen::Vector3d& d, const Eigen::Vector3d& dipole, const Eigen::Matrix3d& spread) {
  const double r2 = d.squaredNorm(), r = std::sqrt(r2), r3 = r2 * r;
  return (d.dot(dipole) / r3 + spread.trace() / r3 - 3.0 * d.dot(spread * d) / (r3 * r2)) / kFourPi;
}

}  // namespace

std::vector<double> sample_areas(const PointCloud& cloud, const SpatialIndex& index, double r, unsigned threads) {
  std::vector<double> areas(cloud.size(), 0.0);
  assert(cloud.normals.size() == cloud.size());
  const double disc = kPi * r * r;
  parallel_for(cloud.size(), threads, [&](std::size_t i) {
    thread_local std::vector<std::uint32_t> near;
    index.radius_search(cloud.points[i], r, near);
    std::size_t same = 0;
    for (std::uint32_t j : near)
      if (cloud.normals[j].dot(cloud.normals[i]) > kSameFaceCosine) ++same;
    areas[i] = disc / static_cast<double>(std::max<std::size_t>(same, 1));
  });
  return areas;
}

WindingNumber::WindingNumber(const PointCloud& cloud, const std::vector<double>& areas, double mollifier)
    : mollifier_(mollifier) {
  const std::size_t n = cloud.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  points_.resize(n);
  weighted_.resize(n);
  areas_.resize(n);
  for (std::size_t i = 0; i < n; ++i) points_[i] = cloud.points[i];
  assert(cloud.normals.size() == n && areas.size() == n);
  // The tree is built on a permutation of the samples (`order`), then positions, a_i n_i
  // and areas are gathered in its order, so that every node's samples are contiguous.
  nodes_.reserve(4 * n / kLeafSize + 2);
  nodes_.emplace_back();  // index 0 is "no child"
  struct Pending {
    std::uint32_t node, begin, end;
  };
  std::vector<Pending> stack;
  if (n == 0) return;
  nodes_.emplace_back();
  stack.push_back({1, 0, static_cast<std::uint32_t>(n)});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    nodes_[p.node].begin = p.begin;
    nodes_[p.node].end = p.end;
    if (p.end - p.begin <= kLeafSize) continue;
    Eigen::Vector3d lo = points_[order[p.begin]], hi = lo;
    for (std::uint32_t i = p.begin; i < p.end; ++i) {
      lo = lo.cwiseMin(points_[order[i]]);
      hi = hi.cwiseMax(points_[order[i]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::uint32_t mid = p.begin + (p.end - p.begin) / 2;
    std::nth_element(order.begin() + p.begin, order.begin() + mid, order.begin() + p.end,
                     [&](std::uint32_t a, std::uint32_t b) { return points_[a](axis) < points_[b](axis); });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[p.node].left = left;
    nodes_[p.node].right = left + 1;
    stack.push_back({left, p.begin, mid});
    stack.push_back({left + 1, mid, p.end});
  }
  for (std::size_t i = 0; i < n; ++i) {
    points_[i] = cloud.points[order[i]];
    areas_[i] = areas[order[i]];
    weighted_[i] = areas_[i] * cloud.normals[order[i]];
  }
  // Each node's moments, from its own samples (O(n log n) in all).
  for (std::size_t k = nodes_.size() - 1; k >= 1; --k) {
    Node& node = nodes_[k];
    double area = 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      area += areas_[i];
      centre += areas_[i] * points_[i];
      node.dipole += weighted_[i];
    }
    node.centre = area > 0 ? Eigen::Vector3d(centre / area) : points_[node.begin];
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      node.radius = std::max(node.radius, (points_[i] - node.centre).norm());
      node.spread += (points_[i] - node.centre) * weighted_[i].transpose();
    }
  }
}

double WindingNumber::at(const Eigen::Vector3d& x) const {
  if (nodes_.size() < 2) return 0.0;
  double w = 0.0;
  std::uint32_t stack[128];  // depth log2(n / 8) + 1 at most (median splits): 30 for 2³² samples
  int top = 0;
  stack[top++] = 1;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Eigen::Vector3d d = node.centre - x;
    if (d.squaredNorm() > kFarFieldRatio * kFarFieldRatio * node.radius * node.radius) {
      w += far_field(d, node.dipole, node.spread);
    } else if (node.left == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i)
        w += dipole_term(points_[i] - x, weighted_[i], mollifier_ * areas_[i]);
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return w;
}

}  // namespace mlslice
