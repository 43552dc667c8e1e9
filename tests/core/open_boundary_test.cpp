// Open-boundary detection with the command line's radius (2.5 h): closed fixtures, clean
// and noisy, sharp edges included, have no boundary sample; the same fixtures cut open have
// their rim found, and only their rim.
#include "core/open_boundary.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "core/uniform_grid_index.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

template <class Keep>
PointCloud keep_if(const PointCloud& c, Keep keep) {
  PointCloud out;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (keep(c.points[i])) {
      out.points.push_back(c.points[i]);
      out.normals.push_back(c.normals[i]);
    }
  return out;
}

OpenBoundary boundary(const PointCloud& c, double h) {
  const double radius = kBoundaryRadiusFactor * h;
  UniformGridIndex index(c.points, radius);
  return find_open_boundary(c, index, radius);
}

}  // namespace

TEST_CASE("closed scans have no open boundary, and cut open, the rim is found", "[boundary]") {
  const ShapeKind kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::TorusStanding,
                                  ShapeKind::TorusTilted, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube,
                                  ShapeKind::Box, ShapeKind::BoxWithHole, ShapeKind::MonkeySaddle);
  const double noise_fraction = GENERATE(0.0, 0.005, 0.01);
  const auto shape = make_shape(kind);
  const BoundingBox b = shape->bounds();
  const double sigma = noise_fraction * (b.max - b.min).maxCoeff();
  // The command line's h: 2 x spacing clean, 3 x the measured spacing noisy.
  const auto s = sigma > 0 ? test::noisy_sampled_surface(kind, 20000, sigma) : test::sampled_surface(kind, 20000);
  const std::size_t closed = boundary(s.cloud, s.h).samples.size();
  const double cut = b.min.z() + 0.3 * (b.max.z() - b.min.z());
  const PointCloud open = keep_if(s.cloud, [&](const Eigen::Vector3d& p) { return p.z() > cut; });
  const OpenBoundary rim = boundary(open, s.h);
  std::printf("%-16s sigma %.3f h %.3f: closed %zu, cut open %zu of %zu\n", shape_name(kind).c_str(), sigma, s.h,
              closed, rim.samples.size(), open.size());
  // Sharp edges included (the boxes): a face meeting another at an edge is unfolded across
  // it, so that edge samples are not taken for boundary ones (before that: 64-91 of them).
  CHECK(closed == 0);
  // The command line refuses a scan from kOpenBoundaryMinSamples (20) on.
  CHECK(rim.samples.size() >= 4 * kOpenBoundaryMinSamples);  // measured 91-304
  // Every boundary sample lies on the rim: within the search radius of the cut, plus the
  // noise.
  CHECK(rim.min.z() > cut - 3.0 * sigma - 1e-9);
  CHECK(rim.max.z() < cut + kBoundaryRadiusFactor * s.h + 3.0 * sigma);
}

TEST_CASE("a hole the MLS surface cannot span is found, one it spans is not, and lone points are not judged",
          "[boundary]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10, h = 0.5
  auto holed = [&](double radius) {  // a hole around the north pole
    return keep_if(s.cloud, [&](const Eigen::Vector3d& p) { return std::hypot(p.x(), p.y()) > radius || p.z() < 0; });
  };
  // Radius 2 mm = 4 h, wider than the MLS cutoff (3 h): the surface has a hole there, and
  // its rim is found.
  PointCloud wide = holed(2.0);
  const OpenBoundary b = boundary(wide, s.h);
  CHECK(b.samples.size() >= kOpenBoundaryMinSamples);
  CHECK(b.centre.z() > 9.7);
  // Centred on the hole within half its radius (the band of samples that see the gap is
  // not equally wide all round on a random sample).
  CHECK(std::hypot(b.centre.x(), b.centre.y()) < 1.0);
  // Radius 0.5 mm = 1 h: every point of the hole is within the cutoff of samples all round,
  // the MLS surface spans it, and it is not reported.
  CHECK(boundary(holed(0.5), s.h).samples.size() < kOpenBoundaryMinSamples);
  // Two lone points far from everything: no neighbours, no verdict.
  wide.points.push_back(Eigen::Vector3d(50, 50, 50));
  wide.normals.push_back(Eigen::Vector3d(0, 0, 1));
  wide.points.push_back(Eigen::Vector3d(50, 50, 50.1));
  wide.normals.push_back(Eigen::Vector3d(0, 0, 1));
  CHECK(boundary(wide, s.h).samples.size() == b.samples.size());
}

namespace {

// A closed triangular prism with an apex edge of `apex_deg` (a wedge, or a blade without
// its tip face), sampled uniformly by area with its face normals; `with_end` false leaves
// the far end cap out (a cut-open wedge).
PointCloud sample_wedge(double apex_deg, std::size_t n, bool with_end) {
  const double half = 0.5 * apex_deg * 3.14159265358979323846 / 180.0;
  const double length = 20.0, width = 20.0;
  const Eigen::Vector2d b(length * std::cos(half), length * std::sin(half));  // (x, z); the apex at 0
  const Eigen::Vector2d c(b.x(), -b.y());
  const double side = length * width, back = 2.0 * b.y() * width, cap = b.x() * b.y();
  const double total = 2.0 * side + back + 2.0 * cap;
  Random rng(11);
  PointCloud cloud;
  while (cloud.size() < n) {
    const double pick = rng.uniform(0.0, total), y = rng.uniform(0.0, width);
    Eigen::Vector3d p, nrm;
    if (pick < 2.0 * side) {  // the two faces meeting at the apex
      const Eigen::Vector2d e = pick < side ? b : c;
      const double t = rng.uniform(0.0, 1.0);
      p = Eigen::Vector3d(t * e.x(), y, t * e.y());
      nrm = Eigen::Vector3d(-e.y(), 0.0, e.x()).normalized() * (pick < side ? 1.0 : -1.0);
    } else if (pick < 2.0 * side + back) {
      p = Eigen::Vector3d(b.x(), y, rng.uniform(c.y(), b.y()));
      nrm = Eigen::Vector3d(1, 0, 0);
    } else {  // an end cap: uniform in the triangle (0, b, c)
      double s = rng.uniform(0.0, 1.0), t = rng.uniform(0.0, 1.0);
      if (s + t > 1.0) s = 1.0 - s, t = 1.0 - t;
      const Eigen::Vector2d q = s * b + t * c;
      const bool far = pick > 2.0 * side + back + cap;
      if (far && !with_end) continue;
      p = Eigen::Vector3d(q.x(), far ? width : 0.0, q.y());
      nrm = Eigen::Vector3d(0, far ? 1.0 : -1.0, 0);
    }
    cloud.points.push_back(p);
    cloud.normals.push_back(nrm);
  }
  return cloud;
}

}  // namespace

TEST_CASE("a closed wedge's acute apex edge is no open boundary, and its missing end cap is", "[boundary]") {
  // 36°: the angle at which OpenSCAD's example004 (a cube less a sphere) has its faces meet
  // the cavity; 20°: a blade. Both ends of the prism are 90° edges, its back edges acute.
  const double apex = GENERATE(36.0, 20.0);
  const PointCloud closed = sample_wedge(apex, 20000, true);
  const double h = 2.0 * test::average_spacing(closed, 2.0);  // the command line's clean h
  CAPTURE(apex, h);
  CHECK(boundary(closed, h).samples.size() == 0);
  const PointCloud open = sample_wedge(apex, 20000, false);
  const OpenBoundary rim = boundary(open, h);
  CHECK(rim.samples.size() >= 4 * kOpenBoundaryMinSamples);
  CHECK(rim.min.y() > 20.0 - kBoundaryRadiusFactor * h);  // all on the open end
}
