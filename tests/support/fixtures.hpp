#pragma once
// Sampled analytic surfaces with a brute-force neighbour search, for core/ tests that
// must not depend on io/.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/analytic_shape.hpp"
#include "core/mls_surface.hpp"
#include "core/uniform_grid_index.hpp"

namespace mlslice::test {

// CGAL's average spacing (mean distance to the 6 nearest neighbours) of n uniform
// random samples of a surface of area A is 0.84 sqrt(A / n) (measured on the fixtures,
// checked in tests/io/point_cloud_normals_test.cpp).
inline double nominal_spacing(const AnalyticShape& shape, std::size_t n) {
  return 0.84 * std::sqrt(shape.area() / static_cast<double>(n));
}

// The automatic h of the command line: 2 x average spacing.
inline double nominal_h(const AnalyticShape& shape, std::size_t n) { return 2.0 * nominal_spacing(shape, n); }

struct SampledSurface {
  std::unique_ptr<AnalyticShape> shape;
  PointCloud cloud;
  double h = 0;
  std::unique_ptr<UniformGridIndex> index;
  std::unique_ptr<MlsSurface> surface;
};

inline SampledSurface sampled_surface(ShapeKind kind, std::size_t n, double noise = 0.0, std::uint64_t seed = 7,
                                      double h_factor = 1.0) {
  SampledSurface s;
  s.shape = make_shape(kind);
  Random rng(seed);
  s.cloud = sample_shape(*s.shape, n, noise, rng);
  s.h = h_factor * nominal_h(*s.shape, n);
  s.index = std::make_unique<UniformGridIndex>(s.cloud.points, 3.0 * s.h);
  s.surface = std::make_unique<MlsSurface>(s.cloud, *s.index, s.h);
  return s;
}

// Mean distance to the k nearest neighbours over the samples (CGAL's compute_average_spacing,
// which the command line uses), by brute force over a grid.
inline double average_spacing(const PointCloud& cloud, double search_radius, int k = 6) {
  UniformGridIndex index(cloud.points, search_radius);
  std::vector<std::uint32_t> nb;
  std::vector<double> d;
  double sum = 0.0;
  std::size_t counted = 0;
  for (const Eigen::Vector3d& p : cloud.points) {
    index.radius_search(p, search_radius, nb);
    d.clear();
    for (std::uint32_t i : nb) d.push_back((cloud.points[i] - p).norm());
    if (d.size() < static_cast<std::size_t>(k) + 1) continue;
    std::partial_sort(d.begin(), d.begin() + k + 1, d.end());
    for (int j = 1; j <= k; ++j) sum += d[static_cast<std::size_t>(j)];  // d[0] is the point itself
    counted += static_cast<std::size_t>(k);
  }
  return counted ? sum / static_cast<double>(counted) : 0.0;
}

// A noisy sample with the command line's h for noisy input (3 x its measured spacing,
// apps/input_options.hpp).
inline SampledSurface noisy_sampled_surface(ShapeKind kind, std::size_t n, double noise, std::uint64_t seed = 7) {
  SampledSurface s = sampled_surface(kind, n, noise, seed);
  s.h = 3.0 * average_spacing(s.cloud, 4.0 * nominal_spacing(*s.shape, n) + 3.0 * noise);
  s.index = std::make_unique<UniformGridIndex>(s.cloud.points, 3.0 * s.h);
  s.surface = std::make_unique<MlsSurface>(s.cloud, *s.index, s.h);
  return s;
}

}  // namespace mlslice::test
