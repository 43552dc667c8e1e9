#include "core/validate_cloud.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace mlslice {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& source, const std::string& what) { throw InputError(source + ": " + what); }

}  // namespace

void validate_cloud(const PointCloud& cloud, const std::string& source) {
  const std::size_t n = cloud.size();
  if (n == 0) fail(source, "no points, expected a point cloud");
  const char* axis = "xyz";
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = cloud.points[i][c];
      const std::string where = "point " + std::to_string(i + 1) + " of " + std::to_string(n) + ": " + axis[c] + " = ";
      if (!std::isfinite(v)) fail(source, where + number(v) + ", expected a finite number");
      if (std::abs(v) > kMaxCoordinate)
        fail(source, where + number(v) + ", expected |coordinate| <= " + number(kMaxCoordinate) + " mm");
    }
  }
  if (cloud.has_normals()) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& v = cloud.normals[i];
      const std::string where = "point " + std::to_string(i + 1) + " of " + std::to_string(n) + ": normal ";
      if (!v.allFinite()) fail(source, where + "is not finite, expected a unit vector");
      if (!(v.norm() > 1e-12))
        fail(source, where + "has zero length, expected a unit vector (use --normals estimate to recompute them)");
      // Normals far from unit length are not normals: most often the columns are in
      // another order than x y z nx ny nz (then these are positions). Slightly unnormalised
      // ones (within a factor of 2) are normalised by the reader's user.
      if (v.norm() < 0.5 || v.norm() > 2.0)
        fail(source, where + "has length " + number(v.norm()) +
                         ", expected a unit vector (columns in the order x y z nx ny nz?)");
    }
  }
  if (n < kMinSurfacePoints)
    fail(source,
         std::to_string(n) + " points, expected at least " + std::to_string(kMinSurfacePoints) + " for a surface");

  // Shape of the cloud: principal extents from the covariance.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points) mean += p;
  mean /= static_cast<double>(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : cloud.points) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0);  // ascending
  const double big = std::sqrt(ev[2]);
  const double scale = std::max(1.0, mean.cwiseAbs().maxCoeff());
  if (big <= 1e-12 * scale) fail(source, "all " + std::to_string(n) + " points coincide, expected a surface");
  const double rel = 1e-9;  // thinner than this relative to the largest extent is flat
  if (std::sqrt(ev[1]) <= rel * big) fail(source, "all points lie on a line, expected a closed surface");
  if (std::sqrt(ev[0]) <= rel * big) fail(source, "all points lie on a plane, expected a closed surface");
}

}  // namespace mlslice
