#include "core/noise_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel_for.hpp"

namespace mlslice {

namespace {

// Neighbours on the same sheet as the probe: normals within 30° (a crease of a CAD part is
// rarely sharper, a sample's normal error rarely larger).
constexpr double kSameSheetCos = 0.8660254;
// The fewest neighbours a plane is fitted to; below this the search radius grows (by
// kRadiusGrowth, at most kRadiusSteps times), then the probe is skipped.
constexpr std::size_t kMinPlaneSamples = 6;
constexpr double kRadiusGrowth = 1.5;
constexpr int kRadiusSteps = 3;
// The neighbourhood: within the radius of q across v_q, within this many radii along it
// (room for noise up to about the radius; another sheet facing the same way nearer than
// this is outvoted by the median).
constexpr double kCylinderHeight = 2.0;
// A Gaussian's σ over its median absolute deviation.
constexpr double kMadToSigma = 1.4826;

struct PlaneOffset {
  bool ok = false;
  double e = 0.0;  // signed distance of the probe to the fitted plane, along its normal
  std::size_t k = 0;
};

PlaneOffset offset_to_sheet_plane(const MlsSurface& surface, std::uint32_t probe, std::vector<std::uint32_t>& near) {
  const PointCloud& cloud = surface.cloud();
  const Eigen::Vector3d& q = cloud.points[probe];
  const Eigen::Vector3d& v = cloud.normals[probe];
  PlaneOffset out;
  std::vector<std::uint32_t> same;
  double radius = surface.h();
  for (int step = 0; step <= kRadiusSteps && same.size() < kMinPlaneSamples; ++step, radius *= kRadiusGrowth) {
    // A cylinder about v_q, not a ball: a ball about a sample the noise has moved takes
    // neighbours moved the same way and hides the noise (measured on the standing torus:
    // σ = 0.2 mm read as 0.16, and 0.4 as 0.155, at h = 0.7 mm).
    const double half_height = kCylinderHeight * radius;
    surface.index().radius_search(q, std::hypot(radius, half_height), near);
    same.clear();
    for (std::uint32_t i : near) {
      if (i == probe || cloud.normals[i].dot(v) < kSameSheetCos) continue;
      const Eigen::Vector3d d = cloud.points[i] - q;
      const double along = d.dot(v);
      if (std::abs(along) <= half_height && (d - along * v).squaredNorm() <= radius * radius) same.push_back(i);
    }
  }
  if (same.size() < kMinPlaneSamples) return out;
  // The plane: through the neighbours' centroid, normal to their mean normal (a principal
  // component fit tilts toward the noise once σ nears the radius: σ = 0.4 mm read as 0.16
  // on the torus at h = 0.7 mm).
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = v;
  for (std::uint32_t i : same) {
    c += cloud.points[i];
    n += cloud.normals[i];
  }
  c /= static_cast<double>(same.size());
  n.normalize();
  out.ok = true;
  out.e = (q - c).dot(n);
  out.k = same.size();
  return out;
}

double median_of(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

NoiseEstimate estimate_noise(const MlsSurface& surface, std::size_t probes, unsigned threads) {
  NoiseEstimate out;
  const PointCloud& cloud = surface.cloud();
  const std::size_t n = std::min(probes, cloud.size());
  if (n == 0) return out;
  std::vector<PlaneOffset> found(n);
  parallel_for(n, threads, [&](std::size_t k) {
    thread_local std::vector<std::uint32_t> near;
    found[k] = offset_to_sheet_plane(surface, static_cast<std::uint32_t>(k * cloud.size() / n), near);
  });
  std::vector<double> e;
  double fit_factor = 0.0;
  for (const PlaneOffset& f : found) {
    if (!f.ok) continue;
    e.push_back(f.e);
    out.mean += f.e;
    fit_factor += std::sqrt(1.0 + 1.0 / static_cast<double>(f.k));
  }
  out.samples = e.size();
  if (e.empty()) return out;
  const double count = static_cast<double>(e.size());
  out.mean /= count;
  const double centre = median_of(e);
  for (double& x : e) x = std::abs(x - centre);
  out.sigma = kMadToSigma * median_of(e) / (fit_factor / count);
  return out;
}

}  // namespace mlslice
