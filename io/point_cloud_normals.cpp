#include "io/point_cloud_normals.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <numeric>

namespace mlslice {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

std::vector<Point> to_cgal(const PointCloud& cloud) {
  std::vector<Point> pts;
  pts.reserve(cloud.size());
  for (const auto& p : cloud.points) pts.emplace_back(p.x(), p.y(), p.z());
  return pts;
}

// Runs CGAL's parallel or sequential variant of a step on `threads` workers: one thread
// takes the sequential code (TBB starts no worker), more run in a TBB arena of that size
// (0: TBB's default, all cores), so --threads bounds CGAL's stages as it does ours.
template <typename Step>
void with_threads(unsigned threads, Step step) {
  if (threads == 1) {
    step(CGAL::Sequential_tag{});
    return;
  }
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
  arena.execute([&] { step(CGAL::Parallel_if_available_tag{}); });
}

}  // namespace

NormalEstimate estimate_normals(PointCloud& cloud, std::size_t k, NormalFit fit, unsigned threads) {
  NormalEstimate report;
  std::vector<Point> pts = to_cgal(cloud);
  std::vector<Vector> nrm(pts.size(), Vector(0, 0, 0));
  std::vector<std::size_t> idx(pts.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  const auto params =
      CGAL::parameters::point_map(CGAL::make_property_map(pts)).normal_map(CGAL::make_property_map(nrm));
  k = std::min(k, pts.size() - 1);
  with_threads(threads, [&](auto tag) {
    using Tag = decltype(tag);
    if (fit == NormalFit::Jet)
      CGAL::jet_estimate_normals<Tag>(idx, static_cast<unsigned>(k), params);
    else
      CGAL::pca_estimate_normals<Tag>(idx, static_cast<unsigned>(k), params);
  });

  // Orient part by part: each MST pass orients what it reaches from the highest point of
  // the remaining range and moves the rest to the end.
  auto begin = idx.begin();
  while (begin != idx.end()) {
    std::vector<std::size_t> rest(begin, idx.end());
    const std::size_t k_part = std::min<std::size_t>(k, rest.size() - 1);
    if (k_part < 2) break;
    auto first_unoriented = CGAL::mst_orient_normals(rest, static_cast<unsigned>(k_part), params);
    const std::size_t oriented = static_cast<std::size_t>(first_unoriented - rest.begin());
    if (oriented == 0) break;
    ++report.components;
    // Outward rule on this part.
    std::size_t top = rest.front();
    for (auto it = rest.begin(); it != first_unoriented; ++it)
      if (pts[*it].z() > pts[top].z()) top = *it;
    if (nrm[top].z() < 0) {
      ++report.flipped;
      for (auto it = rest.begin(); it != first_unoriented; ++it) nrm[*it] = -nrm[*it];
    }
    std::copy(rest.begin(), rest.end(), begin);
    begin += static_cast<std::ptrdiff_t>(oriented);
  }
  report.unoriented = static_cast<std::size_t>(idx.end() - begin);

  cloud.normals.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Eigen::Vector3d n(nrm[i].x(), nrm[i].y(), nrm[i].z());
    const double len = n.norm();
    cloud.normals[i] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, 1);
  }
  return report;
}

double average_spacing(const PointCloud& cloud, std::size_t k, unsigned threads) {
  std::vector<Point> pts = to_cgal(cloud);
  k = std::min(k, pts.size() - 1);
  double spacing = 0;
  with_threads(threads, [&](auto tag) {
    spacing = CGAL::compute_average_spacing<decltype(tag)>(pts, static_cast<unsigned>(k));
  });
  return spacing;
}

}  // namespace mlslice
