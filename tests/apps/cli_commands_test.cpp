#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "support/cli_ascii.hpp"
#include "support/run_command.hpp"

using mlslice::test::run_mlslice;
using mlslice::test::slurp;
namespace test = mlslice::test;

TEST_CASE("help and version for the program and every command", "[cli]") {
  auto r = run_mlslice({"--help"});
  CHECK(r.status == 0);
  CHECK(r.out.find("usage: mlslice <command>") == 0);
  r = run_mlslice({"--version"});
  CHECK(r.status == 0);
  CHECK(r.out.find("mlslice ") == 0);
  for (const char* cmd : {"info", "analyze", "slice", "inspect", "sample", "bench"}) {
    r = run_mlslice({cmd, "--help"});
    CAPTURE(cmd);
    CHECK(r.status == 0);
    CHECK(r.out.find(std::string("usage: mlslice ") + cmd) == 0);
  }
  r = run_mlslice({});
  CHECK(r.status == 1);
}

TEST_CASE("info reports a bundled example, in text and JSON", "[cli]") {
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/torus-standing.ply";
  auto r = run_mlslice({"info", example, "--probe", "300"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("normals     from the file") != std::string::npos);
  CHECK(r.out.find("300 samples: 300 converged") != std::string::npos);
  r = run_mlslice({"info", example, "--json", "--probe", "300"});
  REQUIRE(r.status == 0);
  for (const char* key : {"\"points\": 10000", "\"bbox\":", "\"normals\": \"file\"",
                          "\"average_spacing\":", "\"h\":", "\"timing_s\":", "\"converged\": 300"})
    CHECK(r.out.find(key) != std::string::npos);
}

TEST_CASE("info estimates normals when the file has none", "[cli]") {
  test::TempDir d;
  const auto f = d.file("s.xyz");
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "3000", "-o", f, "--no-normals"}).status == 0);
  const auto r = run_mlslice({"info", f, "--json", "--probe", "200"});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\"normals\": \"estimated\"") != std::string::npos);
  CHECK(r.out.find("\"unoriented\": 0") != std::string::npos);
  CHECK(r.out.find("\"converged\": 200") != std::string::npos);
}

TEST_CASE("units and scale turn input units into mm", "[cli]") {
  test::TempDir d;
  const auto f = d.file("s.ply");
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "4000", "-o", f}).status == 0);
  const auto r = run_mlslice({"info", f, "--json", "--units", "inch", "--scale", "0.5", "--probe", "10"});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\"unit_factor\": 12.7") != std::string::npos);
  // The layers: the sphere of radius 10 (input units) is one of 127 mm, cut at the same
  // relative heights, every vertex at the scaled radius.
  const double factor = 25.4 * 0.5, radius = 10.0;
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("mm.cli"), "--planes", "-6,0,5"}).status == 0);
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("in.cli"), "--planes", "-76.2,0,63.5", "--units", "inch", "--scale",
                       "0.5"})
              .status == 0);
  const auto mm = test::parse_cli_ascii(slurp(d.file("mm.cli"))), in = test::parse_cli_ascii(slurp(d.file("in.cli")));
  REQUIRE(mm.size() == 3);
  REQUIRE(in.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(in[k].z == Approx(factor * mm[k].z).margin(1e-6));
    REQUIRE(in[k].polylines.size() == 1);
    REQUIRE(mm[k].polylines.size() == 1);
    const double expected = std::sqrt(radius * radius - mm[k].z * mm[k].z);
    double worst_mm = 0, worst_in = 0;
    for (const auto& p : mm[k].polylines[0]) worst_mm = std::max(worst_mm, std::abs(p.norm() - expected));
    for (const auto& p : in[k].polylines[0]) worst_in = std::max(worst_in, std::abs(p.norm() - factor * expected));
    CAPTURE(k, worst_mm, worst_in);
    // Within 2e-3 of the radius (the MLS shrinkage h^2/2r at the automatic h is 0.9e-3 r,
    // mostly removed by the bias correction), and the scaled run as accurate relative to
    // its size as the unscaled one.
    CHECK(worst_mm < 2e-3 * radius);
    CHECK(worst_in < 2e-3 * factor * radius);
    CHECK(worst_in == Approx(factor * worst_mm).epsilon(0.05).margin(1e-3 * factor));
  }
}

TEST_CASE("slice options: --planes, --z-origin, --chord-tol and --index kdtree change the layers as documented", "[cli][slice]") {
  test::TempDir d;
  const auto f = d.file("s.ply");
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "4000", "-o", f}).status == 0);
  // --planes: exactly these heights, in order, whatever order they were given in.
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("p.cli"), "--planes", "4.25,-3.5,0"}).status == 0);
  const auto planes = test::parse_cli_ascii(slurp(d.file("p.cli")));
  REQUIRE(planes.size() == 3);
  CHECK(planes[0].z == Approx(-3.5).margin(1e-6));
  CHECK(planes[1].z == Approx(0.0).margin(1e-6));
  CHECK(planes[2].z == Approx(4.25).margin(1e-6));
  // --z-origin: planes at z0 + (k + 1/2) H up to the top of the sphere (z = 10).
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("z.cli"), "--z-origin", "-5", "--layer-height", "2"}).status == 0);
  const auto from_origin = test::parse_cli_ascii(slurp(d.file("z.cli")));
  REQUIRE(from_origin.size() == 7);
  for (std::size_t k = 0; k < from_origin.size(); ++k)
    CHECK(from_origin[k].z == Approx(-5.0 + (static_cast<double>(k) + 0.5) * 2.0).margin(1e-6));
  // --chord-tol: on the equator, the polygon stays within the tolerance of the contour
  // itself (marched at 1e-5 mm as the reference), and a tolerance 10 x finer takes about
  // sqrt(10) x the vertices (a chord's length goes as the square root of its error). Both
  // without the bias correction, which moves each vertex by its own estimate afterwards
  // (docs/slicing.md: that adds up to ~1e-3 mm of vertex-to-vertex jitter on this sample).
  auto equator = [&](const std::string& tol) {
    const std::string out = d.file("c" + tol + ".cli");
    REQUIRE(run_mlslice({"slice", f, "-o", out, "--planes", "0", "--chord-tol", tol, "--no-bias-correction"}).status ==
            0);
    const auto layers = test::parse_cli_ascii(slurp(out));
    REQUIRE(layers.size() == 1);
    REQUIRE(layers[0].polylines.size() == 1);
    return layers[0].polylines[0];
  };
  const auto reference = equator("0.00001");
  std::size_t vertices[2] = {0, 0};
  const double tolerances[2] = {0.002, 0.0002};
  for (int t = 0; t < 2; ++t) {
    const auto poly = equator(t == 0 ? "0.002" : "0.0002");
    vertices[t] = poly.size() - 1;
    double worst = 0;
    for (const Eigen::Vector2d& p : reference) {
      double nearest = INFINITY;
      for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
        const Eigen::Vector2d ab = poly[i + 1] - poly[i];
        const double s = std::clamp((p - poly[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        nearest = std::min(nearest, (poly[i] + s * ab - p).norm());
      }
      worst = std::max(worst, nearest);
    }
    CAPTURE(tolerances[t], worst, vertices[t]);
    // 1.1 x: the step's error estimate (turn x chord / 8) takes the curvature as constant
    // over the step; measured 1.02 and 1.08 x here.
    CHECK(worst <= 1.1 * tolerances[t]);
    CHECK(worst > 0.3 * tolerances[t]);  // the tolerance is used, not far undercut
  }
  const double ratio = static_cast<double>(vertices[1]) / static_cast<double>(vertices[0]);
  CAPTURE(vertices[0], vertices[1]);
  CHECK(ratio > 2.5);
  CHECK(ratio < 4.0);
  // --index kdtree: CGAL's kd-tree finds the same neighbours as the grid, so the same bytes.
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("g.cli"), "--layer-height", "2"}).status == 0);
  REQUIRE(run_mlslice({"slice", f, "-o", d.file("k.cli"), "--layer-height", "2", "--index", "kdtree"}).status == 0);
  CHECK(slurp(d.file("k.cli")).size() > 1000);
  CHECK(slurp(d.file("k.cli")) == slurp(d.file("g.cli")));
}

TEST_CASE("sample is deterministic and writes every format", "[cli]") {
  test::TempDir d;
  for (const char* ext : {"ply", "xyz", "pwn", "off"}) {
    const auto a = d.file(std::string("a.") + ext), b = d.file(std::string("b.") + ext);
    REQUIRE(run_mlslice({"sample", "trefoil", "-n", "500", "--seed", "4", "--noise", "0.1", "-o", a}).status == 0);
    REQUIRE(run_mlslice({"sample", "trefoil", "-n", "500", "--seed", "4", "--noise", "0.1", "-o", b}).status == 0);
    CHECK(slurp(a) == slurp(b));
    CHECK(!slurp(a).empty());
  }
}

TEST_CASE("sample into a missing folder fails and writes nothing", "[cli]") {
  test::TempDir d;
  const auto out = d.file("nope/s.ply");
  const auto r = run_mlslice({"sample", "sphere", "-n", "100", "-o", out});
  CHECK(r.status == 1);
  CHECK(r.err == "error: " + out + ": folder '" + d.file("nope") + "' does not exist\n");
  CHECK(d.entries().empty());
}

TEST_CASE("analyze writes the JSON and PLY of the bundled double torus", "[cli][analyze]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  const auto r = run_mlslice({"analyze", example, "--json", d.file("a.json"), "--ply", d.file("a.ply")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("6 critical entities (1 max, 2 top saddle, 2 bottom saddle, 1 min), χ = -2, genus 2, 7 Reeb arcs") !=
        std::string::npos);
  const std::string json = slurp(d.file("a.json"));
  for (const char* key : {"\"points\": 8000",
                          "\"critical_points\":",
                          "\"type\": \"top_saddle\"",
                          "\"lambda\":",
                          "\"degenerate\": false",
                          "\"delta_contours\": -1",
                          "\"euler\": -1",
                          "\"boundary\":",
                          "\"cancelled_pairs\":",
                          "\"reeb_graph\":",
                          "\"arcs\":",
                          "\"polyline\":",
                          "\"euler_characteristic\": -2",
                          "\"genus\": 2",
                          "\"components\": 1",
                          "\"timing_s\":",
                          "\"candidates\":",
                          "\"refine\":",
                          "\"integral_lines\":",
                          "\"reeb\":",
                          "\"checks_failed\": []"})
    CHECK(json.find(key) != std::string::npos);
  CHECK(slurp(d.file("a.ply")).find("element edge") != std::string::npos);
}

TEST_CASE("analyze with --topology surface takes the double torus's topology from the combinatorial surface alone",
          "[cli][analyze]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  const auto r = run_mlslice({"analyze", example, "--json", d.file("a.json"), "--topology", "surface"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("0 critical entities (0 max, 0 top saddle, 0 bottom saddle, 0 min), χ = -2, genus 2, 0 Reeb arcs") !=
        std::string::npos);
  CHECK(r.out.find("topology from the combinatorial surface (1 component(s)); critical points not computed") !=
        std::string::npos);
  const std::string json = slurp(d.file("a.json"));
  for (const char* key :
       {"\"genus\": 2", "\"components\": 1", "\"euler_characteristic\": -2", "\"used\": true",
        "\"critical_points_computed\": false", "\"combinatorial\":", "\"sample_parts\":", "\"checks_failed\": []"})
    CHECK(json.find(key) != std::string::npos);
  // The critical points were not computed: none listed, and no time spent on them.
  CHECK(json.find("\"critical_points\": []") != std::string::npos);
  CHECK(json.find("\"integral_lines\": 0") != std::string::npos);
  CHECK(json.find("\"refine\":") == std::string::npos);
}

TEST_CASE("analyze and slice refuse an unknown --topology", "[cli][analyze]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  for (const char* command : {"analyze", "slice"}) {
    const auto r = std::string(command) == "analyze"
                       ? run_mlslice({"analyze", example, "--json", d.file("a.json"), "--topology", "fast"})
                       : run_mlslice({"slice", example, "-o", d.file("a.cli"), "--topology", "fast"});
    CHECK(r.status == 1);
    CHECK(r.err == "error: --topology: expected paper or surface, got 'fast'\n");
  }
  CHECK(d.entries().empty());
}

TEST_CASE("analyze refuses a bad direction", "[cli][analyze]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  const auto r = run_mlslice({"analyze", example, "--json", d.file("a.json"), "--direction", "0,0"});
  CHECK(r.status == 1);
  CHECK(r.err == "error: --direction: '0,0', expected three numbers x,y,z not all zero\n");
  CHECK(d.entries().empty());
}

TEST_CASE("info raises h to 3 x spacing on a noisy scan", "[cli]") {
  test::TempDir d;
  const auto clean = d.file("clean.ply"), noisy = d.file("noisy.ply");
  REQUIRE(run_mlslice({"sample", "torus-standing", "-n", "10000", "-o", clean}).status == 0);
  REQUIRE(run_mlslice({"sample", "torus-standing", "-n", "10000", "--noise", "0.2", "-o", noisy}).status == 0);
  const auto a = run_mlslice({"info", clean, "--probe", "50"});
  CHECK(a.out.find("(2 x spacing)") != std::string::npos);
  const auto b = run_mlslice({"info", noisy, "--probe", "50"});
  CHECK(b.out.find("(3 x spacing: the surface at 2 x fits the samples loosely)") != std::string::npos);
  // The noise estimate reads the 0.2 mm it was given, and ~0 on the clean sample.
  const auto noise_of = [](const std::string& out) { return std::stod(out.substr(out.find("noise       ") + 12)); };
  CHECK(noise_of(b.out) == Approx(0.2).epsilon(0.15));
  CHECK(noise_of(a.out) < 0.02);
}

TEST_CASE("analyze keeps the topology of every fixture with noise of 1 % of its size", "[cli][analyze][noise]") {
  // The automatic h sees the noise and uses 3 x spacing (docs/mls-surface.md).
  struct Case {
    const char* shape;
    double sigma;  // 1 % of the largest extent
    const char* summary;
  };
  const Case c = GENERATE(Case{"sphere", 0.20, "χ = 2, genus 0"}, Case{"torus-flat", 0.28, "χ = 0, genus 1"},
                          Case{"torus-standing", 0.28, "χ = 0, genus 1"}, Case{"torus-tilted", 0.27, "χ = 0, genus 1"},
                          Case{"double-torus", 0.45, "χ = -2, genus 2"}, Case{"trefoil", 0.61, "χ = 0, genus 1"},
                          Case{"box", 0.20, "χ = 2, genus 0"}, Case{"box-hole", 0.30, "χ = 0, genus 1"},
                          Case{"monkey-saddle", 0.27, "χ = 2, genus 0"});  // the monkey saddle at 0.5 %
  CAPTURE(c.shape);
  test::TempDir d;
  REQUIRE(run_mlslice({"sample", c.shape, "-n", "20000", "--noise", std::to_string(c.sigma), "-o", d.file("c.ply")})
              .status == 0);
  const auto r = run_mlslice({"analyze", d.file("c.ply"), "--json", d.file("a.json")});
  CAPTURE(r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find(c.summary) != std::string::npos);
}

TEST_CASE("slice writes CLI, SLC and SVG that inspect reads back, every layer matching ζ", "[cli][slice]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  const auto r = run_mlslice({"slice", example, "-o", d.file("a.cli"), "-o", d.file("a.slc"), "-o", d.file("a.svg"),
                              "--layer-height", "1.0", "--report", d.file("r.json"), "--strict"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("45 layers") != std::string::npos);
  CHECK(r.out.find("0 layer(s) differing from ζ(z); genus 2") != std::string::npos);
  const auto cli = run_mlslice({"inspect", d.file("a.cli")});
  CHECK(cli.out.find("cli-ascii, units 1 mm, 45 layers") != std::string::npos);
  const auto slc = run_mlslice({"inspect", d.file("a.slc")});
  CHECK(slc.out.find("slc, units 1 mm, 45 layers") != std::string::npos);
  CHECK(slurp(d.file("a.svg")).find("<svg") == 0);
  const std::string report = slurp(d.file("r.json"));
  for (const char* key : {"\"layers\":", "\"zeta\":", "\"status\": \"ok\"", "\"mismatched_layers\": 0",
                          "\"mls\":", "\"timing_s\":", "\"slice\":", "\"bias_correction\": true", "\"bias_shift\":"})
    CHECK(report.find(key) != std::string::npos);
}

TEST_CASE("slice with --topology surface: the double torus's layers as on the paper's route, the first within a cell",
          "[cli][slice]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  std::vector<test::CliAsciiLayer> stacks[2];
  int k = 0;
  for (const char* route : {"paper", "surface"}) {
    const std::string out = d.file(std::string(route) + ".cli");
    const auto r = run_mlslice({"slice", example, "-o", out, "--layer-height", "1.0", "--topology", route});
    CAPTURE(route, r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("45 layers") != std::string::npos);
    CHECK(r.out.find("genus 2") != std::string::npos);
    stacks[k++] = test::parse_cli_ascii(slurp(out));
  }
  // The lowest layer starts at the surface's lowest point: the critical minimum on the
  // paper's route, the combinatorial surface's lowest vertex (within its 0.75 h grid
  // cell, 0.68 mm here) on the other; every layer has the double torus's contours.
  REQUIRE(stacks[0].size() == stacks[1].size());
  CHECK(std::abs(stacks[0].front().z - stacks[1].front().z) < 0.68);
  for (std::size_t i = 0; i < stacks[1].size(); ++i)
    CHECK(stacks[1][i].polylines.size() == stacks[0][i].polylines.size());
}

TEST_CASE(
    "slice with --topology surface: next to a flat face the layer is the outline h past it and the samples certify it",
    "[cli][slice]") {
  // The sampled box with a hole (30 x 24 x 12, hole radius 6; h 0.96 mm at 20k points),
  // 0.05 and 0.1 mm over its bottom face: the combinatorial surface's loops count the
  // rounding of the face's edge (4 and 3 for 2); the contours marched 1 h up, moved down,
  // are the box's outline and hole.
  test::TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "20000", "-o", d.file("b.ply")}).status == 0);
  const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.cli"), "--planes", "-5.95,-5.9", "--topology",
                              "surface", "--report", d.file("r.json")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string report = slurp(d.file("r.json"));
  CHECK(report.find("z = -5.95: 2 contour(s) from one seed per loop, ζ = 4; recovered next to the flat face at z = -6: "
                    "the 2 contour(s) 1 h past it, moved onto this plane (ζ taken there)") != std::string::npos);
  CHECK(report.find("z = -5.9: 2 contour(s) from one seed per loop, ζ = 3; recovered next to the flat face at z = -6: "
                    "the 2 contour(s) 1 h past it, moved onto this plane (ζ taken there)") != std::string::npos);
  const auto layers = test::parse_cli_ascii(slurp(d.file("b.cli")));
  REQUIRE(layers.size() == 2);
  for (const auto& l : layers) {
    CAPTURE(l.z);
    REQUIRE(l.polylines.size() == 2);
    // The outer contour's extent is the box's to the MLS surface's accuracy on its walls
    // (0.2 mm at this density, as on the paper's route), the hole's the hole's.
    double w[2] = {0, 0}, hole = 0;
    for (const auto& poly : l.polylines) {
      double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
      for (const Eigen::Vector2d& q : poly) {
        x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
      }
      if (x1 - x0 > 20) {
        w[0] = x1 - x0, w[1] = y1 - y0;
      } else {
        hole = x1 - x0;
      }
    }
    CHECK(w[0] == Approx(30.0).margin(0.5));
    CHECK(w[1] == Approx(24.0).margin(0.5));
    CHECK(hole == Approx(12.0).margin(0.5));
  }
  // Both layers are then certified by the samples (core/slicer.cpp, settle_recovered): every
  // sample within 0.25 h of the plane agrees with the two contours.
  const std::string certified =
      "(ζ taken there); certified: every sample within 0.25 h of the plane agrees with the "
      "contours\"";
  const std::size_t first = report.find(certified);
  REQUIRE(first != std::string::npos);
  CHECK(report.find(certified, first + 1) != std::string::npos);
  const std::size_t ok = report.find("\"status\": \"ok\"");
  REQUIRE(ok != std::string::npos);
  CHECK(report.find("\"status\": \"ok\"", ok + 1) != std::string::npos);  // both layers
  CHECK(report.find("\"status\": \"recovered\"") == std::string::npos);
}

TEST_CASE("the topology route is saved with --save, read back with --load, and a bad one in a profile is refused",
          "[cli][slice][profile]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  REQUIRE(run_mlslice({"slice", example, "-o", d.file("1.cli"), "--layer-height", "2", "--topology", "surface",
                       "--save", d.file("p.ini")})
              .status == 0);
  const std::string ini = slurp(d.file("p.ini"));
  CHECK(ini.find("\ntopology = surface\n") != std::string::npos);
  REQUIRE(
      run_mlslice({"slice", example, "-o", d.file("2.cli"), "--layer-height", "2", "--load", d.file("p.ini")}).status ==
      0);
  CHECK(slurp(d.file("1.cli")) == slurp(d.file("2.cli")));
  {
    std::ofstream bad(d.file("bad.ini"));
    bad << "topology = fast\n";
  }
  const auto r = run_mlslice({"slice", example, "-o", d.file("3.cli"), "--load", d.file("bad.ini")});
  CHECK(r.status == 1);
  CHECK(r.err == "error: --topology: expected paper or surface, got 'fast'\n");
  CHECK_FALSE(std::ifstream(d.file("3.cli")).good());
}

TEST_CASE("slice --no-bias-correction keeps the MLS zero set", "[cli][slice]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  REQUIRE(run_mlslice({"slice", example, "-o", d.file("c.cli"), "--layer-height", "2"}).status == 0);
  REQUIRE(run_mlslice({"slice", example, "-o", d.file("z.cli"), "--layer-height", "2", "--no-bias-correction",
                       "--report", d.file("z.json")})
              .status == 0);
  CHECK(slurp(d.file("c.cli")) != slurp(d.file("z.cli")));
  CHECK(slurp(d.file("z.json")).find("\"bias_correction\": false") != std::string::npos);
}

TEST_CASE("slice output is byte-identical for any thread count", "[cli][slice]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  REQUIRE(run_mlslice({"slice", example, "-o", d.file("1.cli"), "--threads", "1", "--layer-height", "2"}).status == 0);
  REQUIRE(run_mlslice({"slice", example, "-o", d.file("2.cli"), "--threads", "2", "--layer-height", "2"}).status == 0);
  CHECK(slurp(d.file("1.cli")) == slurp(d.file("2.cli")));
}

TEST_CASE("slice refuses a bad output format and writes nothing", "[cli][slice]") {
  test::TempDir d;
  const std::string example = std::string(MLSLICE_EXAMPLES_DIR) + "/double-torus.ply";
  const auto r = run_mlslice({"slice", example, "-o", d.file("a.stl")});
  CHECK(r.status == 1);
  CHECK(r.err == "error: " + d.file("a.stl") + ": unknown layer format '.stl', expected .cli, .slc, .svg, .gcode, .sl1 or .sl1s\n");
  CHECK(d.entries().empty());
}

namespace {

// The three numbers of "size": [x, y, z] in info's JSON.
std::vector<double> json_size(const std::string& json) {
  const auto at = json.find("\"size\": [");
  std::vector<double> v;
  if (at == std::string::npos) return v;
  std::istringstream in(json.substr(at + 9));
  for (double x; v.size() < 3 && in >> x;) {
    v.push_back(x);
    in.ignore(2);  // ", "
  }
  return v;
}

}  // namespace

TEST_CASE("the rotation options turn the part about x, then y, then z", "[cli][input]") {
  test::TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);  // 20 x 16 x 12 mm
  const std::vector<std::pair<std::vector<std::string>, std::vector<double>>> cases = {
      {{}, {20, 16, 12}},
      {{"--rotate-x", "90"}, {20, 12, 16}},
      {{"--rotate", "90"}, {16, 20, 12}},
      {{"--rotate-y", "90", "--rotate", "90"}, {16, 12, 20}},  // y first (12, 16, 20), then z
  };
  for (const auto& [args, size] : cases) {
    std::vector<std::string> a = {"info", d.file("b.ply"), "--json"};
    a.insert(a.end(), args.begin(), args.end());
    const auto r = run_mlslice(a);
    CAPTURE(args, r.err);
    REQUIRE(r.status == 0);
    const auto got = json_size(r.out);
    REQUIRE(got.size() == 3);
    for (int k = 0; k < 3; ++k) CHECK(got[k] == Approx(size[k]).margin(1e-9));
  }
  // The normals turn with the points: the turned box slices to the same layers as sideways.
  const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("s.cli"), "--rotate-x", "90", "--layer-height", "2"});
  CAPTURE(r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find(": 8 layers, 8 contours") != std::string::npos);  // 16 mm tall now
}

TEST_CASE("a part under 1 mm or over 2 m is a warning naming the units, an error with --strict", "[cli][input][bad]") {
  test::TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  auto r = run_mlslice({"info", d.file("b.ply"), "--units", "m"});
  CHECK(r.status == 0);
  CHECK(r.err == "warning: " + d.file("b.ply") +
                     ": the part is 20000 x 16000 x 12000 mm (--units m, --scale 1): over 2 m, almost always a unit "
                     "mistake: is the file in m? (--units mm, inch or m; --scale S)\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.cli"), "--scale", "0.01", "--strict"});
  CHECK(r.status == 1);
  CHECK(r.err == "error: " + d.file("b.ply") +
                     ": the part is 0.200 x 0.160 x 0.120 mm (--units mm, --scale 0.01): under 1 mm, almost always a "
                     "unit mistake: is the file in mm? (--units mm, inch or m; --scale S) (--strict)\n");
  CHECK(slurp(d.file("b.cli")).empty());
}
