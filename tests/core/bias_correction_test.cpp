// The MLS-bias correction: the offset it estimates on a sphere is the known shrinkage
// h²/2r, and slicing with it brings the contours onto the sampled surface.
#include "core/bias_correction.hpp"

#include <catch2/catch.hpp>
#include <cstdio>

#include "core/mls_projection.hpp"
#include "core/slicer.hpp"
#include "support/exact_slices.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

TEST_CASE("on a sphere the estimated offset is the MLS shrinkage h²/2r", "[bias]") {
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000);  // r = 10
  const double expected = s.h * s.h / 20.0;                        // h² / 2r
  Random rng(3);
  double shrink_sum = 0.0, residual_sum = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Projection p = project_to_surface(*s.surface, 10.0 * dir);
    REQUIRE(p.status == ProjectionStatus::Converged);
    const BiasEstimate b = mls_bias(*s.surface, p.point);
    REQUIRE(b.status == BiasStatus::Ok);
    // ∇g points outward or inward: compare the corrected radius.
    const double corrected = (p.point + b.offset * b.normal).norm();
    CAPTURE(k, b.offset, expected);
    // Per point within half of h²/2r: random sampling makes both the true local shrinkage
    // and the moments fluctuate by about a third (measured).
    CHECK(std::abs(std::abs(b.offset) - expected) < 0.5 * expected);
    shrink_sum += 10.0 - p.point.norm();
    residual_sum += std::abs(corrected - 10.0);
  }
  // On average the correction removes more than 80 % of the shrinkage.
  CHECK(shrink_sum / 200 == Approx(expected).epsilon(0.25));
  CHECK(residual_sum < 0.2 * shrink_sum);
}

namespace {

struct Accuracy {
  double max = 0, mean = 0;
  // Layers that took a degenerate entity's boundary as their contour (a plane inside the
  // flat band of a noisy top, docs/slicing.md): their worst vertex, kept apart.
  std::size_t region_layers = 0;
  double region_max = 0;
  std::size_t mismatches = 0;     // layers whose count differs from ζ(z)
  std::size_t wrong_topology = 0;  // layers away from critical heights whose count differs from the exact slice
};

Accuracy slice_accuracy(const test::SampledSurface& s, bool correct) {
  const MorseAnalysis a = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE(a.failures.empty());
  const BoundingBox b = s.shape->bounds();
  const double step = (b.max.z() - b.min.z()) / 40.0;
  SliceOptions o;
  o.bias_correction = correct;
  const std::vector<Layer> layers =
      slice_layers(*s.surface, a, HeightFunction{}, layer_heights(b.min.z(), b.max.z(), step, b.min.z()), o);
  Accuracy acc;
  std::size_t n = 0;
  for (const Layer& l : layers) {
    if (static_cast<int>(l.contours.size()) != l.zeta) ++acc.mismatches;
    // The exact analytic slice, away from the true critical heights (the MLS and the noise
    // move them by up to about h).
    bool near_critical = false;
    for (const CriticalPoint& e : a.entities.entities) near_critical |= std::abs(e.height - l.z) < s.h;
    const int exact = test::exact_contours(s.shape->kind(), l.z);  // -1: none coded (tilted torus, monkey saddle)
    if (!near_critical && exact >= 0 && static_cast<int>(l.contours.size()) != exact) ++acc.wrong_topology;
    bool region = false;
    for (const auto& w : l.warnings) region |= w.find("its boundary is used") != std::string::npos;
    acc.region_layers += region;
    for (const SliceContour& c : l.contours)
      for (const auto& p : c.points) {
        const double d = s.shape->distance(Eigen::Vector3d(p.x(), p.y(), l.z_sliced));
        if (region) {
          acc.region_max = std::max(acc.region_max, d);
          continue;
        }
        acc.max = std::max(acc.max, d);
        acc.mean += d;
        ++n;
      }
  }
  acc.mean /= static_cast<double>(std::max<std::size_t>(n, 1));
  return acc;
}

}  // namespace

TEST_CASE("slices with the bias correction lie within σ of the true surface", "[bias][accuracy]") {
  // Every smooth shape of the sampler; the sharp-edged boxes are the next test case.
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusStanding, ShapeKind::DoubleTorus, ShapeKind::TrefoilTube,
                             ShapeKind::TorusFlat, ShapeKind::TorusTilted, ShapeKind::MonkeySaddle);
  const double noise_fraction = GENERATE(0.0, 0.005, 0.01);
  const auto shape = make_shape(kind);
  const BoundingBox b = shape->bounds();
  const double size = (b.max - b.min).maxCoeff();
  const double sigma = noise_fraction * size;
  // The command line's automatic h: 2 x spacing, 3 x the measured spacing of noisy input
  // (apps/input_options.hpp).
  // The trefoil as in the paper (90,000 points on its knot): at 20k points its tube
  // radius is only 1.6-2.3 h on noisy samples, and the worst vertex is 1.1-1.2 σ off
  // (docs/slicing.md).
  const std::size_t n = kind == ShapeKind::TrefoilTube ? 90000 : 20000;
  const auto s = sigma > 0 ? test::noisy_sampled_surface(kind, n, sigma) : test::sampled_surface(kind, n);
  const Accuracy raw = slice_accuracy(s, false);
  const Accuracy cor = slice_accuracy(s, true);
  const double diag = (b.max - b.min).norm();
  std::printf(
      "%-16s sigma %.3f h %.3f | zero set max %.4f mean %.4f | corrected max %.4f mean %.4f (%.3f sigma, %.3f %% "
      "diag)",
      shape_name(kind).c_str(), sigma, s.h, raw.max, raw.mean, cor.max, cor.mean, sigma > 0 ? cor.max / sigma : 0.0,
      100.0 * cor.max / diag);
  if (cor.region_layers > 0) std::printf(" | %zu region layer(s) max %.4f", cor.region_layers, cor.region_max);
  std::printf("\n");
  CHECK(cor.mismatches == 0);
  CHECK(cor.wrong_topology == 0);
  CHECK(cor.mean < raw.mean);
  if (sigma > 0) CHECK(cor.max < sigma);         // the paper's figure for its knot
  if (sigma == 0) CHECK(cor.max < 1e-3 * diag);  // the project's figure for clean scans
  // Loosened, with its reason: a plane inside the flat band of a noisy degenerate top (the
  // flat torus 0.1 mm below its top circle) takes the region's boundary contour from up to
  // 4 δ below (docs/slicing.md), where the slice is wider; measured 0.79 mm at σ 0.14
  // (0.8 h), 0.92 mm at σ 0.28 (0.77 h).
  CHECK(cor.region_max < s.h);
}

TEST_CASE("boxes: the sharp edges are rounded over about h, the mean stays below σ", "[bias][accuracy]") {
  const auto kind = GENERATE(ShapeKind::Box, ShapeKind::BoxWithHole);
  const double noise_fraction = GENERATE(0.0, 0.005, 0.01);
  const auto shape = make_shape(kind);
  const BoundingBox b = shape->bounds();
  const double sigma = noise_fraction * (b.max - b.min).maxCoeff();
  const double diag = (b.max - b.min).norm();
  const auto s = sigma > 0 ? test::noisy_sampled_surface(kind, 20000, sigma) : test::sampled_surface(kind, 20000);
  const Accuracy cor = slice_accuracy(s, true);
  std::printf("%-16s sigma %.3f h %.3f | corrected max %.4f (%.2f h) mean %.4f (%.3f %% diag)\n",
              shape_name(kind).c_str(), sigma, s.h, cor.max, cor.max / s.h, cor.mean, 100.0 * cor.mean / diag);
  CHECK(cor.mismatches == 0);
  CHECK(cor.wrong_topology == 0);
  // The MLS surface rounds a sharp edge over about h and bulges at convex vertical corners
  // (docs/slicing.md; the bias correction fades out there): the worst vertex is bounded by
  // h, not by σ; measured 0.38-0.75 mm = 0.48-0.83 h.
  CHECK(cor.max < s.h);
  CHECK(cor.mean < std::max(sigma, 1e-3 * diag));
}
