#include "core/noise_estimate.hpp"

#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace mlslice;

TEST_CASE("the noise estimate recovers the sampling noise", "[noise]") {
  const double sigma = GENERATE(0.05, 0.1, 0.2);
  CAPTURE(sigma);
  // h = 3 x spacing, the automatic h for noisy scans.
  const auto s = test::sampled_surface(ShapeKind::TorusStanding, 20000, sigma, 7, 1.5);
  const NoiseEstimate e = estimate_noise(*s.surface);
  CHECK(e.samples > 1900);
  // Isotropic noise of standard deviation σ moves a sample by σ along the normal on average.
  CHECK(e.sigma == Approx(sigma).epsilon(0.15));
}

TEST_CASE("a clean sample has almost no noise", "[noise]") {
  const auto s = test::sampled_surface(ShapeKind::TrefoilTube, 20000);
  const NoiseEstimate e = estimate_noise(*s.surface);
  CHECK(e.sigma < 0.1 * test::nominal_spacing(*s.shape, 20000));
  CHECK(e.mean > 0);  // the MLS shrinkage: the samples lie outside the surface
}

TEST_CASE("the noise estimate does not take a box's sharp edges for noise", "[noise]") {
  const double sigma = GENERATE(0.0, 0.1);
  CAPTURE(sigma);
  const auto s = test::sampled_surface(ShapeKind::Box, 20000, sigma);
  const NoiseEstimate e = estimate_noise(*s.surface);
  CHECK(e.samples > 1900);
  if (sigma == 0.0)
    CHECK(e.sigma < 1e-6);  // flat faces: every same-side plane passes through its samples
  else
    CHECK(e.sigma == Approx(sigma).epsilon(0.15));
}
