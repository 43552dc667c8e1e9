#include "core/open_boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/parallel_for.hpp"

namespace mlslice {

namespace {
constexpr double kFoldedBackCos = -0.5;  // normals more than 120° apart: folded back
// ... and one of the two closer to the other's tangent plane than this fraction of the
// radius: the far side of a tube or of a thick wall (a cut-open torus's inner wall), far
// from both planes, stays out, so its rim is found. Either plane: along an acute edge (a
// cube's face meeting a spherical cavity at 36°, OpenSCAD's example004) the other face
// leaves this sample's plane at the edge's angle, so within the radius it rises above
// this fraction of it, while this sample, next to the edge, lies close to the other
// face's plane (measured: 230 samples along example004's six circles taken for an open
// boundary when only this sample's plane was asked).
constexpr double kFoldedThin = 0.2;
}  // namespace

OpenBoundary find_open_boundary(const PointCloud& cloud, const SpatialIndex& index, double radius, double max_gap,
                                unsigned threads) {
  const std::size_t n = cloud.size();
  std::vector<char> flag(n, 0);
  parallel_for(n, threads, [&](std::size_t i) {
    thread_local std::vector<std::uint32_t> hits;
    thread_local std::vector<Eigen::Vector2d> dirs;
    thread_local std::vector<double> angles;
    const Eigen::Vector3d& p = cloud.points[i];
    const Eigen::Vector3d& nrm = cloud.normals[i];
    if (!(nrm.squaredNorm() > 0)) return;
    // A frame of the tangent plane.
    const Eigen::Vector3d nu = nrm.normalized();
    const Eigen::Vector3d u = nu.unitOrthogonal();
    const Eigen::Vector3d v = nu.cross(u);
    index.radius_search(p, radius, hits);
    // First a cheap pass: each neighbour's direction into one of 32 bins of the diamond
    // pseudo-angle (monotone in the angle, no trigonometry). A bin spans at most 90°/8 x
    // √2 ≈ 16° of angle, so a gap wider than max_gap leaves at least
    // floor(max_gap / 16°) - 1 consecutive bins empty; a sample without such a run is not on
    // the boundary. Only the few that have one get the exact test (sorted angles).
    constexpr int kBins = 32;
    bool occupied[kBins] = {};
    dirs.clear();
    for (std::uint32_t j : hits) {
      if (j == i) continue;
      // The neighbour's direction in the tangent plane, unfolded across a sharp edge: its
      // offset along the normal, q·n, is laid along minus its own normal's tangential part
      // (a face folding away from the normal, at a convex edge, has q·n < 0 and its normal
      // tilted beyond the edge; at a concave edge both signs turn), so that the samples of
      // a face meeting this one at an edge fill the directions beyond the edge instead of
      // collapsing onto the edge line. On a smooth surface the added term is of third
      // order in the distance.
      //
      // A neighbour whose normal is turned more than 120° from this one is on a face folded
      // back over a knife edge (a blade tapering to an edge) or on the far face of a thin
      // wall: its projection lands among this face's own samples, behind the edge, so it is
      // mirrored through this sample to the side it continues on, when it lies within
      // kFoldedThin x the radius of this tangent plane or this sample within as much of
      // its plane (the sheet is that thin here, or the two faces meet at an edge here). (Measured on the corpus
      // heat sink's blade, bench/corpus: 26 samples along its 0.3 mm edge were taken for an
      // open boundary before.) Cost: a hole in one face of a wall thinner than the radius
      // is not seen; the far face fills it.
      const Eigen::Vector3d q = cloud.points[j] - p;
      const double facing = cloud.normals[j].dot(nu);
      const Eigen::Vector3d t = cloud.normals[j] - facing * nu;
      const double off_plane = std::min(std::abs(q.dot(nu)), std::abs(q.dot(cloud.normals[j])));
      const bool folded = facing < kFoldedBackCos && off_plane < kFoldedThin * radius;
      const Eigen::Vector3d d = folded ? Eigen::Vector3d(-(q - q.dot(nu) * nu)) : Eigen::Vector3d(q - q.dot(nu) * t);
      const double x = d.dot(u), y = d.dot(v);
      const double l1 = std::abs(x) + std::abs(y);
      if (l1 < 1e-12) continue;  // a duplicate point says nothing
      // Diamond angle in [0, 4): 0 along +u, 1 along +v, 2 along -u, 3 along -v.
      const double r = y / l1;
      const double pa = x >= 0 ? (y >= 0 ? r : 4.0 + r) : 2.0 - r;
      occupied[std::min(kBins - 1, static_cast<int>(pa * (kBins / 4.0)))] = true;
      dirs.emplace_back(x, y);
    }
    if (dirs.size() < 5) return;
    const int need = std::max(1, static_cast<int>(max_gap / (std::sqrt(2.0) * M_PI / 16.0)) - 1);
    int run = 0, longest = 0;
    for (int k = 0; k < 2 * kBins; ++k) {  // twice round: runs that wrap
      run = occupied[k % kBins] ? 0 : run + 1;
      longest = std::max(longest, run);
    }
    if (longest < need) return;
    angles.clear();
    for (const Eigen::Vector2d& e : dirs) angles.push_back(std::atan2(e.y(), e.x()));
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2.0 * M_PI - angles.back();
    for (std::size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
    flag[i] = gap > max_gap;
  });
  OpenBoundary out;
  for (std::size_t i = 0; i < n; ++i)
    if (flag[i]) out.samples.push_back(static_cast<std::uint32_t>(i));
  if (!out.samples.empty()) {
    out.min = out.max = cloud.points[out.samples.front()];
    for (std::uint32_t i : out.samples) {
      out.centre += cloud.points[i];
      out.min = out.min.cwiseMin(cloud.points[i]);
      out.max = out.max.cwiseMax(cloud.points[i]);
    }
    out.centre /= static_cast<double>(out.samples.size());
  }
  return out;
}

}  // namespace mlslice
