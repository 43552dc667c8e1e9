#include "core/uniform_grid_index.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mlslice {

UniformGridIndex::UniformGridIndex(const std::vector<Eigen::Vector3d>& points, double cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("UniformGridIndex: cell size must be positive");
  if (points.empty()) throw std::invalid_argument("UniformGridIndex: no points");
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d ext = hi - lo;
  constexpr double kMaxCells = 16777216.0;
  cell_ = cell;
  while (true) {
    const double cells =
        (std::floor(ext.x() / cell_) + 1) * (std::floor(ext.y() / cell_) + 1) * (std::floor(ext.z() / cell_) + 1);
    if (cells <= kMaxCells) break;
    cell_ *= std::cbrt(cells / kMaxCells) * 1.01;
  }
  origin_ = lo;
  nx_ = static_cast<long>(std::floor(ext.x() / cell_)) + 1;
  ny_ = static_cast<long>(std::floor(ext.y() / cell_)) + 1;
  nz_ = static_cast<long>(std::floor(ext.z() / cell_)) + 1;
  const std::size_t ncells = static_cast<std::size_t>(nx_ * ny_ * nz_);

  std::vector<std::size_t> key(points.size());
  start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    key[i] = cell_of(points[i]);
    ++start_[key[i] + 1];
  }
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  sorted_.resize(points.size());
  original_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {  // stable: input order within a cell
    const std::uint32_t slot = fill[key[i]]++;
    sorted_[slot] = points[i];
    original_[slot] = static_cast<std::uint32_t>(i);
  }
}

std::size_t UniformGridIndex::cell_of(const Eigen::Vector3d& p) const {
  const long ix = std::clamp(static_cast<long>(std::floor((p.x() - origin_.x()) / cell_)), 0L, nx_ - 1);
  const long iy = std::clamp(static_cast<long>(std::floor((p.y() - origin_.y()) / cell_)), 0L, ny_ - 1);
  const long iz = std::clamp(static_cast<long>(std::floor((p.z() - origin_.z()) / cell_)), 0L, nz_ - 1);
  return static_cast<std::size_t>((iz * ny_ + iy) * nx_ + ix);
}

void UniformGridIndex::radius_search(const Eigen::Vector3d& centre, double radius,
                                     std::vector<std::uint32_t>& out) const {
  out.clear();
  if (!centre.allFinite()) return;
  const double r2 = radius * radius;
  const Eigen::Vector3d a = (centre - origin_).array() - radius;
  const Eigen::Vector3d b = (centre - origin_).array() + radius;
  auto lo = [&](double v, long n) { return std::clamp(static_cast<long>(std::floor(v / cell_)), 0L, n - 1); };
  if (b.x() < 0 || b.y() < 0 || b.z() < 0) return;
  if (a.x() > nx_ * cell_ || a.y() > ny_ * cell_ || a.z() > nz_ * cell_) return;
  const long x0 = lo(a.x(), nx_), x1 = lo(b.x(), nx_);
  const long y0 = lo(a.y(), ny_), y1 = lo(b.y(), ny_);
  const long z0 = lo(a.z(), nz_), z1 = lo(b.z(), nz_);
  for (long iz = z0; iz <= z1; ++iz) {
    for (long iy = y0; iy <= y1; ++iy) {
      // Cells x0..x1 of one row are contiguous in the sorted array.
      const std::size_t row = static_cast<std::size_t>((iz * ny_ + iy) * nx_);
      const std::uint32_t begin = start_[row + x0], end = start_[row + x1 + 1];
      for (std::uint32_t k = begin; k < end; ++k) {
        if ((sorted_[k] - centre).squaredNorm() <= r2) out.push_back(original_[k]);
      }
    }
  }
}

}  // namespace mlslice
