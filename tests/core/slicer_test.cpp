// Slicing the clean analytic shapes: on every layer the number of closed contours equals
// ζ(z) and the exact analytic slice, contours are oriented by their nesting, simple, and
// close to the true surface.
#include "core/slicer.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <memory>

#include "support/exact_slices.hpp"
#include "support/fixtures.hpp"
#include "support/segments.hpp"

using namespace mlslice;

namespace {

bool simple(const SliceContour& c) {
  const std::size_t n = c.points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (test::segments_cross(c.points[i], c.points[(i + 1) % n], c.points[j], c.points[(j + 1) % n])) return false;
    }
  return true;
}

std::vector<Layer> slice_fixture(const test::SampledSurface& s, const MorseAnalysis& a, double step) {
  const BoundingBox b = s.shape->bounds();
  std::vector<double> z = layer_heights(b.min.z(), b.max.z(), step, b.min.z());
  // Planes exactly at the critical heights too (saddles, flat faces, circles of extrema).
  for (const CriticalPoint& e : a.entities.entities) z.push_back(e.height);
  SliceOptions o;
  o.march.chord_tol = 0.02;
  return slice_layers(*s.surface, a, HeightFunction{}, z, o);
}

// A fixture sampled (20k points), analysed and sliced every `step` mm plus its critical
// heights. Built in place and held by pointer: the surface refers to the cloud, which
// must not move.
struct SlicedShape {
  SlicedShape(ShapeKind kind, double step) : s(test::sampled_surface(kind, 20000)) {
    a = analyse_morse(*s.surface, MorseOptions{});
    REQUIRE(a.failures.empty());
    layers = slice_fixture(s, a, step);
  }
  test::SampledSurface s;
  MorseAnalysis a;
  std::vector<Layer> layers;
};

std::unique_ptr<SlicedShape> slice_shape(ShapeKind kind, double step) {
  return std::make_unique<SlicedShape>(kind, step);
}

bool used_region_boundary(const Layer& l) {
  for (const auto& w : l.warnings)
    if (w.find("its boundary is used") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("smooth shapes: every layer has the exact number of contours, ζ(z) agrees", "[slice]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::TorusStanding, ShapeKind::DoubleTorus);
  CAPTURE(shape_name(kind));
  const auto sliced = slice_shape(kind, 0.5);
  const test::SampledSurface& s = sliced->s;
  const MorseAnalysis& a = sliced->a;
  const std::vector<Layer>& layers = sliced->layers;
  for (const Layer& l : layers) {
    CAPTURE(l.z, l.z_sliced, l.warnings);
    CHECK(static_cast<int>(l.contours.size()) == l.zeta);
    CHECK(l.status != LayerStatus::Mismatch);
    // The exact slice, away from the critical heights (the MLS moves them by ~κ h²).
    bool near_critical = false;
    for (const CriticalPoint& e : a.entities.entities) near_critical |= std::abs(e.height - l.z) < 0.3;
    if (!near_critical) CHECK(static_cast<int>(l.contours.size()) == test::exact_contours(kind, l.z));
    for (const SliceContour& c : l.contours) {
      CHECK(c.outer == (c.area > 0));  // outer counter-clockwise, holes clockwise
      // Chord tolerance plus the MLS bias, about κ h² (mls-surface.md). A plane through a
      // degenerate entity takes the entity's boundary contour, found up to 4 δ away in
      // height: not checked here.
      if (used_region_boundary(l)) continue;
      for (const auto& p : c.points)
        REQUIRE(s.shape->distance(Eigen::Vector3d(p.x(), p.y(), l.z_sliced)) < 0.02 + 0.5 * s.h * s.h);
    }
  }
  // Simple (no self-intersection), on a few layers.
  for (std::size_t k = 0; k < layers.size(); k += 7)
    for (const SliceContour& c : layers[k].contours) CHECK(simple(c));
}

TEST_CASE("the tilted torus and the monkey saddle: every layer has ζ(z) contours", "[slice]") {
  // No exact slice count is coded for these two (tests/support/exact_slices.hpp); ζ(z),
  // itself checked against the analytic critical points in reeb_graph_test.cpp, is the
  // reference, planes at their critical heights included.
  const auto kind = GENERATE(ShapeKind::TorusTilted, ShapeKind::MonkeySaddle);
  CAPTURE(shape_name(kind));
  const auto sliced = slice_shape(kind, 0.5);
  const std::vector<Layer>& layers = sliced->layers;
  for (const Layer& l : layers) {
    CAPTURE(l.z, l.z_sliced, l.warnings);
    CHECK(static_cast<int>(l.contours.size()) == l.zeta);
    for (const SliceContour& c : l.contours) CHECK(c.outer == (c.area > 0));
  }
  for (std::size_t k = 0; k < layers.size(); k += 5)
    for (const SliceContour& c : layers[k].contours) CHECK(simple(c));
}

TEST_CASE("sharp-edged shapes: a layer whose count differs from ζ(z) is never silent", "[slice]") {
  // Next to the boxes' sharp vertical edges the MLS zero set breaks (docs/slicing.md); the
  // pieces are closed across the gap. Any layer that still differed would have to be
  // reported: the guarantee check, never a silent mismatch.
  const auto kind = GENERATE(ShapeKind::Box, ShapeKind::BoxWithHole);
  CAPTURE(shape_name(kind));
  const auto sliced = slice_shape(kind, 0.25);
  const test::SampledSurface& s = sliced->s;
  const std::vector<Layer>& layers = sliced->layers;
  std::size_t mismatches = 0;
  for (const Layer& l : layers) {
    CAPTURE(l.z, l.warnings);
    if (static_cast<int>(l.contours.size()) != l.zeta) {
      ++mismatches;
      CHECK(l.status == LayerStatus::Mismatch);
      CHECK(!l.warnings.empty());
    }
    for (const SliceContour& c : l.contours) {
      if (used_region_boundary(l)) continue;
      // At sharp edges the MLS surface is rounded over about h (measured up to 0.57 h at the
      // boxes' corners).
      for (const auto& p : c.points) REQUIRE(s.shape->distance(Eigen::Vector3d(p.x(), p.y(), l.z_sliced)) < 0.02 + s.h);
    }
  }
  std::printf("%s: %zu of %zu layers mismatched\n", shape_name(kind).c_str(), mismatches, layers.size());
  // Measured 0 of 50 on both since open pieces whose ends meet across the corner gap are
  // closed (docs/slicing.md); before that 1 of 53 on the box.
  CHECK(mismatches == 0);
}

TEST_CASE("layer heights sit at the middle of each layer", "[slice]") {
  const auto z = layer_heights(0.0, 1.0, 0.25, 0.0);
  REQUIRE(z.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(z[static_cast<std::size_t>(k)] == Approx(0.125 + 0.25 * k));
  const auto w = layer_heights(0.0, 1.0, 0.3, -0.2);  // -0.05 is below the surface
  REQUIRE(w.size() == 3);
  CHECK(w[0] == Approx(0.25));
  CHECK(w[2] == Approx(0.85));
}

TEST_CASE("slicing gives the same contours for any thread count", "[slice]") {
  const auto s = test::sampled_surface(ShapeKind::TrefoilTube, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  const auto z = layer_heights(-13, 13, 1.0, -13);
  SliceOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.march.chord_tol = two.march.chord_tol = 0.02;
  const auto l1 = slice_layers(*s.surface, a, HeightFunction{}, z, one);
  const auto l2 = slice_layers(*s.surface, a, HeightFunction{}, z, two);
  REQUIRE(l1.size() == l2.size());
  for (std::size_t k = 0; k < l1.size(); ++k) {
    REQUIRE(l1[k].contours.size() == l2[k].contours.size());
    for (std::size_t c = 0; c < l1[k].contours.size(); ++c)
      REQUIRE(l1[k].contours[c].points == l2[k].contours[c].points);
  }
}

TEST_CASE("the trefoil tube of the paper's Figure 8: a slice through no critical point and one through a saddle",
          "[slice]") {
  const auto s = test::sampled_surface(ShapeKind::TrefoilTube, 20000);
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  const CriticalPoint* saddle = nullptr;
  for (const CriticalPoint& e : a.entities.entities)
    if (e.type == CriticalType::TopSaddle) saddle = &e;
  REQUIRE(saddle != nullptr);
  SliceOptions o;
  o.march.chord_tol = 0.01;
  const auto layers = slice_layers(*s.surface, a, HeightFunction{}, {0.0}, o);
  // z = 0: no critical point; the exact slice has 6 contours (the paper's six seeds).
  CHECK(test::exact_contours(ShapeKind::TrefoilTube, 0.0) == 6);
  CHECK(layers[0].contours.size() == 6);
  CHECK(layers[0].zeta == 6);
  // Exactly through a top saddle (the paper's z = 1.83): sliced through it, the two
  // contours merging there marched up to the saddle and joined at it (Figure 5), as many
  // contours as just below. The lowest of the three top saddles is taken: on the sampled
  // knot they lie within 0.03 mm of each other, and the exact slice just below all three
  // has the six contours.
  for (const CriticalPoint& e : a.entities.entities)
    if (e.type == CriticalType::TopSaddle && e.height < saddle->height) saddle = &e;
  const Layer through = slice_layer(*s.surface, a, HeightFunction{}, saddle->height, o);
  CHECK(through.z_sliced == saddle->height);
  CHECK(through.saddles == 1);
  CHECK(static_cast<int>(through.contours.size()) == through.zeta);
  CHECK(static_cast<int>(through.contours.size()) == test::exact_contours(ShapeKind::TrefoilTube, saddle->height - 0.3));
}

TEST_CASE("an analysis that failed its checks and lost a part: the samples no contour came near are marched",
          "[slice]") {
  // A sphere's analysis with its entities and arcs taken away by hand, as a failed analysis
  // can lose a whole part (Debian's example004 in the corpus: ζ = 0 on 84 of its 100
  // layers): ζ(0) = 0 and the Reeb graph gives no seed.
  auto s = test::sampled_surface(ShapeKind::Sphere, 20000);
  MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  REQUIRE(a.zeta_source == ZetaSource::CriticalPoints);
  a.entities.entities.clear();
  a.reeb.arcs.clear();
  SliceOptions o;
  o.march.chord_tol = 0.02;
  SECTION("failed: the equator is marched from the samples, and the layer certifies nothing") {
    a.failures.push_back("made by hand");
    const Layer l = slice_layer(*s.surface, a, HeightFunction{}, 0.0, o);
    CAPTURE(l.warnings);
    REQUIRE(l.contours.size() == 1);
    CHECK(l.zeta == 0);
    CHECK(l.status == LayerStatus::Mismatch);
    for (const auto& p : l.contours[0].points) CHECK(std::abs(p.norm() - 10.0) < 0.02 + 0.1 * s.h);
    bool named = false;
    for (const auto& w : l.warnings) named |= w.find("1 contour(s) added, marched from") != std::string::npos;
    CHECK(named);
  }
  SECTION("passed: ζ(z) is trusted, and the lost part is reported, not marched") {
    const Layer l = slice_layer(*s.surface, a, HeightFunction{}, 0.0, o);
    CHECK(l.contours.empty());
    CHECK(l.status == LayerStatus::Uncovered);
  }
}

TEST_CASE("with noise a layer within three wanders of an extremum is near_event and farther off ok", "[slice]") {
  // On a noisy sphere the maximum's height is the MLS surface's to Newton's precision, and
  // the noise moves the surface by about its wander: a plane just below it has the MLS
  // surface's small loop, which the scanned part may not have there.
  const BoundingBox b = make_shape(ShapeKind::Sphere)->bounds();
  const auto s = test::noisy_sampled_surface(ShapeKind::Sphere, 20000, 0.01 * (b.max - b.min).maxCoeff());
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  REQUIRE(a.entities.entities.size() == 2);
  const CriticalPoint& top = a.entities.entities.back();
  REQUIRE(top.type == CriticalType::Max);
  REQUIRE(a.zeta_source == ZetaSource::CriticalPoints);  // not the combinatorial surface's events
  REQUIRE(a.noise_wander > kMinEventWander);
  const double band = kEventWanders * a.noise_wander * s.h;
  CAPTURE(a.noise_wander, band);
  SliceOptions o;
  o.march.chord_tol = 0.01;
  const Layer near = slice_layer(*s.surface, a, HeightFunction{}, top.height - 0.5 * band, o);
  CAPTURE(near.warnings);
  CHECK(near.contours.size() == 1);
  CHECK(near.status == LayerStatus::NearEvent);
  const Layer off = slice_layer(*s.surface, a, HeightFunction{}, top.height - 2.0 * band, o);
  CAPTURE(off.warnings);
  CHECK(off.contours.size() == 1);
  CHECK(off.status == LayerStatus::Ok);
  // Clean, the noise estimate's floor is under kMinEventWander: no band at all.
  const auto clean = test::sampled_surface(ShapeKind::Sphere, 20000);
  const MorseAnalysis ca = analyse_morse(*clean.surface, MorseOptions{});
  CHECK(ca.noise_wander < kMinEventWander);
}
