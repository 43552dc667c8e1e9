#include "core/sample_coverage.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/point_in_polygon.hpp"
#include "core/spread_indices.hpp"
#include "core/uniform_grid_index.hpp"

namespace mlslice {

std::vector<std::uint32_t> slab_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h) {
  std::vector<std::uint32_t> slab;
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    if (std::abs(f(cloud.points[i]) - zs) < kCoverSlab * h) slab.push_back(i);
  return slab;
}

bool samples_straddle(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                      double zs) {
  std::size_t below = 0, above = 0;
  for (std::uint32_t i : slab) (f(cloud.points[i]) < zs ? below : above) += 1;
  return below >= kMinUncovered && above >= kMinUncovered;
}

std::size_t uncovered_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                              const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  return uncovered_samples(cloud, slab_samples(cloud, f, zs, h), f, zs, h, contours, where);
}

std::size_t unsupported_contours(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                                 const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  return unsupported_contours(cloud, slab_samples(cloud, f, zs, h), f, zs, h, contours, where);
}

namespace {

// The contours' points at most kCoverStep h apart, with the contour's outward normal at
// each (its tangent × d: a contour runs counter-clockwise seen from +d round material and
// clockwise round a hole, core/contour_march.hpp), in a grid that answers "is a contour
// within r" and "which way does the nearest contour point face" for r up to kCoverRadius
// h; and the contours in the plane's frame (u, v) for the even-odd test, made on first use.
class ContourReach {
 public:
  ContourReach(const HeightFunction& f, double h, const std::vector<Contour>& contours)
      : f_(f), contours_(contours) {
    for (const Contour& c : contours) {
      const std::size_t first = along_.size();
      densify_contour(c, kCoverStep * h, along_);
      for (std::size_t k = first; k < along_.size(); ++k) {
        const Eigen::Vector3d& next = k + 1 < along_.size() ? along_[k + 1] : along_[first];
        normals_.push_back((next - along_[k]).cross(f.d).normalized());
      }
    }
    if (!along_.empty()) index_ = std::make_unique<UniformGridIndex>(along_, kCoverRadius * h);
  }
  bool within(const Eigen::Vector3d& q, double radius) const { return index_ && has_point_within(*index_, q, radius); }
  bool empty() const { return contours_.empty(); }
  // Whether the contour point nearest `q` within `radius` faces against `n` (a sample's
  // normal), both taken along the plane; false where no contour point is that near.
  bool faces_against(const Eigen::Vector3d& q, const Eigen::Vector3d& n, double radius) const {
    if (!index_) return false;
    thread_local std::vector<std::uint32_t> hits;
    index_->radius_search(q, radius, hits);
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t nearest = 0;
    for (const std::uint32_t k : hits)
      if ((along_[k] - q).squaredNorm() < best) {
        best = (along_[k] - q).squaredNorm();
        nearest = k;
      }
    return !hits.empty() && normals_[nearest].dot(n - n.dot(f_.d) * f_.d) < 0.0;
  }
  bool inside(const Eigen::Vector3d& q) {
    if (polygons_.empty()) {
      f_.frame(u_, v_);
      for (const Contour& c : contours_) {
        polygons_.emplace_back();
        for (const Eigen::Vector3d& p : c.points) polygons_.back().emplace_back(p.dot(u_), p.dot(v_));
      }
    }
    bool in = false;
    for (const auto& poly : polygons_) in ^= point_in_polygon(poly, Eigen::Vector2d(q.dot(u_), q.dot(v_)));
    return in;
  }

 private:
  const HeightFunction& f_;
  const std::vector<Contour>& contours_;
  std::vector<Eigen::Vector3d> along_, normals_;
  std::unique_ptr<UniformGridIndex> index_;
  std::vector<std::vector<Eigen::Vector2d>> polygons_;
  Eigen::Vector3d u_, v_;
};

// A slab sample the coverage tests look at: on a face more than about 45° from parallel
// to the plane.
bool steep(const PointCloud& cloud, std::uint32_t i, const HeightFunction& f) {
  return cloud.normals.empty() || std::abs(cloud.normals[i].dot(f.d)) < kFaceParallel;
}

// The slab's samples on faces nearly parallel to the plane, on it, with their heights, to
// ask whether such a face lies between a steep sample and the plane within kFaceEndReach h
// along it: the face that ends the steep sample's face (a stair's tread over its riser, a
// hole's ceiling over its wall) before the plane, which then does not cut it.
class FaceBetween {
 public:
  FaceBetween(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f, double zs,
              double h)
      : f_(f), zs_(zs), reach_(kFaceEndReach * h) {
    std::vector<Eigen::Vector3d> flat;
    for (const std::uint32_t i : slab)
      if (!steep(cloud, i, f)) {
        flat.push_back(f.onto(cloud.points[i], zs));
        heights_.push_back(f(cloud.points[i]));
      }
    if (!flat.empty()) index_ = std::make_unique<UniformGridIndex>(flat, reach_);
  }
  // `p` a steep sample, `on_plane` its point on the plane.
  bool ends_before_plane(const Eigen::Vector3d& p, const Eigen::Vector3d& on_plane) const {
    if (!index_) return false;
    thread_local std::vector<std::uint32_t> hits;
    index_->radius_search(on_plane, reach_, hits);
    const double t = f_(p);
    for (const std::uint32_t j : hits)
      if ((heights_[j] - t) * (heights_[j] - zs_) <= 0.0) return true;
    return false;
  }

 private:
  const HeightFunction& f_;
  double zs_, reach_;
  std::vector<double> heights_;
  std::unique_ptr<UniformGridIndex> index_;
};

}  // namespace

std::vector<std::uint32_t> uncovered_sample_indices(const PointCloud& cloud, const std::vector<std::uint32_t>& slab,
                                                    const HeightFunction& f, double zs, double h,
                                                    const std::vector<Contour>& contours) {
  const ContourReach reach(f, h, contours);
  const FaceBetween face(cloud, slab, f, zs, h);
  std::vector<std::uint32_t> out;
  for (const std::uint32_t i : slab) {
    if (!steep(cloud, i, f)) continue;
    const Eigen::Vector3d q = f.onto(cloud.points[i], zs);
    if (!reach.within(q, kCoverRadius * h) && !face.ends_before_plane(cloud.points[i], q)) out.push_back(i);
  }
  return out;
}

namespace {

// The tests below with the contours' grids and the slab's faces built by the caller, so
// that samples_agree builds each once for the three tests that use them.
CoverageCheck coverage_of(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                          double zs, double h, ContourReach& reach, const FaceBetween& face) {
  CoverageCheck out;
  for (const std::uint32_t i : slab) {
    if (!steep(cloud, i, f)) continue;
    const Eigen::Vector3d q = f.onto(cloud.points[i], zs);
    if (reach.within(q, kBuriedRadius * h) || face.ends_before_plane(cloud.points[i], q)) continue;
    if (!reach.within(q, kCoverRadius * h) && out.uncovered++ == 0) out.uncovered_at = cloud.points[i];
    if (!reach.empty() && reach.inside(q) && out.buried++ == 0) out.buried_at = cloud.points[i];
  }
  return out;
}

std::size_t wrong_side_of(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                          double zs, double h, ContourReach& reach, Eigen::Vector3d& where) {
  if (cloud.normals.empty()) return 0;
  std::size_t out = 0;
  for (const std::uint32_t i : slab) {
    if (steep(cloud, i, f)) continue;
    const double above = f(cloud.points[i]) - zs;  // the sample's height over the plane
    if (std::abs(above) < kOnPlane * h) continue;
    const Eigen::Vector3d q = f.onto(cloud.points[i], zs);
    if (reach.within(q, kBuriedRadius * h)) continue;
    const bool material = cloud.normals[i].dot(f.d) * above > 0.0;
    if (reach.inside(q) != material && out++ == 0) where = cloud.points[i];
  }
  return out;
}

std::size_t misfacing_of(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                         double zs, double h, const ContourReach& facing, const FaceBetween& face,
                         Eigen::Vector3d& where) {
  if (cloud.normals.empty()) return 0;
  std::size_t out = 0;
  for (const std::uint32_t i : slab) {
    if (!steep(cloud, i, f)) continue;
    const Eigen::Vector3d q = f.onto(cloud.points[i], zs);
    if (face.ends_before_plane(cloud.points[i], q)) continue;
    if (facing.faces_against(q, cloud.normals[i], kCoverRadius * h) && out++ == 0) where = cloud.points[i];
  }
  return out;
}

}  // namespace

CoverageCheck check_coverage(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                             double zs, double h, const std::vector<Contour>& contours) {
  ContourReach reach(f, h, contours);
  return coverage_of(cloud, slab, f, zs, h, reach, FaceBetween(cloud, slab, f, zs, h));
}

std::size_t wrong_side_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                               double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  ContourReach reach(f, h, contours);
  return wrong_side_of(cloud, slab, f, zs, h, reach, where);
}

std::size_t misfacing_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                              double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  return misfacing_of(cloud, slab, f, zs, h, ContourReach(f, h, contours), FaceBetween(cloud, slab, f, zs, h), where);
}

bool samples_agree(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f, double zs,
                   double h, const std::vector<Contour>& contours) {
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  if (unsupported_contours(cloud, slab, f, zs, h, contours, where) > 0) return false;
  ContourReach reach(f, h, contours);
  const FaceBetween face(cloud, slab, f, zs, h);
  if (wrong_side_of(cloud, slab, f, zs, h, reach, where) > 0) return false;
  if (misfacing_of(cloud, slab, f, zs, h, reach, face, where) > 0) return false;
  const CoverageCheck c = coverage_of(cloud, slab, f, zs, h, reach, face);
  if (c.uncovered > 0 || c.buried > 0) return false;
  return !contours.empty() || !samples_straddle(cloud, slab, f, zs);
}

std::size_t uncovered_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                              double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  const CoverageCheck c = check_coverage(cloud, slab, f, zs, h, contours);
  if (c.uncovered > 0) where = c.uncovered_at;
  return c.uncovered;
}

std::size_t buried_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                           double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where) {
  const CoverageCheck c = check_coverage(cloud, slab, f, zs, h, contours);
  if (c.buried > 0) where = c.buried_at;
  return c.buried;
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
