// Planes exactly through saddles (paper Figure 5): the sub-contours are merged at the
// saddle into loops that touch there; their number is the exact count just below a top
// saddle and just above a bottom one, and each is simple, closed and oriented.
#include "core/saddle_contours.hpp"

#include <catch2/catch.hpp>
#include <memory>

#include "core/morse_analysis.hpp"
#include "core/signed_area.hpp"
#include "core/slicer.hpp"
#include "support/exact_slices.hpp"
#include "support/fixtures.hpp"
#include "support/segments.hpp"

using namespace mlslice;

namespace {

// Proper crossings between any two edges of the layer (touching at a shared vertex is not
// one): loops through a saddle share that vertex and must not cross anywhere.
int crossings(const Layer& l) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  for (const SliceContour& c : l.contours)
    for (std::size_t i = 0; i < c.points.size(); ++i)
      edges.emplace_back(c.points[i], c.points[(i + 1) % c.points.size()]);
  int n = 0;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j)
      n += test::segments_cross(edges[i].first, edges[i].second, edges[j].first, edges[j].second);
  return n;
}

bool has_vertex(const SliceContour& c, const Eigen::Vector2d& p, double tol) {
  for (const Eigen::Vector2d& q : c.points)
    if ((q - p).norm() < tol) return true;
  return false;
}

// A fixture sampled (20k points) and analysed, built in place: the surface refers to the
// cloud, which must not move.
struct Analysed {
  explicit Analysed(ShapeKind kind) : s(test::sampled_surface(kind, 20000)) {
    a = analyse_morse(*s.surface, MorseOptions{});
    REQUIRE(a.failures.empty());
    o.march.chord_tol = 0.01;
  }
  Layer slice(double z) const { return slice_layer(*s.surface, a, HeightFunction{}, z, o); }
  test::SampledSurface s;
  MorseAnalysis a;
  SliceOptions o;
};

}  // namespace

TEST_CASE("a plane through a saddle: loops merged at the saddle, as many as just below a top saddle or above a "
          "bottom one",
          "[slice][saddle]") {
  const auto kind = GENERATE(ShapeKind::TorusStanding, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const auto fixture = std::make_unique<Analysed>(kind);
  const test::SampledSurface& s = fixture->s;
  const MorseAnalysis& a = fixture->a;
  int saddles = 0;
  for (const CriticalPoint& e : a.entities.entities) {
    if (!is_ordinary_saddle(e)) continue;
    ++saddles;
    CAPTURE(to_string(e.type), e.height);
    const Layer l = fixture->slice(e.height);
    CAPTURE(l.warnings);
    // Sliced through the saddle itself, not moved off it.
    CHECK(l.z_sliced == e.height);
    CHECK(l.saddles >= 1);
    CHECK(l.status == LayerStatus::Ok);
    CHECK(static_cast<int>(l.contours.size()) == l.zeta);
    // The exact slice 0.3 mm below the saddle, plus one for a bottom saddle (the loops just
    // above it). The trefoil's three saddles of a kind lie within 0.03 mm of each other
    // (at one height on the exact knot): the exact slice is taken below all three, and
    // those below this one change it by Table 2.
    double lowest = e.height;
    for (const CriticalPoint& o2 : a.entities.entities)
      if (std::abs(o2.height - e.height) < 0.3) lowest = std::min(lowest, o2.height);
    int expected = test::exact_contours(kind, lowest - 0.3) + (e.type == CriticalType::BottomSaddle ? 1 : 0);
    for (const CriticalPoint& o2 : a.entities.entities)
      if (std::abs(o2.height - e.height) < 0.3 && o2.height < e.height) expected += o2.delta_contours;
    CHECK(static_cast<int>(l.contours.size()) == expected);
    // Two of the loops run through the saddle point; no two edges cross.
    const Eigen::Vector2d at(e.position.x(), e.position.y());
    int through = 0;
    for (const SliceContour& c : l.contours) through += has_vertex(c, at, 1e-3);
    CHECK(through == 2);
    CHECK(crossings(l) == 0);
    for (const SliceContour& c : l.contours) {
      CHECK(c.outer == (c.area > 0));
      // Chord tolerance plus the MLS bias (as in slicer_test.cpp).
      for (const Eigen::Vector2d& p : c.points)
        CHECK(s.shape->distance(Eigen::Vector3d(p.x(), p.y(), l.z_sliced)) < 0.01 + 0.5 * s.h * s.h);
    }
  }
  CHECK(saddles >= 2);
}

TEST_CASE("march_through_saddles: the standing torus's hole top is one saddle, two loops of material touching there",
          "[slice][saddle]") {
  const auto s = test::sampled_surface(ShapeKind::TorusStanding, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  const CriticalPoint* top = nullptr;
  for (const CriticalPoint& e : a.entities.entities)
    if (e.type == CriticalType::TopSaddle) top = &e;
  REQUIRE(top != nullptr);
  const SlicePlane plane(HeightFunction{}, top->height);
  const SaddleContours sc = march_through_saddles(*s.surface, plane, {{top->position, top->normal, true}}, MarchOptions{});
  CAPTURE(sc.failure);
  REQUIRE(sc.ok);
  REQUIRE(sc.loops.size() == 2);
  REQUIRE(sc.pinch.size() == 1);
  CHECK(sc.radius == Approx(0.25 * s.h));
  for (const Contour& c : sc.loops) {
    CHECK(c.status == ContourStatus::Closed);
    // Counter-clockwise seen from above: each loop bounds a cross-section of the ring.
    std::vector<Eigen::Vector2d> flat;
    for (const Eigen::Vector3d& p : c.points) flat.emplace_back(p.x(), p.y());
    CHECK(signed_area(flat) > 0);
    // The saddle is one of its vertices, the last one.
    CHECK((c.points.back() - top->position).norm() < 1e-9);
  }
  // A bottom saddle's loops are those just above it: asking for the wrong type pairs the
  // other two sectors, which gives one loop through the saddle twice, or fails.
  const SaddleContours wrong =
      march_through_saddles(*s.surface, plane, {{top->position, top->normal, false}}, MarchOptions{});
  CHECK((!wrong.ok || wrong.loops.size() == 1));
}

TEST_CASE("planes just off a saddle (2e-3 h to 0.05 h): ζ contours at once, none crossing another", "[slice][saddle]") {
  const auto kind = GENERATE(ShapeKind::TorusStanding, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const auto fixture = std::make_unique<Analysed>(kind);
  const test::SampledSurface& s = fixture->s;
  const MorseAnalysis& a = fixture->a;
  for (const CriticalPoint& e : a.entities.entities) {
    if (!is_ordinary_saddle(e)) continue;
    for (double off : {-0.05, -0.01, -0.002, 0.002, 0.01, 0.05}) {
      const double z = e.height + off * s.h;
      CAPTURE(to_string(e.type), e.height, off);
      const Layer l = fixture->slice(z);
      CAPTURE(l.warnings);
      // Moved only onto another saddle within 1e-3 h (the trefoil's are 0.004-0.008 mm apart).
      CHECK(std::abs(l.z_sliced - z) < 2e-3 * s.h);
      CHECK(static_cast<int>(l.contours.size()) == l.zeta);
      CHECK(l.status == LayerStatus::Ok);  // no recovery needed
      CHECK(crossings(l) == 0);
      for (const SliceContour& c : l.contours) CHECK(c.outer == (c.area > 0));
    }
  }
}

TEST_CASE("planes just inside an extremum (2e-3 h to 0.05 h): the small loop is found", "[slice][saddle]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusStanding, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const auto fixture = std::make_unique<Analysed>(kind);
  const test::SampledSurface& s = fixture->s;
  const MorseAnalysis& a = fixture->a;
  for (const CriticalPoint& e : a.entities.entities) {
    if (e.degenerate || (e.type != CriticalType::Max && e.type != CriticalType::Min)) continue;
    for (double off : {0.002, 0.01, 0.05}) {
      const double z = e.height + (e.type == CriticalType::Max ? -off : off) * s.h;
      CAPTURE(to_string(e.type), e.height, off);
      const Layer l = fixture->slice(z);
      CAPTURE(l.warnings);
      CHECK(static_cast<int>(l.contours.size()) == l.zeta);
      CHECK(l.status == LayerStatus::Ok);
      CHECK(crossings(l) == 0);
    }
  }
}

TEST_CASE("noisy scans (1 % of the size): planes through every saddle are sliced through it, status ok",
          "[slice][saddle]") {
  const auto kind = GENERATE(ShapeKind::TorusStanding, ShapeKind::TorusTilted, ShapeKind::DoubleTorus,
                             ShapeKind::TrefoilTube);
  CAPTURE(shape_name(kind));
  const BoundingBox b = make_shape(kind)->bounds();
  const auto s = test::noisy_sampled_surface(kind, 20000, 0.01 * (b.max - b.min).maxCoeff());
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  SliceOptions o;
  o.march.chord_tol = 0.01;
  int saddles = 0;
  for (const CriticalPoint& e : a.entities.entities) {
    if (!is_ordinary_saddle(e)) continue;
    ++saddles;
    CAPTURE(to_string(e.type), e.height);
    const Layer l = slice_layer(*s.surface, a, HeightFunction{}, e.height, o);
    CAPTURE(l.warnings);
    CHECK(l.saddles >= 1);
    CHECK(l.status == LayerStatus::Ok);
    CHECK(static_cast<int>(l.contours.size()) == l.zeta);
    CHECK(crossings(l) == 0);
  }
  CHECK(saddles >= 2);
}
