// mlslice slice ... -o part.gcode, run as a user runs it, and read back by an independent
// G-code parser (printrun's gcoder, tests/apps/check_gcode.py).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "support/report_lines.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;

namespace {

void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::vector<std::string> field(const std::string& report, const std::string& key) { return report_field(report, key); }

// The XY length (mm) of the extruding moves in the G-code's `;TYPE:Internal infill` blocks.
double internal_infill_length(const std::string& gcode) {
  std::istringstream in(gcode);
  double x = 0, y = 0, total = 0;
  bool infill = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(";TYPE:", 0) == 0) infill = line == ";TYPE:Internal infill";
    if (line.rfind("G1 ", 0) != 0 && line.rfind("G0 ", 0) != 0) continue;
    double nx = x, ny = y;
    bool extrudes = false;
    std::istringstream words(line.substr(3));
    for (std::string w; words >> w && w[0] != ';';) {
      if (w[0] == 'X') nx = std::stod(w.substr(1));
      if (w[0] == 'Y') ny = std::stod(w.substr(1));
      if (w[0] == 'E') extrudes = true;
    }
    if (infill && extrudes) total += std::hypot(nx - x, ny - y);
    x = nx, y = ny;
  }
  return total;
}

// Each case's options added to `slice PLY -o OUT`: the run fails with exactly that one-line
// error and writes nothing.
using BadCases = std::vector<std::pair<std::vector<std::string>, std::string>>;
void check_one_line_errors(const std::string& ply, const std::string& out, const BadCases& cases) {
  for (const auto& [args, error] : cases) {
    std::vector<std::string> a = {"slice", ply, "-o", out};
    a.insert(a.end(), args.begin(), args.end());
    const auto r = run_mlslice(a);
    CAPTURE(args);
    CHECK(r.status == 1);
    CHECK(r.err == error);
    CHECK(!std::filesystem::exists(out));
  }
}

}  // namespace

TEST_CASE("G-code of a sampled box with a hole, checked by gcoder", "[cli][gcode]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "20000", "-o", d.file("b.ply")}).status == 0);
  const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--layer-height", "0.3",
                              "--first-layer-height", "0.25", "--fill-density", "15%"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("G-code: 40 layers") != std::string::npos);
  const auto g = run_program("/usr/bin/python3", {MLSLICE_TESTS_DIR "/apps/check_gcode.py", d.file("b.gcode")});
  CAPTURE(g.out, g.err);
  REQUIRE(g.status == 0);
  // The box is 12 mm tall: a 0.25 mm first layer, then 0.3 mm layers up to 12.15 mm.
  CHECK(field(g.out, "layers") == std::vector<std::string>{"40"});
  const auto zs = field(g.out, "zs");
  REQUIRE(!zs.empty());
  std::vector<std::string> expected;
  std::istringstream zl(zs[0]);
  std::vector<double> got;
  for (std::string z; std::getline(zl, z, ',');) got.push_back(std::stod(z));
  REQUIRE(got.size() == 40);
  for (std::size_t k = 0; k < got.size(); ++k)
    CHECK(got[k] == Approx(0.25 + 0.3 * static_cast<double>(k)).margin(1e-3));
  // gcoder's filament (which includes the start template's 57 mm prime line) within 1 %.
  const double filament = std::stod(field(g.out, "filament").at(0)), footer = std::stod(field(g.out, "footer").at(0));
  CHECK(footer > 0);
  CHECK(std::abs(filament - footer) < 0.01 * footer);
  // Every extruding move on the default 200 x 200 bed, the part centred.
  const auto x = field(g.out, "x"), y = field(g.out, "y");
  CHECK(std::stod(x.at(0)) >= 0.0);
  CHECK(std::stod(x.at(1)) <= 200.0);
  CHECK(std::stod(y.at(0)) >= 0.0);
  CHECK(std::stod(y.at(1)) <= 200.0);
  CHECK(std::stod(field(g.out, "z").at(1)) == Approx(11.95).margin(1e-3));
}

TEST_CASE("gyroid and cubic infill slice to G-code with about rectilinear's material", "[cli][gcode]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  std::map<std::string, double> infill;
  for (const std::string pattern : {"rectilinear", "gyroid", "cubic"}) {
    const std::string out = d.file(pattern + ".gcode");
    const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", out, "--fill-pattern", pattern});
    CAPTURE(pattern, r.err);
    REQUIRE(r.status == 0);
    const std::string g = slurp(out);
    CHECK(g.find("; fill-pattern = " + pattern + "\n") != std::string::npos);
    infill[pattern] = internal_infill_length(g);
  }
  CAPTURE(infill["rectilinear"], infill["gyroid"], infill["cubic"]);
  REQUIRE(infill["rectilinear"] > 0);
  // The same density, the same material per area: gyroid's length per area varies with z
  // (0.90-1.13 of rectilinear's, 0.955 on average), and each pattern's connectors add their own.
  CHECK(infill["gyroid"] / infill["rectilinear"] == Approx(1.0).margin(0.2));
  CHECK(infill["cubic"] / infill["rectilinear"] == Approx(1.0).margin(0.2));
}

TEST_CASE("the toolpath preview SVG shows the layers asked for", "[cli][gcode]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "-o", d.file("p.svg"),
                              "--layer-height", "0.3", "--preview-layers", "1,20"});
  REQUIRE(r.status == 0);
  const std::string svg = slurp(d.file("p.svg"));
  CHECK(svg.find("<svg") == 0);
  CHECK(svg.find("layer 1, z = 0.200 mm") != std::string::npos);
  CHECK(svg.find("layer 20, z = 5.900 mm") != std::string::npos);
  CHECK(svg.find("<title>Skirt</title>") != std::string::npos);
  CHECK(svg.find("<title>External perimeter</title>") != std::string::npos);
  const auto bad = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "-o", d.file("q.svg"),
                                "--layer-height", "0.3", "--preview-layers", "1,99"});
  CHECK(bad.status == 1);
  CHECK(bad.err == "error: --preview-layers: layer 99 is not between 1 and 40\n");
  CHECK(slurp(d.file("q.svg")).empty());
}

TEST_CASE("G-code output is byte-identical for any thread count, density as 20% or 0.2", "[cli][gcode]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("1.gcode"), "--threads", "1", "--layer-height", "0.3",
                       "--fill-density", "20%"})
              .status == 0);
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("2.gcode"), "--threads", "2", "--layer-height", "0.3",
                       "--fill-density", "0.2"})
              .status == 0);
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("3.gcode"), "--threads", "2", "--layer-height", "0.3",
                       "--fill-density", "20%"})
              .status == 0);
  CHECK(slurp(d.file("1.gcode")) == slurp(d.file("3.gcode")));  // whole files
  const std::string a = slurp(d.file("1.gcode")), b = slurp(d.file("2.gcode"));
  // The header lists the settings given, which differ in spelling only: compare from G21 on.
  CHECK(a.substr(a.find("G21")) == b.substr(b.find("G21")));
}

TEST_CASE("profiles: PrusaSlicer keys, later files and the command line win", "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  spit(d.file("printer.ini"),
       "# printer\n[print]\nbed_shape = 0x0,250x0,250x210,0x210\ntemperature = 200\n"
       "gcode_flavor = klipper\nretract_length = 1.5\n");
  spit(d.file("material.ini"), "temperature = 240\nbed_temperature = 90\n");
  const auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("p.gcode"), "--layer-height", "0.3", "--load",
                              d.file("printer.ini"), "--load", d.file("material.ini"), "--bed-temperature", "100"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string g = slurp(d.file("p.gcode"));
  CHECK(g.find("M109 S240") != std::string::npos);  // material.ini over printer.ini
  CHECK(g.find("M190 S100") != std::string::npos);  // the command line over both
  CHECK(g.find("SET_PRINT_STATS_INFO") != std::string::npos);
  CHECK(g.find("G1 E-1.5") != std::string::npos);
  CHECK(g.find("G1 X0 Y210") != std::string::npos);  // parked at the bed's back edge
}

TEST_CASE("G-code bad input: each a one-line error naming the cause, no file written", "[cli][gcode][bad]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  spit(d.file("bad.ini"), "temperature = 210\nfill_densty = 30%\n");
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"--load", d.file("bad.ini")},
       "error: " + d.file("bad.ini") + ":2: unknown key 'fill_densty' (did you mean 'fill_density'?)\n"},
      {{"--fill-density", "120%"}, "error: --fill-density: expected 0-100% or 0-1, got '120%'\n"},
      {{"--fill-pattern", "honeycomb"},
       "error: unknown fill pattern 'honeycomb', expected rectilinear, grid, concentric, gyroid or cubic (an option "
       "on the command line overrides a profile's)\n"},
      {{"--gcode-flavor", "sailfish"},
       "error: unknown G-code flavor 'sailfish', expected marlin, marlin2, reprap or klipper (an option on the command "
       "line "
       "overrides a profile's)\n"},
      {{"--seam-position", "spiral"},
       "error: unknown seam position 'spiral', expected aligned, nearest, rear or random (an option on the command "
       "line overrides a profile's)\n"},
      {{"--start-gcode", d.file("missing.gcode")},
       "error: " + d.file("missing.gcode") + ": cannot open the --start-gcode file\n"},
      {{"--layer-height", "0.5"},
       "error: --layer-height / --first-layer-height: at most the nozzle diameter (0.400000 mm)\n"},
  };
  // The part's size is the MLS contours' (the box is 30 x 24 mm; its corners round over h).
  {
    const auto r =
        run_mlslice({"slice", d.file("b.ply"), "-o", d.file("out.gcode"), "--bed-shape", "0x0,20x0,20x20,0x20"});
    CHECK(r.status == 1);
    const std::string head = "error: " + d.file("b.ply") + ": the part (30.",
                      tail = " mm) placed at 10.0,10.0 does not fit the bed (20.0 x 20.0 mm)\n";
    CHECK(r.err.rfind(head, 0) == 0);
    REQUIRE(r.err.size() > tail.size());
    CHECK(r.err.substr(r.err.size() - tail.size()) == tail);
    CHECK(slurp(d.file("out.gcode")).empty());
  }
  for (const Case& c : cases) {
    std::vector<std::string> args = {"slice", d.file("b.ply"), "-o", d.file("out.gcode")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_mlslice(args);
    CAPTURE(c.args);
    CHECK(r.status == 1);
    CHECK(r.err == c.error);
    CHECK(slurp(d.file("out.gcode")).empty());
  }
}

TEST_CASE("a saved profile (--save) writes the effective settings, and --load of it gives the same G-code", "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "5000", "-o", d.file("b.ply")}).status == 0);
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("1.gcode"), "--layer-height", "0.3", "--perimeters", "3",
                       "--fill-density", "30%", "--fill-angle", "33.3333333333", "--save", d.file("used.ini")})
              .status == 0);
  const std::string ini = slurp(d.file("used.ini"));
  CHECK(ini.find("\nperimeters = 3\n") != std::string::npos);
  CHECK(ini.find("\nfill_density = 30%\n") != std::string::npos);
  CHECK(ini.find("\nfill_angle = 33.3333333333\n") != std::string::npos);
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("2.gcode"), "--load", d.file("used.ini")}).status == 0);
  CHECK(slurp(d.file("1.gcode")) == slurp(d.file("2.gcode")));
}

TEST_CASE("G-code placement: the part's bounding box is centred on --center", "[cli][gcode]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  const double cx = 70.0, cy = 130.0, width = 0.45;
  REQUIRE(run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--layer-height", "0.3", "--center", "70,130",
                       "--extrusion-width", "0.45"})
              .status == 0);
  // The extruding moves of the external perimeters (not the skirt around the part).
  std::istringstream in(slurp(d.file("b.gcode")));
  std::string type;
  double x = 0, y = 0, lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(";TYPE:", 0) == 0) type = line.substr(6);
    if (line.rfind("G1 ", 0) != 0) continue;
    std::istringstream words(line.substr(3));
    bool extrudes = false;
    for (std::string w; words >> w && w[0] != ';';) {
      if (w[0] == 'X') x = std::stod(w.substr(1));
      if (w[0] == 'Y') y = std::stod(w.substr(1));
      if (w[0] == 'E' && std::stod(w.substr(1)) > 0) extrudes = true;
    }
    if (!extrudes || type != "External perimeter") continue;
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  CAPTURE(lo_x, hi_x, lo_y, hi_y);
  CHECK(std::abs(0.5 * (lo_x + hi_x) - cx) < width);
  CHECK(std::abs(0.5 * (lo_y + hi_y) - cy) < width);
  // ... and it is the part: the 30 x 24 mm box less half a bead on each side, within 1 mm:
  // at 8000 samples h is 1.5 mm (the sharp edges read as noise) and the MLS contours
  // overshoot the box's edges by up to 0.78 mm (measured with inspect: y up to 12.78 for
  // 12), which is the sharp-edge accuracy defect docs/slicing.md describes.
  CHECK(hi_x - lo_x == Approx(30.0 - width).margin(1.0));
  CHECK(hi_y - lo_y == Approx(24.0 - width).margin(1.0));
}

namespace {

// Two boxes 40 mm apart in one cloud: two separate parts.
void two_boxes(const TempDir& d, const std::string& path) {
  REQUIRE(run_mlslice({"sample", "box", "-n", "8000", "-o", d.file("box.xyz")}).status == 0);
  std::ifstream in(d.file("box.xyz"));
  std::ofstream out(path);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  for (int copy = 0; copy < 2; ++copy)
    for (const std::string& row : rows) {
      std::istringstream r(row);
      double v[6];
      for (double& x : v) r >> x;
      out.precision(17);
      out << v[0] + 40.0 * copy << " " << v[1] << " " << v[2] << " " << v[3] << " " << v[4] << " " << v[5] << "\n";
    }
}

}  // namespace

TEST_CASE("G-code for print hosts: thumbnails, progress by time, objects a host can cancel", "[cli][gcode][host]") {
  TempDir d;
  two_boxes(d, d.file("two.xyz"));
  for (const std::string flavor : {"marlin", "klipper"}) {
    CAPTURE(flavor);
    const std::string g = d.file("two-" + flavor + ".gcode");
    const auto r = run_mlslice({"slice", d.file("two.xyz"), "-o", g, "--layer-height", "0.3", "--gcode-flavor", flavor,
                                "--thumbnails", "16x16,220x124", "--gcode-label-objects"});
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    const auto c = run_program("/usr/bin/python3", {MLSLICE_TESTS_DIR "/apps/check_gcode_host.py", g});
    CAPTURE(c.out, c.err);
    REQUIRE(c.status == 0);
    // Both thumbnails decode at their sizes as RGBA (colour type 6), with the part drawn.
    const auto thumbs = report_lines(c.out, "thumbnail");
    REQUIRE(thumbs.size() == 2);
    CHECK(thumbs[0][0] + "x" + thumbs[0][1] == "16x16");
    CHECK(thumbs[1][0] + "x" + thumbs[1][1] == "220x124");
    for (const auto& t : thumbs) {
      CHECK(t[3] == "6");
      CHECK(std::stoi(t[4]) > 0);
    }
    // M73 from P0 with the whole time left to P100 R0, P rising and R falling.
    const auto progress = report_lines(c.out, "progress").at(0);
    CHECK(std::stoi(progress[0]) > 40);  // one a layer (41 layers) and the last
    CHECK(progress[1].rfind("P0R", 0) == 0);
    CHECK(progress[1] != "P0R0");
    CHECK(progress[2] == "P100R0");
    CHECK(progress[3] == "yes");
    // Two objects; every extrusion but the skirt's in one of them, inside its outline.
    CHECK(report_lines(c.out, "objects").at(0).at(0) == "2");
    const auto objects = report_lines(c.out, "object");
    REQUIRE(objects.size() == 2);
    CHECK(objects[0][0] == "two_1");
    CHECK(objects[1][0] == "two_2");
    for (const auto& o : objects) {
      CHECK(std::stoi(o[1]) > 1000);
      CHECK(o[2] == o[1]);
    }
    CHECK(report_lines(c.out, "outside").at(0).at(0) == "0");
    const std::string text = slurp(g);
    if (flavor == "marlin") {
      CHECK(text.find("\nM486 T2\n") != std::string::npos);
      CHECK(text.find("\n; printing object two_1\nM486 S0\n") != std::string::npos);
      CHECK(text.find("\n; stop printing object two_2\nM486 S-1\n") != std::string::npos);
    } else {
      CHECK(text.find("\nEXCLUDE_OBJECT_DEFINE NAME=two_1 CENTER=") != std::string::npos);
      CHECK(text.find("\nEXCLUDE_OBJECT_START NAME=two_2\n") != std::string::npos);
    }
  }
}

TEST_CASE("thumbnail sizes and machine limits: bad values are one-line errors", "[cli][gcode][bad]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  const BadCases cases = {
      {{"--thumbnails", "16x16,0x20"},
       "error: --thumbnails: '0x20', expected WxH with 1 to 1024 pixels a side (e.g. 220x124)\n"},
      {{"--thumbnails", "big"},
       "error: --thumbnails: 'big', expected WxH with 1 to 1024 pixels a side (e.g. 220x124)\n"},
      {{"--machine-max-acceleration-x", "fast"},
       "error: the argument ('fast') for option '--machine-max-acceleration-x' is invalid\n"},
      {{"--machine-max-jerk-x", "-1"}, "error: --machine-max-jerk-x: expected 0 or more, got -1\n"},
      {{"--min-print-speed", "0"},
       "error: --slowdown-below-layer-time: expected 0 or more s, --min-print-speed: a positive mm/s\n"},
  };
  check_one_line_errors(d.file("b.ply"), d.file("out.gcode"), cases);
}

TEST_CASE("a full PrusaSlicer configuration loads: its keys used or listed, its start and end G-code evaluated", "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  const std::string mk3s = MLSLICE_TESTS_DIR "/data/prusaslicer/mk3s-quality-pla.ini";
  // As it is, with its gyroid infill ...
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", mk3s});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(slurp(d.file("b.gcode")).find("; fill-pattern = gyroid\n") != std::string::npos);
  // ... and with the command line's pattern over the profile's.
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", mk3s, "--fill-pattern", "rectilinear"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  // One warning lists what is not implemented, post_process among it.
  const std::string head =
      "warning: 145 PrusaSlicer setting(s) in the profiles are not implemented and were ignored "
      "(post_process among them: a profile runs no program): avoid_crossing_perimeters, ";
  CHECK(r.err.rfind(head, 0) == 0);
  CHECK(r.err.find(" overhangs,") == std::string::npos);  // the profile's overhangs = 1 is used
  const std::string g = slurp(d.file("b.gcode"));
  // The profile's start G-code with its placeholders and {if} blocks evaluated ...
  CHECK(g.find("\nM862.3 P \"MK3S\" ; printer model check\nM862.1 P0.4 ; nozzle diameter check\n") != std::string::npos);
  CHECK(g.find("\nM104 S215 ; set extruder temp\nM140 S60 ; set bed temp\n") != std::string::npos);
  CHECK(g.find("\nM221 S95\n") != std::string::npos);  // {if layer_height<0.075}100{else}95{endif}
  // ... and its end G-code: the 12 mm part's top layer at z = 12, lifted by 1 and by 49.
  CHECK(g.find("\nG1 Z13 F720 ; Move print head up\n") != std::string::npos);
  CHECK(g.find("\nG1 Z61 F720 ; Move print head further up\n") != std::string::npos);
  // Its implemented keys take effect: relative E, its 250 x 210 bed (centred at 125, 105),
  // its thumbnail, its object labels; the ignored ones are not in the header.
  CHECK(g.find("\nM83 ; relative E\n") != std::string::npos);
  CHECK(g.find("; thumbnail begin 160x120 ") != std::string::npos);
  CHECK(g.find("\n; printing object b_1\n") != std::string::npos);
  CHECK(g.find("; bed-shape = 0x0,250x0,250x210,0x210\n") != std::string::npos);
  CHECK(g.find("avoid_crossing_perimeters") == std::string::npos);
  CHECK(g.find("; slowdown-below-layer-time = 15\n") != std::string::npos);
  CHECK(g.find("; fill-pattern = rectilinear\n") != std::string::npos);
  // Its accelerations take effect: default 1000, perimeters and the first layer 800.
  CHECK(g.find("; default-acceleration = 1000\n") != std::string::npos);
  CHECK(g.find("\nM204 S800\n") != std::string::npos);
  CHECK(g.find("\nM204 S1000\n") != std::string::npos);
}

TEST_CASE("a profile's post_process is never run, and a typo gets the nearest key", "[cli][gcode][profile][bad]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  const std::string marker = d.file("ran");
  spit(d.file("p.ini"), "post_process = touch " + marker + "\ntemperature = 215,210\ninfill_overlap = 20%\n");
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", d.file("p.ini")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("warning: 1 PrusaSlicer setting(s) in the profiles are not implemented and were ignored "
                   "(post_process among them: a profile runs no program): post_process\n") != std::string::npos);
  CHECK(!std::filesystem::exists(marker));
  const std::string g = slurp(d.file("b.gcode"));
  CHECK(g.find("; temperature = 215\n") != std::string::npos);  // the first extruder's of "215,210"
  CHECK(g.find("; infill-overlap = 0.2\n") != std::string::npos);
  spit(d.file("t.ini"), "temprature = 215\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("t.ini")});
  CHECK(r.err == "error: " + d.file("t.ini") + ":1: unknown key 'temprature' (did you mean 'temperature'?)\n");
  spit(d.file("n.ini"), "first_layer_height = thick\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("n.ini")});
  CHECK(r.err == "error: " + d.file("n.ini") + ":1: first_layer_height = thick: expected a number\n");
  spit(d.file("s.ini"), "perimeter_speed = 50%\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("s.ini")});
  CHECK(r.err ==
        "error: " + d.file("s.ini") + ":1: perimeter_speed = 50%: a percentage is not taken here, expected a number\n");
  spit(d.file("p.ini"), "solid_infill_speed = fast%\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("p.ini")});
  CHECK(r.err == "error: " + d.file("p.ini") +
                     ":1: solid_infill_speed = fast%: expected a positive speed in mm/s or a percentage\n");
  spit(d.file("m.ini"), "start_gcode = M104 S{if temperature > 200}1\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("m.ini")});
  CHECK(r.err == "error: " + d.file("m.ini") + ": start_gcode, the G-code template: an {if} has no {endif}\n");
  CHECK(slurp(d.file("c.gcode")).empty());
}

TEST_CASE("a profile's machine values and the same values on the command line give the same bytes", "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "6000", "-o", d.file("b.ply")}).status == 0);
  // PrusaSlicer's spelling and lists, as its --save writes them.
  spit(d.file("m.ini"),
       "bed_shape = 0x0,250x0,250x210,0x210\nnozzle_diameter = 0.6\nfilament_diameter = 2.85\ntemperature = 230,230\n"
       "bed_temperature = 85\nretract_length = 1.2\nretract_speed = 40\nretract_lift = 0.3\n"
       "retract_before_travel = 3\nfan_speed = 60\nperimeter_speed = 50\nexternal_perimeter_speed = 30\n"
       "infill_speed = 90\ntravel_speed = 150\nmax_print_height = 210\nmachine_max_acceleration_extruding = 1000,800\n"
       "slowdown_below_layer_time = 12\nmin_print_speed = 12\n");
  const auto a = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("a.gcode"), "--load", d.file("m.ini"),
                              "--layer-height", "0.3"});
  const auto b = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--layer-height", "0.3",
                              "--bed-shape", "0x0,250x0,250x210,0x210", "--nozzle-diameter", "0.6",
                              "--filament-diameter", "2.85", "--temperature", "230", "--bed-temperature", "85",
                              "--retract-length", "1.2", "--retract-speed", "40", "--retract-lift", "0.3",
                              "--retract-before-travel", "3", "--fan-speed", "60", "--perimeter-speed", "50",
                              "--external-perimeter-speed", "30", "--infill-speed", "90", "--travel-speed", "150",
                              "--machine-max-acceleration-extruding", "1000", "--slowdown-below-layer-time", "12",
                              "--min-print-speed", "12"});
  CAPTURE(a.err, b.err);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  CHECK(a.err.find("were ignored: max_print_height\n") != std::string::npos);  // not an mlslice setting
  const std::string ga = slurp(d.file("a.gcode")), gb = slurp(d.file("b.gcode"));
  CHECK(ga.find("M104 S230") != std::string::npos);
  CHECK((ga == gb));
}

TEST_CASE("speeds as PrusaSlicer's percentages: of the perimeters, of the infill, of each feature on the first layer",
          "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  // External perimeters 50 % of 40, solid infill 50 % of 60, top solid infill 50 % of that,
  // the first layer 50 % of each feature's speed: the same bytes (settings header aside) as
  // the resolved speeds given in mm/s.
  spit(d.file("s.ini"),
       "perimeter_speed = 40\nexternal_perimeter_speed = 50%\ninfill_speed = 60\nsolid_infill_speed = 50%\n"
       "top_solid_infill_speed = 50%\nfirst_layer_speed = 50%\n");
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("p.gcode"), "--load", d.file("s.ini"), "--cooling=0"});
  REQUIRE(r.status == 0);
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("a.gcode"), "--perimeter-speed", "40",
                   "--external-perimeter-speed", "20", "--infill-speed", "60", "--solid-infill-speed", "30",
                   "--top-solid-infill-speed", "15", "--first-layer-speed", "50%", "--cooling=0"});
  REQUIRE(r.status == 0);
  auto body = [](const std::string& g) {
    std::istringstream in(g);
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (line.rfind("; ", 0) != 0) out += line + "\n";
    return out;
  };
  const std::string p = slurp(d.file("p.gcode"));
  CHECK(body(p) == body(slurp(d.file("a.gcode"))));
  CHECK(p.find("; external-perimeter-speed = 50%\n") != std::string::npos);
  // The first layer's external perimeter at 50 % of 20 mm/s: F600.
  const std::size_t first = p.find(";TYPE:External perimeter");
  REQUIRE(first != std::string::npos);
  const std::size_t extrude = p.find(" E", p.find("\nG1 ", first));
  CHECK(p.substr(extrude, p.find('\n', extrude) - extrude).find(" F600") != std::string::npos);
  // Bad values are one line naming the option.
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("x.gcode"), "--external-perimeter-speed", "0%"});
  CHECK(r.err == "error: --external-perimeter-speed: '0%', expected a positive speed in mm/s or a percentage\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("x.gcode"), "--solid-infill-speed", "fast"});
  CHECK(r.err == "error: --solid-infill-speed: expected a number, got 'fast'\n");
  CHECK_FALSE(std::filesystem::exists(d.file("x.gcode")));
}

TEST_CASE("a profile's before_layer_gcode and layer_gcode run at every layer change with layer_num and layer_z",
          "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  // PrusaSlicer's MK3S templates, and a Klipper-style layer counter.
  spit(d.file("l.ini"),
       "before_layer_gcode = ;BEFORE_LAYER_CHANGE\\nG92 E0.0\\n;[layer_z]\\n\\n\n"
       "layer_gcode = ;AFTER_LAYER_CHANGE\\n;{layer_num + 1} of [total_layer_count]\\n\n");
  const auto r = run_mlslice(
      {"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", d.file("l.ini"), "--layer-height", "0.2"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("before_layer_gcode") == std::string::npos);  // used, not listed as ignored
  const std::string g = slurp(d.file("b.gcode"));
  // Layer 2 (z 0.4 with a 0.2 mm first layer): before its Z move, then after it.
  const std::size_t before = g.find(";BEFORE_LAYER_CHANGE\nG92 E0.0\n;0.4\n");
  REQUIRE(before != std::string::npos);
  const std::size_t move = g.find("G1 Z0.4", before);
  REQUIRE(move != std::string::npos);
  const std::size_t after = g.find(";AFTER_LAYER_CHANGE\n;2 of 60\n", move);
  CHECK(after != std::string::npos);
  CHECK(after < g.find(";LAYER_CHANGE", move));
  std::size_t count = 0;
  for (std::size_t at = 0; (at = g.find(";AFTER_LAYER_CHANGE\n", at)) != std::string::npos; ++at) ++count;
  CHECK(count == 60);
  // A fault in them is an error naming the profile and the key, nothing written.
  spit(d.file("bad.ini"), "layer_gcode = ;{layer_numb}\n");
  const auto e = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--load", d.file("bad.ini")});
  CHECK(e.status == 1);
  CHECK(e.err.rfind("error: " + d.file("bad.ini") + ": layer_gcode, ", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(d.file("c.gcode")));
}

TEST_CASE("a profile's fan settings: no fan on its first layers, then min, more on short layers",
          "[cli][gcode][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  // PrusaSlicer's PETG fan keys with more fan below 1000 s: every layer of the small box
  // (well under a minute each) gets between min and max, nearer max the shorter it is.
  spit(d.file("f.ini"),
       "fan_always_on = 1\nmin_fan_speed = 30\nmax_fan_speed = 50\nfan_below_layer_time = 1000\n"
       "disable_fan_first_layers = 3\n");
  auto r = run_mlslice(
      {"slice", d.file("b.ply"), "-o", d.file("f.gcode"), "--load", d.file("f.ini"), "--layer-height", "0.2"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string g = slurp(d.file("f.gcode"));
  const std::size_t layer4 = g.find(";LAYER_CHANGE\n;Z:0.8\n");
  REQUIRE(layer4 != std::string::npos);
  CHECK(g.find("\nM106 ") > layer4);                                       // nothing before the fourth layer
  CHECK(g.find("\nM106 ", layer4) < g.find(";LAYER_CHANGE", layer4 + 1));  // on at the fourth
  int fans = 0;
  for (std::size_t at = layer4; (at = g.find("\nM106 S", at)) != std::string::npos; ++at) {
    const int percent = std::atoi(g.c_str() + g.find(" ; fan ", at) + 7);
    CHECK(percent >= 47);  // 50 - 20 x (layer time - 5 s) / 995 s, the layers under 250 s
    CHECK(percent <= 50);
    ++fans;
  }
  CHECK(fans >= 1);
  // Long layers (a threshold of 1 s for the slow-down and the fan): min from the fourth.
  spit(d.file("l.ini"),
       "fan_always_on = 1\nmin_fan_speed = 30\nmax_fan_speed = 50\nfan_below_layer_time = 1\n"
       "disable_fan_first_layers = 3\nslowdown_below_layer_time = 1\n");
  r = run_mlslice(
      {"slice", d.file("b.ply"), "-o", d.file("l.gcode"), "--load", d.file("l.ini"), "--layer-height", "0.2"});
  REQUIRE(r.status == 0);
  const std::string l = slurp(d.file("l.gcode"));
  CHECK(l.find("\nM106 S77 ; fan 30 %\n") > l.find(";LAYER_CHANGE\n;Z:0.8\n"));
  CHECK(l.find("\nM106 S128") == std::string::npos);
  // Bad values are one line.
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("x.gcode"), "--max-fan-speed", "150"});
  CHECK(r.err == "error: --max-fan-speed: 150.000000, expected 0 to 100 (percent)\n");
}

namespace {

// One extruding or travelling G1 move of a G-code, with the layer's z and the path type.
struct Move {
  double z = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0, feed = 0;
  bool extrudes = false;
  std::string type;
};

std::vector<Move> xy_moves(const std::string& gcode) {
  std::vector<Move> out;
  std::istringstream in(gcode);
  double z = 0, x = 0, y = 0, f = 0;
  std::string type;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(";Z:", 0) == 0) z = std::stod(line.substr(3));
    if (line.rfind(";TYPE:", 0) == 0) type = line.substr(6);
    if (line.rfind("G1 ", 0) != 0) continue;
    Move m{z, x, y, x, y, f, false, type};
    std::istringstream words(line.substr(3));
    for (std::string w; words >> w && w[0] != ';';) {
      if (w[0] == 'X') m.x1 = std::stod(w.substr(1));
      if (w[0] == 'Y') m.y1 = std::stod(w.substr(1));
      if (w[0] == 'F') f = m.feed = std::stod(w.substr(1));
      if (w[0] == 'E') m.extrudes = true;
    }
    if (m.x1 != x || m.y1 != y) out.push_back(m);
    x = m.x1, y = m.y1;
  }
  return out;
}

}  // namespace

TEST_CASE("an arch sliced to G-code: bridge lines across its gap at bridge_speed, the bridge fan around them",
          "[cli][gcode][bridge]") {
  TempDir d;
  const auto p = run_program(MLSLICE_CORPUS_TOOL, {"prepare", MLSLICE_TESTS_DIR "/data/bridge/arch.stl", d.file("arch"),
                                                   "--points", "8000", "--seed", "1"});
  REQUIRE(p.status == 0);
  // Scaled to a 150 mm diagonal: 122 x 81 x 32 mm, the gap 40.6 mm wide in x, its ceiling
  // at 20.3 mm. The layers' fan at 35 %, bridges at 100 % and 40 mm/s.
  const auto r = run_mlslice({"slice", d.file("arch.ply"), "-o", d.file("a.gcode"), "--layer-height", "0.3",
                              "--first-layer-height", "0.3", "--min-fan-speed", "35", "--max-fan-speed", "35",
                              "--bridge-speed", "40"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string g = slurp(d.file("a.gcode"));
  CHECK(g.find("; bridge-speed = 40\n") != std::string::npos);
  // Over the gap (x 79.6 to 120.3 on the bed, narrower where the sampled ceiling's corners
  // round it): lines across it, within 5° of x, on the layers that close it; every bridge
  // extrusion at 40 mm/s.
  int across = 0, bridge_moves = 0;
  for (const Move& m : xy_moves(g)) {
    if (m.type != "Bridge infill" || !m.extrudes) continue;
    ++bridge_moves;
    CHECK(m.feed == 2400);
    const double off_x = std::abs(std::atan2(m.y1 - m.y0, m.x1 - m.x0)) * 180.0 / 3.14159265358979;
    const bool spans = std::min(m.x0, m.x1) < 85.0 && std::max(m.x0, m.x1) > 115.0;
    if (m.z > 19.5 && m.z < 21.5 && spans && std::min(off_x, 180.0 - off_x) < 5.0) ++across;
  }
  CHECK(bridge_moves > 100);
  CHECK(across > 40.0 / 0.45);  // one every 0.45 mm over half of the 81 mm depth, or more
  // Each run of bridge paths (bridge infill, or an overhang run of a perimeter loop): the
  // bridge fan right after the travel to it (no extrusion between), the layer's 35 % right
  // after its last line.
  const auto bridge_type = [&](std::size_t t) {
    return g.compare(t, 21, "\n;TYPE:Bridge infill\n") == 0 || g.compare(t, 26, "\n;TYPE:Overhang perimeter\n") == 0;
  };
  std::size_t runs = 0;
  for (std::size_t at = 0; (at = g.find("\nM106 S255 ; bridge fan 100 %\n", at)) != std::string::npos; ++at) {
    ++runs;
    const std::size_t type = g.rfind("\n;TYPE:", at);
    CHECK(bridge_type(type));
    const std::size_t back = g.find("\nM106 S89 ; fan 35 %\n", at);
    REQUIRE(back != std::string::npos);
    for (std::size_t t = g.find("\n;TYPE:", at); t < back; t = g.find("\n;TYPE:", t + 1))
      CHECK(bridge_type(t));  // nothing but bridges before the fan is back
  }
  CHECK(runs >= 10);
  // The fan back at 35 % after every run, and once at layer 2 (the layers' own fan).
  std::size_t restored = 0;
  for (std::size_t at = 0; (at = g.find("\nM106 S89 ; fan 35 %\n", at)) != std::string::npos; ++at) ++restored;
  CHECK(restored == runs + 1);
}

TEST_CASE("ensure_vertical_shell_thickness: off by default, on from a profile, a bad value a one-line error",
          "[cli][gcode][shells][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode")});
  REQUIRE(r.status == 0);
  CHECK(slurp(d.file("b.gcode")).find("; ensure-vertical-shell-thickness = 0\n") != std::string::npos);
  spit(d.file("p.ini"), "ensure_vertical_shell_thickness = 1\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", d.file("p.ini")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("ensure_vertical_shell_thickness") == std::string::npos);  // not ignored
  CHECK(slurp(d.file("b.gcode")).find("; ensure-vertical-shell-thickness = 1\n") != std::string::npos);
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("c.gcode"), "--ensure-vertical-shell-thickness", "maybe"});
  CHECK(r.status == 1);
  CHECK(r.err ==
        "error: the argument ('maybe') for option '--ensure-vertical-shell-thickness' is invalid. Valid choices are "
        "'on|off', 'yes|no', '1|0' and 'true|false'\n");
  CHECK_FALSE(std::filesystem::exists(d.file("c.gcode")));
}

TEST_CASE("a profile's bridge settings take effect, bad ones are one-line errors", "[cli][gcode][bridge][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  spit(d.file("p.ini"),
       "bridge_speed = 25\nbridge_flow_ratio = 0.95\nbridge_fan_speed = 80,80\nbridge_angle = 30\nthick_bridges = 0\n");
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", d.file("p.ini")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("bridge") == std::string::npos);  // none of them ignored
  const std::string g = slurp(d.file("b.gcode"));
  for (const char* key : {"; bridge-speed = 25\n", "; bridge-flow-ratio = 0.95\n", "; bridge-fan-speed = 80\n",
                          "; bridge-angle = 30\n", "; thick-bridges = 0\n"})
    CHECK(g.find(key) != std::string::npos);
  // The box's first solid layer under its top is bridged over the sparse infill: flat beads
  // (thin bridges) of the extrusion width at 25 mm/s.
  const std::size_t bridge = g.find("\n;TYPE:Bridge infill\n;WIDTH:0.45\n");
  REQUIRE(bridge != std::string::npos);
  CHECK(g.find(" F1500\n", bridge) < g.find(";TYPE:", bridge + 2));
  const BadCases cases = {
      {{"--bridge-speed", "0"}, "error: --bridge-speed: expected a positive speed in mm/s, got 0\n"},
      {{"--bridge-speed", "50%"}, "error: the argument ('50%') for option '--bridge-speed' is invalid\n"},
      {{"--bridge-flow-ratio", "3"}, "error: --bridge-flow-ratio: expected more than 0 and at most 2, got 3\n"},
      {{"--bridge-fan-speed", "150"}, "error: --bridge-fan-speed: 150.000000, expected 0 to 100 (percent)\n"},
      {{"--bridge-angle", "-10"},
       "error: --bridge-angle: expected 0 (automatic) or a direction of more than 0 degrees, got -10\n"},
  };
  check_one_line_errors(d.file("b.ply"), d.file("x.gcode"), cases);
  // A percentage in a profile's bridge_speed names the file and line, as PrusaSlicer takes none there.
  spit(d.file("q.ini"), "bridge_speed = 50%\n");
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("x.gcode"), "--load", d.file("q.ini")});
  CHECK(r.err ==
        "error: " + d.file("q.ini") + ":1: bridge_speed = 50%: a percentage is not taken here, expected a number\n");
}

namespace {

// The footer's "estimated printing time (normal mode) = 1h 2m 3s" in seconds (-1: none).
double estimated_seconds(const std::string& gcode) {
  const std::string key = "; estimated printing time (normal mode) = ";
  const std::size_t at = gcode.find(key);
  if (at == std::string::npos) return -1;
  std::istringstream in(gcode.substr(at + key.size(), gcode.find('\n', at) - at - key.size()));
  double total = 0;
  for (std::string word; in >> word;) {
    const double v = std::stod(word.substr(0, word.size() - 1));
    const char unit = word.back();
    total += unit == 'd' ? 86400 * v : unit == 'h' ? 3600 * v : unit == 'm' ? 60 * v : v;
  }
  return total;
}

// The M204 value in force before the first extruding move after each `;TYPE:` line, by type
// and layer ("Perimeter@2"); 0 where none was written yet.
std::map<std::string, long> accelerations_by_type(const std::string& gcode) {
  std::map<std::string, long> out;
  std::istringstream in(gcode);
  long in_force = 0;
  int layer = 0;
  std::string type;
  for (std::string line; std::getline(in, line);) {
    if (line == ";LAYER_CHANGE") ++layer;
    if (line.rfind("M204 ", 0) == 0) in_force = std::stol(line.substr(6));
    if (line.rfind(";TYPE:", 0) == 0) type = line.substr(6);
    const bool extrudes = line.rfind("G1 X", 0) == 0 && line.find(" E") != std::string::npos;
    if (extrudes && !type.empty()) {
      out.emplace(type + "@" + std::to_string(layer), in_force);
      type.clear();
    }
  }
  return out;
}

}  // namespace

TEST_CASE("per-feature accelerations: from a profile, M204 per feature and the default after, in the estimate",
          "[cli][gcode][acceleration][profile]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "3000", "-o", d.file("b.ply")}).status == 0);
  spit(d.file("p.ini"),
       "default_acceleration = 1000\nperimeter_acceleration = 800\ninfill_acceleration = 1400\n"
       "bridge_acceleration = 500\nfirst_layer_acceleration = 600\n");
  auto r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("b.gcode"), "--load", d.file("p.ini")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("acceleration") == std::string::npos);  // none of them ignored
  const std::string g = slurp(d.file("b.gcode"));
  const auto acc = accelerations_by_type(g);
  CHECK(acc.at("Skirt@1") == 600);  // everything on the first layer
  CHECK(acc.at("External perimeter@1") == 600);
  CHECK(acc.at("External perimeter@5") == 800);
  CHECK(acc.at("Perimeter@5") == 800);
  CHECK(acc.at("Internal infill@5") == 1400);
  CHECK(acc.at("Solid infill@2") == 1400);
  bool bridged = false;
  for (const auto& [key, value] : acc) {
    if (key.rfind("Bridge infill@", 0) != 0) continue;
    CHECK(value == 500);
    bridged = true;
  }
  CHECK(bridged);
  // Marlin legacy: M204 S; the default again after each path (travels run at it).
  CHECK(g.find("\nM204 S1000\n") != std::string::npos);
  CHECK(g.find("\nM204 P") == std::string::npos);
  // Marlin 2 and RepRap: M204 P (the travel acceleration left as it is).
  r = run_mlslice(
      {"slice", d.file("b.ply"), "-o", d.file("m2.gcode"), "--load", d.file("p.ini"), "--gcode-flavor", "marlin2"});
  REQUIRE(r.status == 0);
  const std::string m2 = slurp(d.file("m2.gcode"));
  CHECK(m2.find("\nM204 P800\n") != std::string::npos);
  CHECK(m2.find("\nM204 S") == std::string::npos);
  // Without them (PrusaSlicer's default 0): no M204; lower accelerations take longer.
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("none.gcode")});
  REQUIRE(r.status == 0);
  const std::string none = slurp(d.file("none.gcode"));
  CHECK(none.find("M204") == std::string::npos);
  r = run_mlslice({"slice", d.file("b.ply"), "-o", d.file("slow.gcode"), "--default-acceleration", "300"});
  REQUIRE(r.status == 0);
  const std::string slow = slurp(d.file("slow.gcode"));
  CHECK(slow.find("\nM204 S300\n") != std::string::npos);
  CHECK(estimated_seconds(slow) > estimated_seconds(none));
  CHECK(estimated_seconds(g) > estimated_seconds(none));  // 500-1400 under the 1500 limit
  CHECK(estimated_seconds(slow) > estimated_seconds(g));
  const BadCases cases = {
      {{"--bridge-acceleration", "-5"}, "error: --bridge-acceleration: expected 0 (unchanged) or more mm/s², got -5\n"},
      {{"--default-acceleration", "fast"},
       "error: the argument ('fast') for option '--default-acceleration' is invalid\n"},
      {{"--first-layer-acceleration", "nan"},
       "error: --first-layer-acceleration: expected 0 (unchanged) or more mm/s², got nan\n"},
  };
  check_one_line_errors(d.file("b.ply"), d.file("x.gcode"), cases);
}

TEST_CASE("overhangs: a sphere's lower half gets overhang perimeters, none with --overhangs 0, a bad value an error",
          "[cli][gcode][overhang]") {
  TempDir d;
  // A sampled sphere (no arch or mushroom among the sample shapes): below its equator each
  // layer reaches out beyond the one under it.
  REQUIRE(run_mlslice({"sample", "sphere", "-n", "3000", "-o", d.file("s.ply")}).status == 0);
  auto r = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("s.gcode")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  std::string g = slurp(d.file("s.gcode"));
  CHECK(g.find("\n;TYPE:Overhang perimeter\n") != std::string::npos);
  CHECK(g.find("; overhangs = 1\n") != std::string::npos);
  r = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("off.gcode"), "--overhangs", "0"});
  REQUIRE(r.status == 0);
  g = slurp(d.file("off.gcode"));
  CHECK(g.find(";TYPE:Overhang perimeter") == std::string::npos);
  CHECK(g.find("; overhangs = 0\n") != std::string::npos);
  // PrusaSlicer's key in a profile takes effect (not reported as ignored).
  spit(d.file("p.ini"), "overhangs = 0\n");
  r = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("p.gcode"), "--load", d.file("p.ini")});
  REQUIRE(r.status == 0);
  CHECK(r.err.find("overhangs") == std::string::npos);
  CHECK(slurp(d.file("p.gcode")).find(";TYPE:Overhang perimeter") == std::string::npos);
  r = run_mlslice({"slice", d.file("s.ply"), "-o", d.file("x.gcode"), "--overhangs", "maybe"});
  CHECK(r.status == 1);
  CHECK(r.err ==
        "error: the argument ('maybe') for option '--overhangs' is invalid. Valid choices are 'on|off', 'yes|no', "
        "'1|0' and 'true|false'\n");
  CHECK_FALSE(std::filesystem::exists(d.file("x.gcode")));
}
