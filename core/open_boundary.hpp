#pragma once
// Whether a scan is closed. The topology guarantee holds for closed surfaces only; a scan
// with a hole (an unscanned underside, a missing patch) has an open boundary, where the
// samples' neighbours all lie to one side. A sample is on the boundary when its
// neighbours within `radius`, seen in the tangent plane of its normal, leave an angular gap
// wider than `max_gap` (the usual boundary test of point-set processing).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/spatial_index.hpp"

namespace mlslice {

struct OpenBoundary {
  std::vector<std::uint32_t> samples;  // boundary samples, in cloud order
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // their mean position
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // their box
};

// The command line's rule: neighbours within kBoundaryRadiusFactor x h (the MLS scale:
// 5 spacings on clean scans, 7.5 on noisy ones; about 75 neighbours or more), and a scan
// with kOpenBoundaryMinSamples boundary samples or more is open. Measured: no boundary
// sample on any closed fixture with exact normals (clean and noisy, sharp edges included,
// up to 1M points), at most 7 on noisy boxes with estimated normals; 91-304 on the
// fixtures cut open (tests/core/open_boundary_test.cpp). A hole narrower than about
// 2.6 x the radius (6.5 h) is not reported: the MLS surface, whose cutoff is 3 h, spans
// holes up to about 6 h across.
constexpr double kBoundaryRadiusFactor = 2.5;
constexpr std::size_t kOpenBoundaryMinSamples = 20;
constexpr double kBoundaryMaxGap = 2.356194490192345;  // 135°: wider gaps mark a boundary sample

// Samples with fewer than 5 neighbours are not judged.
OpenBoundary find_open_boundary(const PointCloud& cloud, const SpatialIndex& index, double radius,
                                double max_gap = kBoundaryMaxGap, unsigned threads = 0);

// The verdict: kOpenBoundaryMinSamples boundary samples or more.
inline bool is_open(const OpenBoundary& b) { return b.samples.size() >= kOpenBoundaryMinSamples; }

}  // namespace mlslice
