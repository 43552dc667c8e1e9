// Integral lines of the height function on sampled analytic surfaces.
#include "core/integral_line.hpp"

#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace mlslice;

TEST_CASE("an ascending line from beside a sphere's top ends at the top within a bounded number of steps",
          "[integral_line]") {
  // Started 0.5 h (arc length) below the north pole, the line reaches the maximum before
  // the Flat tests apply (they wait for 2 h of length, for lines leaving a saddle), and
  // circles round it until they do: 129 points (measured), ending Flat. (It does not
  // stall: the rule for lines the projection holds in place, integral_line.cpp, is
  // measured on the corpus only.)
  const auto s = test::sampled_surface(ShapeKind::Sphere, 20000, 0.0, 3);
  const HeightFunction f;
  const double r = 10.0, angle = 0.5 * s.h / r;
  const Eigen::Vector3d start(r * std::sin(angle), 0.0, r * std::cos(angle));
  const IntegralLine line = trace_integral_line(*s.surface, f, start, true);
  CAPTURE(line.points.size(), static_cast<int>(line.end));
  REQUIRE_FALSE(line.points.empty());
  CHECK((line.end == LineEnd::Flat || line.end == LineEnd::Stalled));
  CHECK((line.points.back() - Eigen::Vector3d(0, 0, r)).norm() < 0.25 * s.h);
  CHECK(line.points.size() < 200);
}
