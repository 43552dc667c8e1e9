// How analyse_morse reconciles its two topologies (settle_topology), on results made by
// hand: which source wins, and what is a failed check; and its two routes
// (TopologyRoute) on sampled analytic shapes.
#include "core/morse_analysis.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

// A combinatorial surface of one counted component of genus `genus`, closed unless
// boundary edges are given.
std::shared_ptr<const CombinatorialAnalysis> closed_surface(int genus, std::size_t boundary_edges = 0) {
  auto c = std::make_shared<CombinatorialAnalysis>();
  c->surface.status = CombinatorialStatus::Ok;
  SurfaceComponent k;
  k.euler = 2 - 2 * genus;
  k.genus = genus;
  c->topology.components = {k};
  c->topology.euler = k.euler;
  c->topology.genus = genus;
  c->topology.counted = 1;
  c->topology.boundary_edges = boundary_edges;
  return c;
}

MorseAnalysis passing_points(int genus, int components, std::size_t sample_parts) {
  MorseAnalysis a;
  a.genus = genus;
  a.components = components;
  a.euler_characteristic = 2 * components - 2 * genus;
  a.sample_parts = sample_parts;
  return a;
}

// `a` settled against the combinatorial surface `c`.
MorseAnalysis settled(MorseAnalysis a, std::shared_ptr<const CombinatorialAnalysis> c) {
  a.combinatorial = std::move(c);
  settle_topology(a);
  return a;
}

}  // namespace

TEST_CASE("critical points that pass their checks and agree stay the analysis's", "[morse][settle]") {
  const MorseAnalysis a = settled(passing_points(1, 1, 1), closed_surface(1));
  CHECK(a.failures.empty());
  CHECK(a.zeta_source == ZetaSource::CriticalPoints);
}

TEST_CASE("critical points that pass but miscount the parts the samples form give way", "[morse][settle]") {
  // Measured once on the corpus stairs: every check held with 3 components for 1.
  const MorseAnalysis a = settled(passing_points(1, 3, 1), closed_surface(1));
  CHECK(a.failures.empty());
  CHECK(a.zeta_source == ZetaSource::CombinatorialSurface);
  CHECK(a.components == 1);
  CHECK(a.genus == 1);
  REQUIRE(a.warnings.size() == 1);
  CHECK(a.warnings[0] == "critical points: the critical points give 3 component(s), the samples form 1 part(s)");
}

TEST_CASE("a genus the two analyses disagree on, with no referee, is a failed check", "[morse][settle]") {
  const MorseAnalysis a = settled(passing_points(2, 1, 1), closed_surface(1));
  REQUIRE(a.failures.size() == 1);
  CHECK(a.failures[0] == "the critical points give genus 2 and 1 component(s), the combinatorial surface genus 1 and 1");
  CHECK(a.zeta_source == ZetaSource::CriticalPoints);
}

TEST_CASE("a combinatorial surface that fails its own checks referees nothing", "[morse][settle]") {
  // Debian's LetterBlock at 100k points: the critical points pass with genus 0 (the mesh's),
  // the surface has area far from the samples and pockets at the wedges of its "M" and
  // genus 4. The critical points stay the analysis's; the surface's failures and the
  // disagreement are warnings ("no referee: ...").
  auto c = std::const_pointer_cast<CombinatorialAnalysis>(closed_surface(4));
  c->surface.h = 2.0;
  c->topology.far_area = 12.0;
  c->topology.far_at = Eigen::Vector3d(1, 2, 3);
  MorseAnalysis points = passing_points(0, 1, 1);
  points.pocket_area = 100.0;
  points.pocket_at = Eigen::Vector3d(4, 5, 6);
  const MorseAnalysis a = settled(points, c);
  CHECK(a.failures.empty());
  CHECK(a.zeta_source == ZetaSource::CriticalPoints);
  CHECK(a.genus == 0);
  CHECK(a.warnings == std::vector<std::string>{
                          "no referee: the combinatorial surface has 12 mm² farther than 1 h "
                          "from every sample (more than 8 mm²), around (1, 2, 3)",
                          "no referee: the combinatorial surface has 100 mm² that is no part "
                          "of the MLS surface (pockets of g inside walls thinner than the kernel, more than 80 mm²), "
                          "around (4, 5, 6): its genus counts their handles",
                          "no referee: the critical points give genus 0 and 1 component(s), "
                          "the combinatorial surface genus 4 and 1"});
  // Where the two agree, the surface's failures stand: both can count the same false
  // handles.
  MorseAnalysis agreeing = passing_points(4, 1, 1);
  agreeing.pocket_area = 100.0;
  const MorseAnalysis b = settled(agreeing, c);
  REQUIRE(b.failures.size() == 2);
  CHECK(b.failures[0] ==
        "the combinatorial surface has 12 mm² farther than 1 h from every sample (more than 8 mm²), around (1, 2, 3)");
  CHECK(b.failures[1].rfind("the combinatorial surface has 100 mm² that is no part of the MLS surface", 0) == 0);
  CHECK(b.warnings.empty());
}

TEST_CASE("an open combinatorial surface leaves the critical points' failures standing", "[morse][settle]") {
  MorseAnalysis a = passing_points(1, 1, 1);
  a.failures.push_back("the Euler identity fails");
  a = settled(a, closed_surface(1, 12));
  REQUIRE(a.failures.size() == 2);
  CHECK(a.failures[1] == "the combinatorial surface is not closed (12 boundary edges)");
  CHECK(a.zeta_source == ZetaSource::CriticalPoints);
}

TEST_CASE("a combinatorial surface with area far from every sample is a failed check", "[morse][settle]") {
  // The critical points fail, and the closed surface would take over unless too much of it
  // lies farther than h from the samples (what the heat sink's blade and LetterBlock showed).
  auto settle_with_far_area = [](double far_area) {
    MorseAnalysis a = passing_points(1, 1, 1);
    a.failures.push_back("the Euler identity fails");
    auto c = std::make_shared<CombinatorialAnalysis>();
    c->surface.status = CombinatorialStatus::Ok;
    c->surface.h = 2.0;
    c->topology.components = {SurfaceComponent{}};
    c->topology.components[0].euler = 0;
    c->topology.components[0].genus = 1;
    c->topology.genus = 1;
    c->topology.counted = 1;
    c->topology.far_area = far_area;
    c->topology.far_at = Eigen::Vector3d(1, 2, 3);
    return settled(a, c);
  };
  const MorseAnalysis far = settle_with_far_area(12.0);
  REQUIRE(far.failures.size() == 2);
  CHECK(far.failures[1] ==
        "the combinatorial surface has 12 mm² farther than 1 h from every sample (more than 8 mm²), around (1, 2, 3)");
  CHECK(far.zeta_source == ZetaSource::CriticalPoints);
  // At 2 h² (8 mm² here) or less it is the surface's, and the failure becomes a warning.
  const MorseAnalysis near = settle_with_far_area(8.0);
  CHECK(near.failures.empty());
  CHECK(near.zeta_source == ZetaSource::CombinatorialSurface);
  CHECK(near.warnings == std::vector<std::string>{"critical points: the Euler identity fails"});
}

TEST_CASE("analysis with the combinatorial surface first: its topology, no critical points, the height range",
          "[combinatorial][morse]") {
  const auto kind = GENERATE(ShapeKind::Sphere, ShapeKind::TorusFlat, ShapeKind::DoubleTorus, ShapeKind::BoxWithHole);
  CAPTURE(shape_name(kind));
  const auto s = test::sampled_surface(kind, 20000);
  MorseOptions o;
  o.route = TopologyRoute::CombinatorialFirst;
  const MorseAnalysis a = analyse_morse(*s.surface, o);
  CHECK(a.failures.empty());
  CHECK(a.zeta_source == ZetaSource::CombinatorialSurface);
  CHECK(a.genus == s.shape->genus());
  CHECK(a.components == 1);
  CHECK_FALSE(a.critical_points_computed);
  CHECK(a.entities.entities.empty());
  CHECK(a.reeb.arcs.empty());
  bool traced = false;
  for (const auto& stage : a.timing) traced |= stage.first == "integral_lines" || stage.first == "entities";
  CHECK_FALSE(traced);
  // The range is the combinatorial surface's, within a grid cell (and on the box the h over
  // which the MLS zero set rounds its faces' edges) of the shape's.
  const HeightRange r = surface_height_range(a);
  REQUIRE(r.valid);
  const BoundingBox b = s.shape->bounds();
  const double tol = a.combinatorial->surface.cell + s.h;
  CHECK(std::abs(r.low - b.min.z()) < tol);
  CHECK(std::abs(r.high - b.max.z()) < tol);
  // The paper's route on the same surface: its range is its extreme critical entities'.
  const MorseAnalysis paper = analyse_morse(*s.surface, MorseOptions{});
  REQUIRE_FALSE(paper.entities.entities.empty());
  const HeightRange p = surface_height_range(paper);
  CHECK(p.low == paper.entities.entities.front().height);
  CHECK(p.high == paper.entities.entities.back().height);
}
