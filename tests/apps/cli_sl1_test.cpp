// mlslice slice ... -o part.sl1: the resin archive of Prusa's SL1/SL1S, read back by
// Python's zipfile (tests/apps/check_sl1.py) and compared layer by layer with PrusaSlicer
// 2.5's own archive of the same part (tests/data/sl1/, a subset of its layers).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>

#include "support/report_lines.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

CommandResult check_sl1(const std::vector<std::string>& archives) {
  std::vector<std::string> args = {MLSLICE_TESTS_DIR "/apps/check_sl1.py"};
  args.insert(args.end(), archives.begin(), archives.end());
  return run_program("/usr/bin/python3", args);
}

}  // namespace

TEST_CASE("an SL1 archive of the sampled box with a hole matches PrusaSlicer's", "[cli][sl1]") {
  // The reference: `mlslice sample box-hole --mesh` sliced by PrusaSlicer 2.5 with the
  // bundled SL1 presets "0.1 Fast" and "Prusa Orange Tough @0.1", supports and pad off
  // (tests/data/sl1/README.md); ours slices 100k points sampled from the same shape.
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "100000", "-o", d.file("box-hole.ply")}).status == 0);
  const auto r = run_mlslice({"slice", d.file("box-hole.ply"), "-o", d.file("box-hole.sl1"), "--layer-height", "0.1"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("SL1 archive: 120 layers of 0.1 mm (120 fast, 0 slow tilt)") != std::string::npos);
  const auto c = check_sl1({d.file("box-hole.sl1"), MLSLICE_TESTS_DIR "/data/sl1/box-hole-prusaslicer-layers.sl1"});
  CAPTURE(c.out, c.err);
  REQUIRE(c.status == 0);
  CHECK(joined(report_lines(c.out, "first").at(0)) == "config.ini prusaslicer.ini");
  CHECK(report_lines(c.out, "keys").at(0) == report_lines(c.out, "ref_keys").at(0));
  CHECK(report_lines(c.out, "layers").at(0) == report_lines(c.out, "ref_layers").at(0));
  CHECK(joined(report_lines(c.out, "names_in_order").at(0)) == "yes");
  CHECK(joined(report_lines(c.out, "image").at(0)) == "1440x2560");
  const auto thumbs = report_lines(c.out, "thumbnail");
  REQUIRE(thumbs.size() == 2);
  CHECK(joined(thumbs[0]) == "thumbnail/thumbnail400x400.png 400x400 8 6 crc");
  CHECK(joined(thumbs[1]) == "thumbnail/thumbnail800x480.png 800x480 8 6 crc");
  const auto iou = report_lines(c.out, "iou");
  REQUIRE(iou.size() == 7);
  // Every layer, the first and last too (sliced 0.05 mm from the box's flat faces, where
  // the faces' boundaries are the contours: core/slicer.cpp): 0.995 to 0.9999 measured.
  for (const auto& layer : iou) {
    CAPTURE(layer);
    CHECK(std::stod(layer.at(1)) >= 0.97);
  }
}

TEST_CASE("an SL1S archive: its display, its model and elephant-foot compensation", "[cli][sl1]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "20000", "-o", d.file("box.ply")}).status == 0);
  // The extension says the printer (--printer-model SL1S agrees with it).
  const auto r = run_mlslice({"slice", d.file("box.ply"), "-o", d.file("box.sl1s")});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  // A 12 mm box at 0.05 mm: 240 layers.
  CHECK(r.out.find("SL1S archive: 240 layers of 0.05 mm") != std::string::npos);
  const auto c = check_sl1({d.file("box.sl1s")});
  CAPTURE(c.out, c.err);
  REQUIRE(c.status == 0);
  CHECK(joined(report_lines(c.out, "image").at(0)) == "1620x2560");
  CHECK(joined(report_lines(c.out, "layers").at(0)) == "240");
}

TEST_CASE("resin archives: bad values are one-line errors, nothing is written", "[cli][sl1][bad]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box", "-n", "5000", "-o", d.file("b.ply")}).status == 0);
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"--printer-model", "SL2"}, "error: --printer-model: 'SL2', expected SL1 or SL1S\n"},
      {{"--layer-height", "0.2"}, "error: --layer-height: 0.2 mm, expected 0.025 to 0.1 mm for the SL1\n"},
      {{"--layer-height", "0.07"},
       "error: --layer-height: 0.07 mm has no bundled SL1 material preset (0.025, 0.035, 0.05, 0.1 mm); give "
       "--exposure-time and --initial-exposure-time\n"},
      {{"--exposure-time", "200"}, "error: --exposure-time: 200 s, expected 1 to 120 s\n"},
      {{"--initial-exposure-time", "0.5"}, "error: --initial-exposure-time: 0.5 s, expected 1 to 300 s\n"},
      {{"--faded-layers", "1"}, "error: --faded-layers: 1, expected 3 to 20\n"},
      {{"--gamma-correction", "-1"}, "error: --gamma-correction: -1, expected 0 to 4\n"},
      {{"-o", d.file("b.gcode")}, "error: -o: G-code and a resin archive have different layers; slice them in two runs\n"},
      {{"--planes", "1,2"}, "error: --planes: not with a resin archive, whose layers follow --layer-height\n"},
      {{"--printer-model", "SL1S"}, "error: --printer-model SL1S: the SL1S's archive is .sl1s, not .sl1\n"},
      {{"-o", d.file("b.sl1s")}, "error: -o: .sl1 is the SL1's archive and .sl1s the SL1S's; one printer a run\n"},
      // Too large for the display: found before any file is written, the CLI included.
      {{"--scale", "7", "-o", d.file("b.cli")},
       "error: " + d.file("b.ply") + ": the part (140.0 x 112.0 mm) does not fit the SL1's display (120.96 x 68.04 mm)\n"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"slice", d.file("b.ply"), "-o", d.file("out.sl1")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_mlslice(args);
    CAPTURE(c.args);
    CHECK(r.status == 1);
    CHECK(r.err == c.error);
    CHECK(slurp(d.file("out.sl1")).empty());
    CHECK(slurp(d.file("b.gcode")).empty());
    CHECK(slurp(d.file("b.cli")).empty());
    CHECK(slurp(d.file("b.sl1s")).empty());
  }
}

TEST_CASE("a resin archive is the same bytes for a fixed SOURCE_DATE_EPOCH and any thread count", "[cli][sl1]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "5000", "-o", d.file("b.ply")}).status == 0);
  setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  // The same file name in two folders: the name is the archive's jobDir, in its bytes.
  TempDir one_dir, two_dir;
  const std::string one_path = one_dir.file("b.sl1"), two_path = two_dir.file("b.sl1");
  const auto one = run_mlslice({"slice", d.file("b.ply"), "-o", one_path, "--layer-height", "0.1", "--threads", "1"});
  const auto two = run_mlslice({"slice", d.file("b.ply"), "-o", two_path, "--layer-height", "0.1", "--threads", "2"});
  unsetenv("SOURCE_DATE_EPOCH");
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  const std::string a = slurp(one_path), b = slurp(two_path);
  CHECK(!a.empty());
  CHECK((a == b));
  // The date is in config.ini (stored deflated, so look for it through Python).
  const auto c = run_program("/usr/bin/python3", {"-c", "import zipfile,sys; print(zipfile.ZipFile(sys.argv[1]).read('config.ini').decode())", one_path});
  CHECK(c.out.find("fileCreationTimestamp = 2023-11-14 at 22:13:20 UTC\n") != std::string::npos);
}
