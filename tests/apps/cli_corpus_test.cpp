// Real parts (bench/corpus), a subset small enough for ctest: five CAD parts exported by
// OpenSCAD (tests/data/corpus), sampled at 20k points by area with face normals, run
// through `mlslice analyze` and `mlslice slice` as a user runs them, and compared with
// the exact slices of their meshes (bench/corpus_tool.cpp). The whole corpus at 100k points
// is bench/corpus.sh; docs/real-parts.md has its figures and the targets still missed,
// which is why these checks are the ones that hold today, not the targets.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;

namespace {

// The numbers of `"key": [a, b, ...]` in a JSON text.
std::vector<int> int_list(const std::string& json, const std::string& key) {
  std::vector<int> v;
  const std::size_t at = json.find("\"" + key + "\": [");
  if (at == std::string::npos) return v;
  std::istringstream in(json.substr(json.find('[', at) + 1));
  for (std::string item; std::getline(in, item, ',');) {
    v.push_back(std::atoi(item.c_str()));
    if (item.find(']') != std::string::npos) break;
  }
  return v;
}

// Each layer's (contours, status) in a slice report, in order: from its "layers" array on
// (the settings and the cut before it have "contours" keys of their own).
std::vector<std::pair<int, std::string>> layer_statuses(const std::string& report) {
  std::vector<std::pair<int, std::string>> out;
  const std::size_t layers = report.find("\"layers\": [");
  if (layers == std::string::npos) return out;
  for (std::size_t at = layers; (at = report.find("\"contours\": ", at)) != std::string::npos;) {
    const int n = std::atoi(report.c_str() + at + 12);
    const std::size_t s = report.find("\"status\": \"", at);
    if (s == std::string::npos) break;
    const std::size_t e = report.find('"', s + 11);
    out.emplace_back(n, report.substr(s + 11, e - s - 11));
    at = e;
  }
  return out;
}

struct Prepared {
  std::string cloud, truth, slices, planes;
};

Prepared prepare(TempDir& d, const std::string& part, const std::vector<std::string>& more = {},
                 const std::string& name = "") {
  const std::string base = d.file(name.empty() ? part : name);
  std::vector<std::string> args{
      "prepare", std::string(MLSLICE_TESTS_DIR) + "/data/corpus/" + part + ".stl", base, "--points", "20000", "--seed",
      "1"};
  args.insert(args.end(), more.begin(), more.end());
  const auto r = run_program(MLSLICE_CORPUS_TOOL, args);
  REQUIRE(r.status == 0);
  Prepared p{base + ".ply", slurp(base + ".truth.json"), base + ".slices.txt", ""};
  const std::size_t at = p.truth.find("\"planes\": [");
  REQUIRE(at != std::string::npos);
  p.planes = p.truth.substr(at + 11, p.truth.find(']', at) - at - 11);
  return p;
}

// A number after `"key": ` in a JSON text.
double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::atof(json.c_str() + at + key.size() + 4);
}

}  // namespace

TEST_CASE("real parts at 20k points: no layer certified ok with a wrong contour count", "[cli][corpus]") {
  // All five parts, whatever the source of ζ and its seeds (docs/slicing.md, step 2).
  const std::string part = GENERATE(as<std::string>{}, "chamfers", "stairs", "lowpoly", "example004", "fins");
  CAPTURE(part);
  TempDir d;
  const Prepared p = prepare(d, part);
  const std::vector<int> truth = int_list(p.truth, "contours");
  REQUIRE(truth.size() == 100);
  const auto r = run_mlslice({"slice", p.cloud, "-o", d.file("l.cli"), "--planes", p.planes, "--report",
                              d.file("r.json"), "--threads", "2", "--progress", "none"});
  REQUIRE(r.status == 0);
  const auto layers = layer_statuses(slurp(d.file("r.json")));
  REQUIRE(layers.size() == truth.size());
  std::size_t ok = 0;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (layers[k].second != "ok") continue;
    ++ok;
    CAPTURE(k, layers[k].first, truth[k]);
    CHECK(layers[k].first == truth[k]);  // a certificate that holds must be right
  }
  CAPTURE(ok);
  // Where the analysis is right, the layers are: the chamfered block (genus 1, every
  // check holding at 20k and 100k points) has the exact count on every layer, 93 of them
  // certified (docs/real-parts.md).
  if (part == "chamfers") {
    const auto a = run_mlslice({"analyze", p.cloud, "--json", d.file("a.json"), "--threads", "2"});
    CHECK(a.status == 0);
    CHECK(slurp(d.file("a.json")).find("\"genus\": 1,") != std::string::npos);
    const auto c = run_program(MLSLICE_CORPUS_TOOL, {"compare", p.slices, d.file("l.cli")});
    REQUIRE(c.status == 0);
    CHECK(c.out.find("\"exact_layers\": 100,") != std::string::npos);
    CHECK(ok >= 90);
  }
}

TEST_CASE("real parts at 20k points: a low-poly knob gets its genus and components from the combinatorial surface",
          "[cli][corpus]") {
  // The smooth critical-point system fails on its facets; the combinatorial surface gives
  // the mesh's topology (docs/morse-analysis.md). (The stairs, the other flat-faced part
  // here, came out genus 2 at 20k with every check holding until the surface took its
  // sides from the winding number; now 1, the mesh's: "an analysis whose checks hold" below.)
  const std::string part = "lowpoly";
  TempDir d;
  const Prepared p = prepare(d, part);
  const auto a = run_mlslice({"analyze", p.cloud, "--json", d.file("a.json"), "--threads", "2"});
  CAPTURE(a.err);
  CHECK(a.status == 0);
  CHECK(a.out.find("topology from the combinatorial surface (1 component(s))") != std::string::npos);
  const std::string json = slurp(d.file("a.json"));
  const std::size_t g = p.truth.find("\"genus\": ");
  REQUIRE(g != std::string::npos);
  const int true_genus = std::atoi(p.truth.c_str() + g + 9);
  CHECK(json.find("\"genus\": " + std::to_string(true_genus) + ",") != std::string::npos);
  CHECK(json.find("\"checks_failed\": []") != std::string::npos);
  // The layers: the exact count on most, and where a layer is certified it is right (the
  // case above); measured at this commit (docs/real-parts.md).
  const auto r = run_mlslice({"slice", p.cloud, "-o", d.file("l.cli"), "--planes", p.planes, "--report",
                              d.file("r.json"), "--threads", "2", "--progress", "none"});
  REQUIRE(r.status == 0);
  const auto c = run_program(MLSLICE_CORPUS_TOOL, {"compare", p.slices, d.file("l.cli")});
  REQUIRE(c.status == 0);
  const int exact = std::atoi(c.out.c_str() + c.out.find("\"exact_layers\": ") + 16);
  std::size_t ok = 0;
  for (const auto& l : layer_statuses(slurp(d.file("r.json")))) ok += l.second == "ok";
  CAPTURE(exact, ok);
  CHECK(exact >= 98);  // measured: 100
  CHECK(ok >= 90);     // measured: 95
}

TEST_CASE("real parts at 20k points: a blade tapering to a 0.3 mm edge is not an open boundary", "[cli][corpus]") {
  TempDir d;
  const Prepared p = prepare(d, "fins");
  const auto r = run_mlslice({"info", p.cloud, "--threads", "2"});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("boundary    closed (0 samples") != std::string::npos);
}

TEST_CASE("real parts at 20k points: a cube less a sphere, its faces meeting the cavity at 36 degrees, is closed",
          "[cli][corpus]") {
  // Debian's OpenSCAD example004: with only this sample's tangent plane asked, 80 samples
  // along the acute edges were an open boundary at 20k points (230 at 100k) and the part
  // was refused.
  TempDir d;
  const Prepared p = prepare(d, "example004");
  const auto r = run_mlslice({"info", p.cloud, "--threads", "2"});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("boundary    closed (0 samples") != std::string::npos);
}

TEST_CASE("real parts at 20k points: an analysis whose checks hold has the mesh's genus and components",
          "[cli][corpus]") {
  // The combinatorial surface takes each grid corner's side from the samples' winding
  // number (docs/morse-analysis.md, step 2). Measured at this commit: the analysis holds
  // with the mesh's topology on the first four parts below; on the cube less a sphere (Debian's
  // example004, its faces meeting the cavity in acute edges) it had failed 19 checks at
  // 100k points, genus 3 and 2 components for 5 and 1, with the MLS function's sign.
  // The heat sink's fins, thinner than the grid's cell at this density, come out
  // perforated; its analysis must then fail (the MLS surface misses them: the pocket
  // check), never hold with a wrong genus.
  const std::string part = GENERATE(as<std::string>{}, "chamfers", "stairs", "lowpoly", "example004", "fins");
  CAPTURE(part);
  TempDir d;
  const Prepared p = prepare(d, part);
  const auto a = run_mlslice({"analyze", p.cloud, "--json", d.file("a.json"), "--threads", "2"});
  CAPTURE(a.err);
  const std::string json = slurp(d.file("a.json"));
  const bool holds = json.find("\"checks_failed\": []") != std::string::npos;
  CHECK(holds == (a.status == 0));
  if (part != "fins") CHECK(holds);
  if (!holds) return;
  // The first "genus" and "components" of the analysis are its own (the combinatorial
  // surface's object comes after them).
  CHECK(json_number(json, "genus") == json_number(p.truth, "genus"));
  CHECK(json_number(json, "components") == json_number(p.truth, "components"));
}

TEST_CASE(
    "real parts at 20k points: a scan with no bottom, cut with --cut auto, slices as the closed part above the cut",
    "[cli][corpus][cut]") {
  // The samples below 10 % of the height are removed (flat), or below a plane through that
  // height tilted 10 degrees (as a turntable or table scan has none there); the closed
  // part's samples (the same seed: a superset) are sliced at the same planes without a cut.
  const std::string part = GENERATE(as<std::string>{}, "lowpoly", "chamfers");
  const bool tilted = GENERATE(false, true);
  CAPTURE(part, tilted);
  TempDir d;
  std::vector<std::string> open{"--open-below", "0.1"};
  if (tilted) open.insert(open.end(), {"--open-tilt", "10"});
  const Prepared p = prepare(d, part, open, "open");
  const Prepared closed = prepare(d, part, {}, "closed");
  // Without --cut the scan is refused, and the message names the way on.
  const auto refused = run_mlslice({"slice", p.cloud, "-o", d.file("refused.cli")});
  CHECK(refused.status == 1);
  CHECK(refused.err.find("the scan is not closed") != std::string::npos);
  CHECK(
      refused.err.find(", or cut it off with --cut auto (it lies in the part's lower half: the cut would be at z = ") !=
      std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d.file("refused.cli")));
  const auto r = run_mlslice({"slice", p.cloud, "-o", d.file("open.cli"), "--planes", p.planes, "--cut", "auto",
                              "--report", d.file("r.json"), "--threads", "2", "--progress", "none"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find(": --cut auto: cut at z = ") != std::string::npos);
  const std::string report = slurp(d.file("r.json"));
  const std::string cut_object = report.substr(report.find("\"cut\": {"));
  CHECK(cut_object.find("\"applied\": true") < cut_object.find('}'));
  const double cut = json_number(cut_object, "z");
  const std::string from = std::to_string(cut);
  const auto got = run_program(MLSLICE_CORPUS_TOOL, {"compare", p.slices, d.file("open.cli"), "--from", from});
  REQUIRE(got.status == 0);
  CAPTURE(got.out);
  // Every layer above the cut has the closed part's exact count (measured: all of them on
  // both parts, flat and tilted, at 20k and 100k points: docs/input.md).
  CHECK(json_number(got.out, "exact_layers") == json_number(got.out, "layers"));
  CHECK(json_number(got.out, "layers") >= 35);
  for (const auto& l : layer_statuses(report)) CHECK(l.second != "mismatch");
  // And as close to the truth as the closed part's own layers: within 0.1 % of the
  // diagonal of them (measured: chamfers flat 1.83 % against 3.30 % closed, tilted 3.32 %
  // against 3.30 %; lowpoly 1.64 % both).
  const auto c = run_mlslice({"slice", closed.cloud, "-o", d.file("closed.cli"), "--planes", p.planes, "--threads", "2",
                              "--progress", "none"});
  REQUIRE(c.status == 0);
  const auto ref = run_program(MLSLICE_CORPUS_TOOL, {"compare", p.slices, d.file("closed.cli"), "--from", from});
  REQUIRE(ref.status == 0);
  CAPTURE(ref.out);
  CHECK(json_number(got.out, "max_over_diagonal") <= json_number(ref.out, "max_over_diagonal") + 1e-3);
}

TEST_CASE("real parts at 100k points: a contour marching breaks off next to a flat face is the outline h past it",
          "[cli][corpus][slow]") {
  // The low-poly knob at 100k points: 0.07 mm above the grip's flat underside (0.55 mm
  // over the part's bottom) the MLS zero set has gaps wider than the marching's leaps at
  // the octagon's corners, and marching from the loops finds none of its 274 mm outline.
  // Next to the flat face the outline marched 1 h past it, moved down, is the layer's
  // (core/slicer.cpp, take_contours_past_flat_face).
  TempDir d;
  const std::string base = d.file("lowpoly");
  const auto prep =
      run_program(MLSLICE_CORPUS_TOOL, {"prepare", std::string(MLSLICE_TESTS_DIR) + "/data/corpus/lowpoly.stl", base,
                                        "--points", "100000", "--seed", "1"});
  REQUIRE(prep.status == 0);
  const std::string truth = slurp(base + ".truth.json");
  const std::size_t at = truth.find("\"planes\": [");
  const std::string planes = truth.substr(at + 11, truth.find(']', at) - at - 11);
  const auto r = run_mlslice({"slice", base + ".ply", "-o", d.file("l.cli"), "--planes", planes, "--report",
                              d.file("r.json"), "--threads", "2", "--progress", "none"});
  REQUIRE(r.status == 0);
  // The layer 0.55 mm above the underside: its warning in the report, and its one contour.
  const std::string report = slurp(d.file("r.json"));
  const std::size_t w = report.find("\"z = -9.18463: 0 contour(s) from one seed per loop");
  REQUIRE(w != std::string::npos);
  const std::string warning = report.substr(w, report.find('"', w + 1) - w);
  CAPTURE(warning);
  CHECK(warning.find("; recovered next to the flat face at z = -9.2539: the 1 contour(s) 1 h past it, moved onto "
                     "this plane (ζ taken there)") != std::string::npos);
  const std::vector<std::pair<int, std::string>> statuses = layer_statuses(report);
  std::vector<double> heights;
  {
    std::istringstream in(planes);
    for (std::string z; std::getline(in, z, ',');) heights.push_back(std::stod(z));
  }
  REQUIRE(heights.size() == statuses.size());
  for (std::size_t k = 0; k < heights.size(); ++k)
    if (std::abs(heights[k] + 9.18463) < 1e-4) CHECK(statuses[k].first == 1);
  const auto c = run_program(MLSLICE_CORPUS_TOOL, {"compare", base + ".slices.txt", d.file("l.cli")});
  REQUIRE(c.status == 0);
  CAPTURE(c.out);
  // 100 exact; the worst distance 0.49 % of the diagonal (measured).
  CHECK(json_number(c.out, "exact_layers") >= 99);
  CHECK(json_number(c.out, "max_over_diagonal") < 0.01);
  // No layer certified ok with a wrong count.
  const std::vector<int> counts = int_list(truth, "contours");
  const auto layers = layer_statuses(report);
  REQUIRE(layers.size() == counts.size());
  for (std::size_t k = 0; k < layers.size(); ++k)
    if (layers[k].second == "ok") CHECK(layers[k].first == counts[k]);
}
