// --cut: scans with no bottom, cut at a plane and closed there (core/planar_cut.hpp),
// through the command line: the layers above the cut against the analytic shape, and every
// bad value as one line with nothing written.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/analytic_shape.hpp"
#include "support/cli_ascii.hpp"
#include "support/exact_slices.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;
using mlslice::test::run_mlslice;
using mlslice::test::slurp;

namespace {

// The shape's samples, without those for which `drop` holds, as xyz rows with normals.
template <class Drop>
std::string open_scan(ShapeKind kind, std::size_t n, Drop drop) {
  Random rng(1);
  const PointCloud c = sample_shape(*make_shape(kind), n, 0.0, rng);
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (drop(c.points[i])) continue;
    s << c.points[i].x() << ' ' << c.points[i].y() << ' ' << c.points[i].z() << ' ' << c.normals[i].x() << ' '
      << c.normals[i].y() << ' ' << c.normals[i].z() << '\n';
  }
  return s.str();
}

// The number after `key` in `text`.
double number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size()));
}

}  // namespace

TEST_CASE("cut auto slices a torus with no bottom as the closed torus above the cut", "[cli][cut]") {
  // The flat torus (R 10, r 4, z from -4 to 4) without its samples below z = -3.5, or below
  // a plane through z = -3.5 tilted 0.05 (2.9°) along y: its open rim lies in the lower half,
  // and the cut 5 h (2.7 mm) above the rim's top.
  const bool tilted = GENERATE(false, true);
  CAPTURE(tilted);
  test::TempDir d;
  const std::string f = d.write("open.xyz", open_scan(ShapeKind::TorusFlat, 20000, [&](const Eigen::Vector3d& p) {
                                  return p.z() < -3.5 + (tilted ? 0.05 * p.y() : 0.0);
                                }));
  const auto r = run_mlslice({"slice", f, "-o", d.file("t.cli"), "--layer-height", "0.2", "--cut", "auto", "--report",
                              d.file("r.json"), "--progress", "none"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const double cut = number_after(r.err, ": --cut auto: cut at z = ");
  CHECK(cut > -3.5);
  CHECK(cut < (tilted ? 0.5 : -0.5));
  // The rim reaches 6 % (flat) or 15 % (tilted: -3.5 + 0.05 x 14 mm) of the torus's 8 mm:
  // no warning (above 20 % one asks whether it is a side's hole: the next test).
  CHECK(r.err.find(": --cut auto: the open boundary reaches ") == std::string::npos);
  const std::string report = slurp(d.file("r.json"));
  const std::string cut_object = report.substr(report.find("\"cut\": {"));
  CHECK(cut_object.find("\"automatic\": true") < cut_object.find('}'));
  CHECK(number_after(cut_object, "\"z\": ") == Approx(cut).margin(1e-3));
  const auto shape = make_shape(ShapeKind::TorusFlat);
  const auto layers = test::parse_cli_ascii(slurp(d.file("t.cli")));
  REQUIRE(layers.size() >= 15);
  CHECK(layers.front().z > cut);
  CHECK(layers.front().z < cut + 0.2);  // the first layer's plane, half a layer above the cut
  double worst = 0;
  for (const auto& l : layers) {
    CAPTURE(l.z);
    CHECK(static_cast<int>(l.polylines.size()) == test::exact_contours(ShapeKind::TorusFlat, l.z));
    for (const auto& poly : l.polylines)
      for (const Eigen::Vector2d& q : poly) worst = std::max(worst, shape->distance({q.x(), q.y(), l.z}));
  }
  // As on the closed torus (docs/slicing.md: 0.01-0.03 mm at 20k points); the layers next
  // to the cap are as close as the others (measured: 0.02 mm here).
  CHECK(worst < 0.05);
}

TEST_CASE("cut at a height Z cuts a closed part Z mm above its lowest point", "[cli][cut]") {
  test::TempDir d;
  const std::string f =
      d.write("torus.xyz", open_scan(ShapeKind::TorusFlat, 20000, [](const Eigen::Vector3d&) { return false; }));
  const auto r =
      run_mlslice({"slice", f, "-o", d.file("t.cli"), "--layer-height", "0.2", "--cut", "3", "--progress", "none"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const double cut = number_after(r.err, ": --cut: cut at z = ");
  CHECK(cut == Approx(-1.0).margin(0.05));  // the torus's lowest point is at z = -4
  const auto layers = test::parse_cli_ascii(slurp(d.file("t.cli")));
  REQUIRE(!layers.empty());
  CHECK(layers.front().z == Approx(cut + 0.1).margin(1e-6));
  // A --z-origin below the cut would slice the cap: the layers start at the cut, with a warning.
  const auto z = run_mlslice({"slice", f, "-o", d.file("z.cli"), "--layer-height", "0.2", "--cut", "3", "--z-origin",
                              "-4", "--progress", "none"});
  REQUIRE(z.status == 0);
  CHECK(z.err.find("warning: " + f + ": --z-origin -4 lies below the cut (z = ") != std::string::npos);
  CHECK(test::parse_cli_ascii(slurp(d.file("z.cli"))).front().z == Approx(cut + 0.1).margin(1e-6));
  // A hole in the outer wall from 19 % to 44 % of the height (z -2.5 to -0.5): in the lower
  // half, so --cut auto cuts above it, with a warning that the boundary reaches high.
  const std::string high = d.write("high.xyz", open_scan(ShapeKind::TorusFlat, 20000, [](const Eigen::Vector3d& p) {
                                     return p.x() > 10 && std::abs(p.y()) < 3 && p.z() > -2.5 && p.z() < -0.5;
                                   }));
  const auto h = run_mlslice({"slice", high, "-o", d.file("h.cli"), "--cut", "auto", "--progress", "none"});
  CAPTURE(h.err);
  CHECK(h.status == 0);
  CHECK(h.err.find("warning: " + high + ": --cut auto: the open boundary reaches ") != std::string::npos);
  CHECK(h.err.find(" mm: is it a hole low in a side rather than a missing bottom?\n") != std::string::npos);
  // --cut auto on a closed scan cuts nothing and says so.
  const auto a = run_mlslice({"info", f, "--cut", "auto"});
  CHECK(a.status == 0);
  CHECK(a.err == f + ": --cut auto: the scan is closed, nothing cut\n");
}

TEST_CASE("cut: bad values, a hole no cut mends and a cut above the part are one-line errors", "[cli][cut][bad]") {
  test::TempDir d;
  const std::string f =
      d.write("torus.xyz", open_scan(ShapeKind::TorusFlat, 8000, [](const Eigen::Vector3d&) { return false; }));
  auto expect = [&](const std::vector<std::string>& args, const std::string& start) {
    const auto r = run_mlslice(args);
    CAPTURE(args, r.err);
    CHECK(r.status == 1);
    CHECK(r.err.rfind("error: " + start, 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(d.file("t.cli")));
  };
  for (const std::string bad : {"x", "-1", "0", "3mm", "nan"})
    expect({"slice", f, "-o", d.file("t.cli"), "--cut", bad},
           "--cut: '" + bad + "', expected a height in mm above the part's lowest point, or auto");
  expect({"slice", f, "-o", d.file("t.cli"), "--cut", "9"}, "--cut: 9 mm, expected a height between ");
  expect({"slice", f, "-o", d.file("t.cli"), "--cut", "0.1"}, "--cut: 0.1 mm, expected a height between ");
  // A hole in a side (the samples with x > 5 and |y| < 3 removed, through the torus's
  // outer wall from bottom to top): --cut auto cannot close it.
  const std::string side = d.write("side.xyz", open_scan(ShapeKind::TorusFlat, 8000, [](const Eigen::Vector3d& p) {
                                     return p.x() > 5 && std::abs(p.y()) < 3;
                                   }));
  expect({"slice", side, "-o", d.file("t.cli"), "--cut", "auto"}, side + ": --cut auto: the scan's open boundary (");
  const auto r = run_mlslice({"slice", side, "-o", d.file("t.cli"), "--cut", "auto"});
  CHECK(r.err.find(") does not lie in the lower half of the part (z ") != std::string::npos);
  CHECK(r.err.find("no cut closes it; fill the hole or scan the missing side\n") != std::string::npos);
}
