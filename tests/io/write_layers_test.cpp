// Round trips: layers written as CLI (ASCII, binary) and SLC read back with the same
// contours to the precision of the format.
#include "io/write_layers.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "io/read_layers.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;

namespace {

std::vector<Layer> square_with_hole_layers() {
  std::vector<Layer> layers;
  for (int k = 0; k < 3; ++k) {
    Layer l;
    l.z = 0.05 + 0.1 * k;
    SliceContour outer, hole;
    for (int i = 0; i < 64; ++i) {
      const double a = 2 * 3.14159265358979 * i / 64;
      outer.points.emplace_back(20 * std::cos(a) + 1.234567, 20 * std::sin(a) - 7.654321);
      hole.points.emplace_back(5 * std::cos(-a) + 1.234567, 5 * std::sin(-a) - 7.654321);
    }
    outer.outer = true;
    hole.outer = false;
    l.contours = {outer, hole};
    layers.push_back(l);
  }
  return layers;
}

void compare(const std::vector<Layer>& written, const LayerFile& read, double tol) {
  REQUIRE(read.layers.size() == written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    CHECK(read.layers[k].z == Approx(written[k].z).margin(tol));
    REQUIRE(read.layers[k].polylines.size() == written[k].contours.size());
    for (std::size_t c = 0; c < written[k].contours.size(); ++c) {
      const auto& w = written[k].contours[c];
      const auto& r = read.layers[k].polylines[c];
      CHECK(r.dir == (w.outer ? 1 : 0));
      REQUIRE(r.points.size() == w.points.size() + 1);  // closed: first point repeated
      CHECK(r.points.front() == r.points.back());
      for (std::size_t i = 0; i < w.points.size(); ++i) REQUIRE((r.points[i] - w.points[i]).norm() < tol);
    }
  }
}

}  // namespace

TEST_CASE("CLI ASCII round trip, 1e-6 mm", "[layers]") {
  test::TempDir d;
  const auto layers = square_with_hole_layers();
  write_cli(d.file("a.cli"), layers, CliOptions{});
  const LayerFile f = read_layer_file(d.file("a.cli"));
  CHECK(f.format == "cli-ascii");
  compare(layers, f, 1e-6);
}

TEST_CASE("CLI ASCII in micrometre units keeps 1e-6 mm", "[layers]") {
  test::TempDir d;
  const auto layers = square_with_hole_layers();
  CliOptions o;
  o.units = 0.001;
  write_cli(d.file("u.cli"), layers, o);
  const LayerFile f = read_layer_file(d.file("u.cli"));
  CHECK(f.units == Approx(0.001));
  compare(layers, f, 1e-6);
}

TEST_CASE("CLI binary round trip, float precision", "[layers]") {
  test::TempDir d;
  const auto layers = square_with_hole_layers();
  CliOptions o;
  o.binary = true;
  write_cli(d.file("b.cli"), layers, o);
  const LayerFile f = read_layer_file(d.file("b.cli"));
  CHECK(f.format == "cli-binary");
  compare(layers, f, 2e-5 * 25);  // float32: 6e-8 relative of coordinates up to 25 mm
}

TEST_CASE("SLC round trip, float precision", "[layers]") {
  test::TempDir d;
  const auto layers = square_with_hole_layers();
  write_slc(d.file("s.slc"), layers, 0.1);
  const LayerFile f = read_layer_file(d.file("s.slc"));
  CHECK(f.format == "slc");
  compare(layers, f, 2e-5 * 25);
}

TEST_CASE("the CLI header has the required records and no date unless stamped", "[layers]") {
  test::TempDir d;
  write_cli(d.file("h.cli"), square_with_hole_layers(), CliOptions{});
  std::ifstream in(d.file("h.cli"));
  std::stringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  for (const char* rec : {"$$HEADERSTART\n", "$$ASCII\n", "$$UNITS/1.000000\n", "$$VERSION/200\n", "$$LABEL/1,part1\n",
                          "$$DIMENSION/", "$$LAYERS/000003\n", "$$HEADEREND\n", "$$GEOMETRYSTART\n", "$$GEOMETRYEND\n"})
    CHECK(t.find(rec) != std::string::npos);
  CHECK(t.find("$$DATE") == std::string::npos);
}

TEST_CASE("damaged layer files are refused with the byte or record", "[layers]") {
  test::TempDir d;
  CliOptions o;
  o.binary = true;
  write_cli(d.file("b.cli"), square_with_hole_layers(), o);
  std::ifstream in(d.file("b.cli"), std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string full = s.str();
  const auto cut = d.write("cut.cli", full.substr(0, full.size() - 10));
  CHECK_THROWS_AS(read_layer_file(cut), InputError);
  const auto junk = d.write("junk.cli", "hello");
  CHECK_THROWS_WITH(read_layer_file(junk), junk + ": neither a CLI file ($$HEADERSTART) nor an SLC file (-SLCVER)");
  std::string huge = full;
  const std::size_t at = huge.find("$$HEADEREND") + 11 + 6;  // past the first layer command
  const std::int32_t big = 0x7fffffff;
  std::memcpy(&huge[at + 2 + 8], &big, 4);  // the first polyline's point count
  CHECK_THROWS_AS(read_layer_file(d.write("huge.cli", huge)), InputError);
  // Found by fuzzing: an id beyond 32 bits (its cast to int was undefined), a bad dir, a
  // point count of 1e300.
  const std::string head = "$$HEADERSTART\n$$ASCII\n$$UNITS/1\n$$HEADEREND\n$$GEOMETRYSTART\n$$LAYER/0.1\n";
  const auto id = d.write("id.cli", head + "$$POLYLINE/4416170000,1,2,0,0,1,1\n");
  CHECK_THROWS_WITH(read_layer_file(id), id + ": $$POLYLINE id '4416170000' is not a 32-bit integer");
  const auto dir = d.write("dir.cli", head + "$$POLYLINE/1,7,2,0,0,1,1\n");
  CHECK_THROWS_WITH(read_layer_file(dir), dir + ": $$POLYLINE dir '7', expected 0, 1 or 2");
  const auto n = d.write("n.cli", head + "$$POLYLINE/1,1,1e300,0,0\n");
  CHECK_THROWS_WITH(read_layer_file(n), n + ": $$POLYLINE promises 1e300 points, has 1");
}
