// Critical points and degenerate regions of the height function on the analytic shapes
// (clean samples): counts of each type, χ = 2 - 2 genus, and the contour changes.
#include "core/critical_entities.hpp"

#include <catch2/catch.hpp>
#include <map>

#include "support/fixtures.hpp"

using namespace mlslice;

namespace {

struct Found {
  EntityResult entities;
  CandidateReport report;
};

Found analyse(ShapeKind kind, std::size_t n = 20000, double noise = 0.0) {
  auto s = test::sampled_surface(kind, n, noise);
  Found out;
  const auto refined = find_critical_candidates(*s.surface, HeightFunction{}, CandidateOptions{}, out.report);
  out.entities = build_critical_entities(*s.surface, HeightFunction{}, refined);
  return out;
}

std::map<std::string, int> counts(const EntityResult& r) {
  std::map<std::string, int> c;
  for (const auto& e : r.entities) c[to_string(e.type) + (e.degenerate ? " region" : "")]++;
  return c;
}

int chi(const EntityResult& r) {
  int x = 0;
  for (const auto& e : r.entities) x += e.euler;
  return x;
}

}  // namespace

TEST_CASE("non-degenerate shapes: the critical points of Table 2 and χ = 2 - 2g", "[critical]") {
  struct Want {
    ShapeKind kind;
    int max, top, bottom, min;
  };
  const Want want = GENERATE(Want{ShapeKind::Sphere, 1, 0, 0, 1}, Want{ShapeKind::TorusStanding, 1, 1, 1, 1},
                             Want{ShapeKind::TorusTilted, 1, 1, 1, 1}, Want{ShapeKind::DoubleTorus, 1, 2, 2, 1},
                             Want{ShapeKind::TrefoilTube, 3, 3, 3, 3});
  CAPTURE(shape_name(want.kind));
  const Found f = analyse(want.kind);
  auto c = counts(f.entities);
  CHECK(c["max"] == want.max);
  CHECK(c["top_saddle"] == want.top);
  CHECK(c["bottom_saddle"] == want.bottom);
  CHECK(c["min"] == want.min);
  CHECK(f.entities.entities.size() == static_cast<std::size_t>(want.max + want.top + want.bottom + want.min));
  CHECK(chi(f.entities) == 2 - 2 * make_shape(want.kind)->genus());
  for (const auto& e : f.entities.entities) {
    // Eq. (9): the bordered Hessian's signature is that of the restricted Hessian.
    const int expected = e.type == CriticalType::Max ? -2 : e.type == CriticalType::Min ? 2 : 0;
    CHECK(e.signature == expected);
    CHECK_FALSE(e.degenerate);
  }
}

TEST_CASE("the sign of λ on a standing torus: the hole's top is a top saddle", "[critical]") {
  const Found f = analyse(ShapeKind::TorusStanding);
  REQUIRE(f.entities.entities.size() == 4);
  const auto& e = f.entities.entities;  // sorted by height
  CHECK(e[0].type == CriticalType::Min);
  CHECK(e[1].type == CriticalType::BottomSaddle);
  CHECK(e[1].lambda < 0);  // outward normal up: the bottom of the hole
  CHECK(e[1].height == Approx(-6.0).margin(0.05));
  CHECK(e[2].type == CriticalType::TopSaddle);
  CHECK(e[2].lambda > 0);  // outward normal down: the top of the hole
  CHECK(e[2].height == Approx(6.0).margin(0.05));
  CHECK(e[3].type == CriticalType::Max);
  CHECK(e[3].height == Approx(14.0).margin(0.05));
}

TEST_CASE("degenerate regions: flat torus circles, box faces, annular faces", "[critical][degenerate]") {
  struct Want {
    ShapeKind kind;
    int delta_bottom, delta_top, euler_each;
  };
  const Want want = GENERATE(Want{ShapeKind::TorusFlat, 2, -2, 0}, Want{ShapeKind::Box, 1, -1, 1},
                             Want{ShapeKind::BoxWithHole, 2, -2, 0});
  CAPTURE(shape_name(want.kind));
  const Found f = analyse(want.kind);
  const auto& e = f.entities.entities;
  REQUIRE(e.size() == 2);
  CHECK(e[0].degenerate);
  CHECK(e[0].type == CriticalType::Min);
  CHECK(e[0].delta_contours == want.delta_bottom);
  CHECK(e[0].euler == want.euler_each);
  CHECK(e[1].degenerate);
  CHECK(e[1].type == CriticalType::Max);
  CHECK(e[1].delta_contours == want.delta_top);
  CHECK(e[1].euler == want.euler_each);
  CHECK(chi(f.entities) == 2 - 2 * make_shape(want.kind)->genus());
  // The boundary contours of a region are the ones that end at it.
  CHECK(e[1].boundary.size() == static_cast<std::size_t>(-want.delta_top));
}

TEST_CASE("a monkey saddle: one degenerate saddle of multiplicity 2 between three maxima", "[critical][degenerate]") {
  // The paper's Figure 13(a): three wedges up, three down; going up, one contour becomes
  // three (Δ = +2) and the Euler contribution is -2.
  const Found f = analyse(ShapeKind::MonkeySaddle);
  const auto& e = f.entities.entities;
  REQUIRE(e.size() == 5);
  CHECK(e[0].type == CriticalType::Min);
  CHECK(e[1].degenerate);
  CHECK(e[1].type == CriticalType::BottomSaddle);
  CHECK(e[1].contours_below == 1);
  CHECK(e[1].contours_above == 3);
  CHECK(e[1].delta_contours == 2);
  CHECK(e[1].euler == -2);
  CHECK(e[1].position.z() == Approx(10.0).margin(0.05));
  for (int k = 2; k < 5; ++k) CHECK(e[static_cast<std::size_t>(k)].type == CriticalType::Max);
  CHECK(chi(f.entities) == 2);
}

TEST_CASE("thinned candidates give the same entities as refining every candidate, on any thread count",
          "[critical][degenerate]") {
  // One candidate per 0.5 h cell is refined (CandidateOptions::thin_cell_factor): on flat
  // faces every sample is a candidate, and the thinning must not change what is found.
  const ShapeKind kind = GENERATE(ShapeKind::Box, ShapeKind::BoxWithHole, ShapeKind::TorusStanding);
  CAPTURE(shape_name(kind));
  auto s = test::sampled_surface(kind, 20000, 0.0);
  auto run = [&](double cell, unsigned threads, CandidateReport& report) {
    CandidateOptions co;
    co.thin_cell_factor = cell;
    co.threads = threads;
    EntityOptions eo;
    eo.threads = threads;
    const auto refined = find_critical_candidates(*s.surface, HeightFunction{}, co, report);
    return build_critical_entities(*s.surface, HeightFunction{}, refined, eo);
  };
  CandidateReport all, thinned, thinned_one;
  const EntityResult a = run(0.0, 1, all);
  const EntityResult b = run(0.5, 3, thinned);
  const EntityResult c = run(0.5, 1, thinned_one);
  CHECK(all.refined == all.candidates);
  CHECK(thinned.candidates == all.candidates);
  CHECK(thinned.refined < thinned.candidates);
  // The same entities: type, Δ, χ and height (a region's height is its members' mean,
  // and the members are fewer: within 0.05 h).
  REQUIRE(!a.entities.empty());
  REQUIRE(b.entities.size() == a.entities.size());
  for (std::size_t i = 0; i < a.entities.size(); ++i) {
    CAPTURE(i);
    CHECK(b.entities[i].type == a.entities[i].type);
    CHECK(b.entities[i].degenerate == a.entities[i].degenerate);
    CHECK(b.entities[i].delta_contours == a.entities[i].delta_contours);
    CHECK(b.entities[i].euler == a.entities[i].euler);
    CHECK(b.entities[i].height == Approx(a.entities[i].height).margin(0.05 * s.h));
  }
  // Whatever the thread count, the same bits.
  REQUIRE(b.entities.size() == c.entities.size());
  for (std::size_t i = 0; i < b.entities.size(); ++i) {
    CHECK(b.entities[i].position == c.entities[i].position);
    CHECK(b.entities[i].members.size() == c.entities[i].members.size());
  }
}
