#include "core/analytic_shape.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

namespace mlslice {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// A surface made of pieces, each sampled with probability proportional to its area.
struct Piece {
  double area;
  std::function<void(Random&, Vector3d&, Vector3d&)> sample;
  std::function<double(const Vector3d&)> distance;
};

void sample_pieces(const std::vector<Piece>& pieces, double total, Random& rng, Vector3d& p, Vector3d& n) {
  double u = rng.uniform() * total;
  for (const Piece& piece : pieces) {
    if (u < piece.area) return piece.sample(rng, p, n);
    u -= piece.area;
  }
  pieces.back().sample(rng, p, n);
}

double pieces_distance(const std::vector<Piece>& pieces, const Vector3d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces) d = std::min(d, piece.distance(p));
  return d;
}

double total_area(const std::vector<Piece>& pieces) {
  double a = 0;
  for (const Piece& piece : pieces) a += piece.area;
  return a;
}

// Axis-aligned rectangle piece: the face of a box at coordinate `at` on axis `axis`,
// spanning [-half, half] on the two other axes; outward normal sign `side`.
Piece rect_piece(int axis, double at, double side, Vector3d half, std::function<bool(const Vector3d&)> keep = {},
                 std::function<double(const Vector3d&)> in_plane_distance = {}) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  Piece piece;
  piece.area = 4.0 * half[a1] * half[a2];
  piece.sample = [=](Random& rng, Vector3d& p, Vector3d& n) {
    do {
      p[axis] = at;
      p[a1] = rng.uniform(-half[a1], half[a1]);
      p[a2] = rng.uniform(-half[a2], half[a2]);
    } while (keep && !keep(p));
    n = Vector3d::Zero();
    n[axis] = side;
  };
  piece.distance = [=](const Vector3d& q) {
    const double dn = q[axis] - at;
    double dt;
    if (in_plane_distance) {
      dt = in_plane_distance(q);
    } else {
      const double e1 = std::max(std::abs(q[a1]) - half[a1], 0.0);
      const double e2 = std::max(std::abs(q[a2]) - half[a2], 0.0);
      dt = std::hypot(e1, e2);
    }
    return std::hypot(dn, dt);
  };
  return piece;
}

std::vector<Piece> box_faces(const Vector3d& half) {
  std::vector<Piece> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) faces.push_back(rect_piece(axis, side * half[axis], side, half));
  return faces;
}

class Sphere final : public AnalyticShape {
 public:
  ShapeKind kind() const override { return ShapeKind::Sphere; }
  int genus() const override { return 0; }
  double area() const override { return 4 * kPi * r_ * r_; }
  BoundingBox bounds() const override { return {Vector3d::Constant(-r_), Vector3d::Constant(r_)}; }
  double distance(const Vector3d& p) const override { return std::abs(p.norm() - r_); }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override {
    do n = Vector3d(rng.normal(), rng.normal(), rng.normal());
    while (n.norm() < 1e-9);
    n.normalize();
    p = r_ * n;
  }

 private:
  double r_ = 10.0;
};

class Torus final : public AnalyticShape {
 public:
  Torus(ShapeKind kind, const Eigen::Matrix3d& rotation) : kind_(kind), rot_(rotation) {}
  ShapeKind kind() const override { return kind_; }
  int genus() const override { return 1; }
  double area() const override { return 4 * kPi * kPi * R_ * r_; }
  BoundingBox bounds() const override {
    // Exact box of the rotated torus: along world axis e, the extent is
    // R·sqrt(1 - a_z²) + r, with a the torus axis (local z) in world coordinates.
    BoundingBox b;
    const Vector3d axis = rot_.col(2);
    for (int c = 0; c < 3; ++c) {
      const double e = R_ * std::sqrt(std::max(0.0, 1 - axis[c] * axis[c])) + r_;
      b.min[c] = -e;
      b.max[c] = e;
    }
    return b;
  }
  double distance(const Vector3d& p) const override {
    const Vector3d q = rot_.transpose() * p;
    return std::abs(std::hypot(std::hypot(q.x(), q.y()) - R_, q.z()) - r_);
  }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override {
    double u, v;
    do {  // area element (R + r cos v) r du dv
      u = rng.uniform(0, 2 * kPi);
      v = rng.uniform(0, 2 * kPi);
    } while (rng.uniform() * (R_ + r_) > R_ + r_ * std::cos(v));
    const Vector3d nl(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    const Vector3d pl((R_ + r_ * std::cos(v)) * std::cos(u), (R_ + r_ * std::cos(v)) * std::sin(u), r_ * std::sin(v));
    p = rot_ * pl;
    n = rot_ * nl;
  }

 private:
  ShapeKind kind_;
  Eigen::Matrix3d rot_;
  double R_ = 10.0, r_ = 4.0;
};

// Genus-2 surface: the set of points at distance r from the planar region A (plane
// y = 0) that is a capsule (radius Ro around the segment x = 0, |z| <= c) minus two disks
// of radius ri centred at (0, 0, ±c). Standing upright: one max, two top saddles (hole
// tops), two bottom saddles (hole bottoms), one min; χ = -2 as in the paper's Figure 4.
class DoubleTorus final : public AnalyticShape {
 public:
  DoubleTorus() {
    const double arc = kPi * r_ * (kPi * Ro_ + 2 * r_);  // outer half tube around a half circle
    const double straight = kPi * r_ * 2 * c_;           // half cylinder along a straight side
    const double hole = 2 * kPi * r_ * (kPi * ri_ - 2 * r_);
    const double face = kPi * Ro_ * Ro_ + 4 * c_ * Ro_ - 2 * kPi * ri_ * ri_;
    areas_ = {face, face, arc, arc, straight, straight, hole, hole};
    area_ = 0;
    for (double a : areas_) area_ += a;
  }
  ShapeKind kind() const override { return ShapeKind::DoubleTorus; }
  int genus() const override { return 2; }
  double area() const override { return area_; }
  BoundingBox bounds() const override {
    return {Vector3d(-Ro_ - r_, -r_, -c_ - Ro_ - r_), Vector3d(Ro_ + r_, r_, c_ + Ro_ + r_)};
  }
  double distance(const Vector3d& p) const override { return std::abs(std::hypot(planar(p), p.y()) - r_); }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override {
    double u = rng.uniform() * area_;
    std::size_t k = 0;
    while (k + 1 < areas_.size() && u >= areas_[k]) u -= areas_[k++];
    if (k < 2) {  // flat faces y = ±r
      const double side = k == 0 ? 1.0 : -1.0;
      Vector3d q;
      do q = Vector3d(rng.uniform(-Ro_, Ro_), 0, rng.uniform(-c_ - Ro_, c_ + Ro_));
      while (planar(q) > 0);
      p = q + Vector3d(0, side * r_, 0);
      n = Vector3d(0, side, 0);
      return;
    }
    // Half tubes: boundary point b with in-plane outward direction e, curvature radius
    // rho (> 0 convex, < 0 hole, infinite for straight), angle φ in [-π/2, π/2].
    double phi, alpha = 0, zc = 0;
    Vector3d b, e;
    if (k < 4) {  // half circles of the capsule, at z = ±c
      const double top = k == 2 ? 1.0 : -1.0;
      do {
        alpha = rng.uniform(0, kPi);
        phi = rng.uniform(-kPi / 2, kPi / 2);
      } while (rng.uniform() * (Ro_ + r_) > Ro_ + r_ * std::cos(phi));
      e = Vector3d(std::cos(alpha), 0, top * std::sin(alpha));
      b = Vector3d(0, 0, top * c_) + Ro_ * e;
    } else if (k < 6) {  // straight sides x = ±Ro
      const double side = k == 4 ? 1.0 : -1.0;
      phi = rng.uniform(-kPi / 2, kPi / 2);
      e = Vector3d(side, 0, 0);
      b = Vector3d(side * Ro_, 0, rng.uniform(-c_, c_));
    } else {  // hole rims, holes at z = ±c; the tube bulges into the hole
      zc = k == 6 ? c_ : -c_;
      do {
        alpha = rng.uniform(0, 2 * kPi);
        phi = rng.uniform(-kPi / 2, kPi / 2);
      } while (rng.uniform() * ri_ > ri_ - r_ * std::cos(phi));
      const Vector3d radial(std::cos(alpha), 0, std::sin(alpha));
      b = Vector3d(0, 0, zc) + ri_ * radial;
      e = -radial;
    }
    n = std::cos(phi) * e + std::sin(phi) * Vector3d(0, 1, 0);
    p = b + r_ * n;
  }

 private:
  // Distance in the plane y = 0 from (x, z) to the region A (0 inside A).
  double planar(const Vector3d& p) const {
    const double dz = std::max(std::abs(p.z()) - c_, 0.0);
    const double outside = std::hypot(p.x(), dz) - Ro_;
    if (outside > 0) return outside;
    for (double zc : {c_, -c_}) {
      const double inside_hole = ri_ - std::hypot(p.x(), p.z() - zc);
      if (inside_hole > 0) return inside_hole;
    }
    return 0.0;
  }

  double Ro_ = 10.0, c_ = 10.0, ri_ = 5.5, r_ = 2.5;
  std::vector<double> areas_;
  double area_ = 0;
};

// Tube of radius r around c(t) = S (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t).
class TrefoilTube final : public AnalyticShape {
 public:
  TrefoilTube() {
    max_element_ = 0;
    area_ = 0;
    const int steps = 20000;
    for (int i = 0; i < steps; ++i) {
      const double t = 2 * kPi * i / steps;
      const double speed = d1(t).norm();
      max_element_ = std::max(max_element_, speed * (1 + r_ * curvature(t)));
      area_ += 2 * kPi * r_ * speed * (2 * kPi / steps);  // the κ cos φ term integrates to 0
    }
    max_element_ *= 1.01;
  }
  ShapeKind kind() const override { return ShapeKind::TrefoilTube; }
  int genus() const override { return 1; }
  double area() const override { return area_; }
  BoundingBox bounds() const override {
    BoundingBox b;
    b.min = b.max = curve(0);
    for (int i = 0; i < 4000; ++i) {
      const Vector3d c = curve(2 * kPi * i / 4000);
      b.min = b.min.cwiseMin(c);
      b.max = b.max.cwiseMax(c);
    }
    b.min.array() -= r_;
    b.max.array() += r_;
    return b;
  }
  double distance(const Vector3d& p) const override {
    const int steps = 4096;
    double best_t = 0, best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < steps; ++i) {
      const double t = 2 * kPi * i / steps;
      const double d = (curve(t) - p).squaredNorm();
      if (d < best) {
        best = d;
        best_t = t;
      }
    }
    double t = best_t;
    for (int it = 0; it < 20; ++it) {  // Newton on ψ(t) = (c(t) - p)·c'(t)
      const Vector3d r = curve(t) - p;
      const double psi = r.dot(d1(t));
      const double dpsi = d1(t).squaredNorm() + r.dot(d2(t));
      if (dpsi <= 0) break;
      const double step = psi / dpsi;
      t -= step;
      if (std::abs(step) < 1e-14) break;
    }
    return std::abs(std::min(std::sqrt(best), (curve(t) - p).norm()) - r_);
  }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override {
    double t, phi;
    do {  // area element r |c'| (1 - r κ cos φ) dt dφ, φ measured from the principal normal
      t = rng.uniform(0, 2 * kPi);
      phi = rng.uniform(0, 2 * kPi);
    } while (rng.uniform() * max_element_ > d1(t).norm() * (1 - r_ * curvature(t) * std::cos(phi)));
    const Vector3d T = d1(t).normalized();
    Vector3d N = d2(t) - d2(t).dot(T) * T;
    N.normalize();
    const Vector3d B = T.cross(N);
    n = std::cos(phi) * N + std::sin(phi) * B;
    p = curve(t) + r_ * n;
  }

 private:
  Vector3d curve(double t) const {
    return S_ * Vector3d(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t));
  }
  Vector3d d1(double t) const {
    return S_ * Vector3d(std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t), -3 * std::cos(3 * t));
  }
  Vector3d d2(double t) const {
    return S_ * Vector3d(-std::sin(t) - 8 * std::sin(2 * t), -std::cos(t) + 8 * std::cos(2 * t), 9 * std::sin(3 * t));
  }
  double curvature(double t) const { return d1(t).cross(d2(t)).norm() / std::pow(d1(t).norm(), 3); }

  double S_ = 10.0, r_ = 3.0;
  double max_element_ = 0, area_ = 0;
};

class PiecewiseShape : public AnalyticShape {
 public:
  double area() const override { return area_; }
  double distance(const Vector3d& p) const override { return pieces_distance(pieces_, p); }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override { sample_pieces(pieces_, area_, rng, p, n); }

 protected:
  void set_pieces(std::vector<Piece> pieces) {
    pieces_ = std::move(pieces);
    area_ = total_area(pieces_);
  }

 private:
  std::vector<Piece> pieces_;
  double area_ = 0;
};

class Box final : public PiecewiseShape {
 public:
  Box() { set_pieces(box_faces(half_)); }
  ShapeKind kind() const override { return ShapeKind::Box; }
  int genus() const override { return 0; }
  BoundingBox bounds() const override { return {-half_, half_}; }

 private:
  Vector3d half_{10.0, 8.0, 6.0};
};

class BoxWithHole final : public PiecewiseShape {
 public:
  BoxWithHole() {
    const Vector3d half = half_;
    const double R = R_;
    std::vector<Piece> pieces;
    for (int axis = 0; axis < 2; ++axis)
      for (double side : {-1.0, 1.0}) pieces.push_back(rect_piece(axis, side * half[axis], side, half));
    auto outside_hole = [R](const Vector3d& p) { return std::hypot(p.x(), p.y()) >= R; };
    auto annulus_distance = [half, R](const Vector3d& q) {  // in-plane distance to rect minus disk
      const double ex = std::max(std::abs(q.x()) - half.x(), 0.0), ey = std::max(std::abs(q.y()) - half.y(), 0.0);
      if (ex > 0 || ey > 0) return std::hypot(ex, ey);
      return std::max(R - std::hypot(q.x(), q.y()), 0.0);
    };
    for (double side : {-1.0, 1.0}) {
      Piece face = rect_piece(2, side * half.z(), side, half, outside_hole, annulus_distance);
      face.area -= kPi * R * R;
      pieces.push_back(face);
    }
    Piece wall;
    wall.area = 2 * kPi * R * 2 * half.z();
    wall.sample = [half, R](Random& rng, Vector3d& p, Vector3d& n) {
      const double a = rng.uniform(0, 2 * kPi);
      p = Vector3d(R * std::cos(a), R * std::sin(a), rng.uniform(-half.z(), half.z()));
      n = Vector3d(-std::cos(a), -std::sin(a), 0);  // outward from the solid: into the hole
    };
    wall.distance = [half, R](const Vector3d& q) {
      return std::hypot(std::hypot(q.x(), q.y()) - R, std::max(std::abs(q.z()) - half.z(), 0.0));
    };
    pieces.push_back(wall);
    set_pieces(std::move(pieces));
  }
  ShapeKind kind() const override { return ShapeKind::BoxWithHole; }
  int genus() const override { return 1; }
  BoundingBox bounds() const override { return {-half_, half_}; }

 private:
  Vector3d half_{15.0, 12.0, 6.0};
  double R_ = 6.0;
};

// A star-shaped surface p = r(u) u over the unit sphere. With r(u) = R (2 - u_z + c q(u)),
// q = u_x³ - 3 u_x u_y², the height near the north pole is R (1 - ρ⁴/4 + c ρ³ cos 3φ) to
// leading order: the quadratic terms cancel and the cubic one makes a monkey saddle
// (multiplicity 2, three wedges up and three down) — the paper's Figure 13(a) situation.
class MonkeySaddleShape final : public AnalyticShape {
 public:
  MonkeySaddleShape() {
    Random rng(12345);
    max_ratio_ = 0;
    double sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const Vector3d u = random_direction(rng);
      const double e = element(u);
      max_ratio_ = std::max(max_ratio_, e);
      sum += e;
    }
    area_ = 4 * kPi * sum / n;
    max_ratio_ *= 1.05;
    // Bounds from a dense (θ, φ) grid, padded by more than the grid can miss (spacing
    // 0.3° on a surface of radius at most 3 R: under 0.05 mm of curvature sag).
    bounds_.min = bounds_.max = point(Vector3d(0, 0, 1));
    for (int i = 0; i <= 600; ++i) {
      const double theta = kPi * i / 600;
      for (int j = 0; j < 1200; ++j) {
        const double phi = 2 * kPi * j / 1200;
        const Vector3d q =
            point(Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
        bounds_.min = bounds_.min.cwiseMin(q);
        bounds_.max = bounds_.max.cwiseMax(q);
      }
    }
    bounds_.min.array() -= 0.05;
    bounds_.max.array() += 0.05;
  }
  ShapeKind kind() const override { return ShapeKind::MonkeySaddle; }
  int genus() const override { return 0; }
  double area() const override { return area_; }
  BoundingBox bounds() const override { return bounds_; }
  // First-order distance |F| / |∇F| with F(p) = |p| - r(p / |p|): exact on the surface,
  // accurate to second order near it (all the tests use).
  double distance(const Vector3d& p) const override {
    const Vector3d g = gradient(p);
    return std::abs(implicit(p)) / g.norm();
  }
  void sample_one(Random& rng, Vector3d& p, Vector3d& n) const override {
    Vector3d u;
    do u = random_direction(rng);
    while (rng.uniform() * max_ratio_ > element(u));
    p = point(u);
    n = gradient(p).normalized();
    if (n.dot(u) < 0) n = -n;
  }

 private:
  static Vector3d random_direction(Random& rng) {
    Vector3d u;
    do u = Vector3d(rng.normal(), rng.normal(), rng.normal());
    while (u.norm() < 1e-9);
    return u.normalized();
  }
  double radius(const Vector3d& u) const {
    return R_ * (2 - u.z() + c_ * (u.x() * u.x() * u.x() - 3 * u.x() * u.y() * u.y()));
  }
  Vector3d point(const Vector3d& u) const { return radius(u) * u; }
  double implicit(const Vector3d& p) const { return p.norm() - radius(p.normalized()); }
  // ∇F by central differences of the closed-form F (error ~1e-10: exact for our use).
  Vector3d gradient(const Vector3d& p) const {
    const double e = 1e-6 * std::max(1.0, p.norm());
    Vector3d g;
    for (int k = 0; k < 3; ++k) {
      Vector3d a = p, b = p;
      a[k] += e;
      b[k] -= e;
      g[k] = (implicit(a) - implicit(b)) / (2 * e);
    }
    return g;
  }
  // Area of the surface per unit solid angle at u: |∂p/∂a × ∂p/∂b| for unit tangents a, b.
  double element(const Vector3d& u) const {
    const Vector3d x = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    const Vector3d a = (x - x.dot(u) * u).normalized(), b = u.cross(a);
    const double e = 1e-5;
    const Vector3d pa = (point((u + e * a).normalized()) - point((u - e * a).normalized())) / (2 * e);
    const Vector3d pb = (point((u + e * b).normalized()) - point((u - e * b).normalized())) / (2 * e);
    return pa.cross(pb).norm();
  }

  double R_ = 10.0, c_ = 0.9;
  double area_ = 0, max_ratio_ = 0;
  BoundingBox bounds_;
};

Eigen::Matrix3d rotation_xy(double about_x, double about_y) {
  return (Eigen::AngleAxisd(about_y, Vector3d::UnitY()) * Eigen::AngleAxisd(about_x, Vector3d::UnitX())).matrix();
}

}  // namespace

std::vector<ShapeKind> all_shape_kinds() {
  return {ShapeKind::Sphere,      ShapeKind::TorusFlat,   ShapeKind::TorusStanding,
          ShapeKind::TorusTilted, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube,
          ShapeKind::Box,         ShapeKind::BoxWithHole, ShapeKind::MonkeySaddle};
}

std::string shape_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::TorusFlat:
      return "torus-flat";
    case ShapeKind::TorusStanding:
      return "torus-standing";
    case ShapeKind::TorusTilted:
      return "torus-tilted";
    case ShapeKind::DoubleTorus:
      return "double-torus";
    case ShapeKind::TrefoilTube:
      return "trefoil";
    case ShapeKind::Box:
      return "box";
    case ShapeKind::BoxWithHole:
      return "box-hole";
    case ShapeKind::MonkeySaddle:
      return "monkey-saddle";
  }
  return "unknown";
}

std::optional<ShapeKind> parse_shape_kind(const std::string& name) {
  for (ShapeKind k : all_shape_kinds())
    if (shape_name(k) == name) return k;
  return std::nullopt;
}

std::unique_ptr<AnalyticShape> make_shape(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere:
      return std::make_unique<Sphere>();
    case ShapeKind::TorusFlat:
      return std::make_unique<Torus>(kind, Eigen::Matrix3d::Identity());
    case ShapeKind::TorusStanding:
      return std::make_unique<Torus>(kind, rotation_xy(0.0, kPi / 2));
    case ShapeKind::TorusTilted:
      return std::make_unique<Torus>(kind, rotation_xy(0.5, 0.3));
    case ShapeKind::DoubleTorus:
      return std::make_unique<DoubleTorus>();
    case ShapeKind::TrefoilTube:
      return std::make_unique<TrefoilTube>();
    case ShapeKind::Box:
      return std::make_unique<Box>();
    case ShapeKind::BoxWithHole:
      return std::make_unique<BoxWithHole>();
    case ShapeKind::MonkeySaddle:
      return std::make_unique<MonkeySaddleShape>();
  }
  return nullptr;
}

PointCloud sample_shape(const AnalyticShape& shape, std::size_t n, double noise_sigma, Random& rng) {
  PointCloud cloud;
  cloud.points.resize(n);
  cloud.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    shape.sample_one(rng, cloud.points[i], cloud.normals[i]);
    if (noise_sigma > 0) cloud.points[i] += noise_sigma * Vector3d(rng.normal(), rng.normal(), rng.normal());
  }
  return cloud;
}

}  // namespace mlslice
