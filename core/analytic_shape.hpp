#pragma once
// Analytic closed surfaces with exact normals and exact distance, used as fixtures by
// `mlslice sample` and by the tests (critical points, contour counts, accuracy).
// All sizes are in millimetres and every shape is centred on the origin.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/random.hpp"

namespace mlslice {

enum class ShapeKind {
  Sphere,         // radius 10
  TorusFlat,      // R 10, r 4, axis z: its top and bottom circles are degenerate
  TorusStanding,  // R 10, r 4, axis x: max, top saddle, bottom saddle, min
  TorusTilted,    // R 10, r 4, axis turned 0.5 rad about x then 0.3 rad about y
  DoubleTorus,    // genus 2, standing: r-offset (r 2.5) of a capsule with two holes
  TrefoilTube,    // tube of radius 3 around the trefoil, scale 10
  Box,            // 20 x 16 x 12, sharp edges, flat top and bottom
  BoxWithHole,    // 30 x 24 x 12 with a vertical through hole of radius 6 (genus 1)
  MonkeySaddle,   // star-shaped, r(u) = 10 (2 - u_z + 0.9 (u_x³ - 3 u_x u_y²)): a monkey saddle
                  // at the north pole (z = 10), three maxima around it, one minimum
};

std::vector<ShapeKind> all_shape_kinds();
std::string shape_name(ShapeKind kind);
std::optional<ShapeKind> parse_shape_kind(const std::string& name);

class AnalyticShape {
 public:
  virtual ~AnalyticShape() = default;
  virtual ShapeKind kind() const = 0;
  virtual int genus() const = 0;
  virtual double area() const = 0;
  virtual BoundingBox bounds() const = 0;
  // Unsigned distance from p to the surface (exact; for the offset surfaces exact
  // outside and within their reach inside, which covers every point near the surface).
  virtual double distance(const Eigen::Vector3d& p) const = 0;
  // A point distributed uniformly by area, with its outward unit normal.
  virtual void sample_one(Random& rng, Eigen::Vector3d& point, Eigen::Vector3d& normal) const = 0;
};

std::unique_ptr<AnalyticShape> make_shape(ShapeKind kind);

// n points uniform by area with exact normals; with noise_sigma > 0 each point is moved
// by isotropic Gaussian noise of that standard deviation (mm), its normal kept exact.
PointCloud sample_shape(const AnalyticShape& shape, std::size_t n, double noise_sigma, Random& rng);

}  // namespace mlslice
