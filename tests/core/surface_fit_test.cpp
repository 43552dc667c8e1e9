#include "core/surface_fit.hpp"

#include <catch2/catch.hpp>

#include "core/noise_estimate.hpp"
#include "support/fixtures.hpp"

using namespace mlslice;

TEST_CASE("the fit spread sees what the surface rounds: a clean box's edges, not a clean torus", "[noise]") {
  const auto box = test::sampled_surface(ShapeKind::Box, 20000);
  const auto torus = test::sampled_surface(ShapeKind::TorusStanding, 20000);
  const SurfaceFit b = measure_surface_fit(*box.surface), t = measure_surface_fit(*torus.surface);
  CHECK(b.samples > 1900);
  CHECK(t.samples > 1900);
  CAPTURE(b.spread, t.spread, estimate_noise(*box.surface).sigma);
  // Neither is noisy; the box's spread comes from its sharp edges, rounded over about h.
  CHECK(estimate_noise(*box.surface).sigma < 1e-6);
  CHECK(b.spread > 3.0 * t.spread);
}

TEST_CASE("the fit spread grows with the noise", "[noise]") {
  const auto s = test::sampled_surface(ShapeKind::TorusStanding, 20000, 0.2, 7, 1.5);
  const SurfaceFit f = measure_surface_fit(*s.surface);
  CHECK(f.spread == Approx(0.2).epsilon(0.2));
  CHECK(f.mean > 0);  // the MLS shrinkage: the samples lie outside the surface
}
