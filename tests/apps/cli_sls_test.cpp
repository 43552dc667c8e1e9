// SLS/SLM/SLA outputs through the command line: hatched CLI files read back by inspect,
// PNG layers, and bad hatching options.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice::test;

TEST_CASE("hatched CLI (ASCII and binary) and PNG layers of a sampled box with a hole", "[cli][sls]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  for (const char* format : {"ascii", "binary"}) {
    const auto r =
        run_mlslice({"slice", d.file("b.ply"), "-o", d.file(std::string("h-") + format + ".cli"), "--cli-format",
                     format, "--layer-height", "1", "--contour-offset", "0.05", "--hatch-spacing", "0.1",
                     "--hatch-angle", "10", "--png-layers", d.file("png"), "--pixel-size", "0.1"});
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("hatching: ") != std::string::npos);
    CHECK(r.out.find("PNG layers: 12 images") != std::string::npos);
    const auto i = run_mlslice({"inspect", d.file(std::string("h-") + format + ".cli"), "--layers"});
    CAPTURE(i.out);
    REQUIRE(i.status == 0);
    CHECK(i.out.find(std::string("cli-") + format + ", units 1 mm, 12 layers, 24 polylines (12 outer, 12 holes)") !=
          std::string::npos);
    // Every layer: the spacing seen in the file, and scan length x spacing / area = 1 within 2 %.
    std::istringstream lines(i.out);
    int layers = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("z ", 0) != 0) continue;
      ++layers;
      CHECK(line.find("spacing 0.100 mm") != std::string::npos);
      const double ratio = std::stod(line.substr(line.rfind(' ') + 1));
      CHECK(std::abs(ratio - 1.0) < 0.02);
    }
    CHECK(layers == 12);
  }
  CHECK(std::filesystem::exists(d.file("png") + "/layer_00012.png"));
  CHECK(std::filesystem::exists(d.file("png") + "/manifest.json"));
}

TEST_CASE("PNG layers in one zip: the folder's images byte for byte, a manifest, the same bytes every run",
          "[cli][sls]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "8000", "-o", d.file("b.ply")}).status == 0);
  const std::vector<std::string> common = {"slice", d.file("b.ply"), "--layer-height", "1", "--pixel-size", "0.1"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_mlslice(args);
  };
  REQUIRE(with({"-o", d.file("a.cli"), "--png-layers", d.file("png")}).status == 0);
  const auto r = with({"-o", d.file("b.cli"), "--png-layers", d.file("layers.zip"), "--threads", "1"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("PNG layers: 12 images") != std::string::npos);
  REQUIRE(with({"-o", d.file("c.cli"), "--png-layers", d.file("again.zip"), "--threads", "2"}).status == 0);
  CHECK(slurp(d.file("layers.zip")) == slurp(d.file("again.zip")));
  // Read with Python's zipfile (an independent reader): its entries, their CRCs, dates
  // and bytes against the folder's files.
  const std::string check = R"(
import sys, zipfile, os
z = zipfile.ZipFile(sys.argv[1])
assert z.testzip() is None
names = [i.filename for i in z.infolist()]
assert names == ['layer_%05d.png' % k for k in range(1, 13)] + ['manifest.json'], names
for i in z.infolist():
    assert i.date_time == (1980, 1, 1, 0, 0, 0), i.date_time
    assert z.read(i) == open(os.path.join(sys.argv[2], i.filename), 'rb').read(), i.filename
print('ok', len(names))
)";
  const auto py = run_program("/usr/bin/python3", {"-c", check, d.file("layers.zip"), d.file("png")});
  CAPTURE(py.err);
  CHECK(py.out == "ok 13\n");
  // A zip in a missing folder: one error line, no output at all.
  const auto bad = with({"-o", d.file("e.cli"), "--png-layers", d.file("nowhere/x.zip")});
  CHECK(bad.status == 1);
  CHECK(bad.err == "error: " + d.file("nowhere/x.zip") + ": folder '" + d.file("nowhere") + "' does not exist\n");
  CHECK(!std::filesystem::exists(d.file("e.cli")));
}

TEST_CASE("bad hatching options are one-line errors and write nothing", "[cli][sls][bad]") {
  TempDir d;
  REQUIRE(run_mlslice({"sample", "box-hole", "-n", "4000", "-o", d.file("b.ply")}).status == 0);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--hatch-pattern", "spiral"},
       "error: unknown hatch pattern 'spiral', expected lines, stripes or checkerboard\n"},
      {{"--scan-order", "random"}, "error: --scan-order: 'random', expected contours-first or hatches-first\n"},
      {{"--hatch-spacing", "-1"},
       "error: --contour-offset, --contours, --hatch-spacing, --hatch-offset: expected 0 or more\n"},
      {{"--png-layers", d.file("p"), "--pixel-size", "0"}, "error: --pixel-size: expected a positive number of mm\n"},
  };
  for (const auto& [extra, error] : cases) {
    std::vector<std::string> args = {"slice", d.file("b.ply"), "-o", d.file("o.cli")};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_mlslice(args);
    CAPTURE(extra);
    CHECK(r.status == 1);
    CHECK(r.err == error);
    CHECK(!std::filesystem::exists(d.file("o.cli")));
  }
}
