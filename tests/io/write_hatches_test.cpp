// Scan layers with hatches: CLI ASCII and binary round trips, the scan statistics read
// back, and PNG layer images.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/layer_file_stats.hpp"
#include "io/read_layers.hpp"
#include "io/write_layers.hpp"
#include "io/write_png_layers.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;

namespace {

std::vector<ScanLayer> hatched_squares() {
  std::vector<ScanLayer> layers;
  for (int k = 0; k < 3; ++k) {
    ScanLayer l;
    l.z = 0.03 + 0.03 * k;
    l.polylines.push_back({1, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}});
    l.polylines.push_back({0, {{3, 3}, {3, 7}, {7, 7}, {7, 3}}});
    // Meandering vertical hatches 0.1 mm apart over the square, skipping the hole's rows.
    for (int i = 0; i < 100; ++i) {
      const double x = 0.05 + 0.1 * i + 1.234567e-3;
      const bool up = i % 2 == 0;
      if (x > 3 && x < 7) {
        l.hatches.push_back({Eigen::Vector2d(x, up ? 0.0 : 10.0), Eigen::Vector2d(x, up ? 3.0 : 7.0)});
        l.hatches.push_back({Eigen::Vector2d(x, up ? 7.0 : 3.0), Eigen::Vector2d(x, up ? 10.0 : 0.0)});
      } else {
        l.hatches.push_back({Eigen::Vector2d(x, up ? 0.0 : 10.0), Eigen::Vector2d(x, up ? 10.0 : 0.0)});
      }
    }
    layers.push_back(l);
  }
  return layers;
}

void check_round_trip(const std::string& path, double tol) {
  const auto layers = hatched_squares();
  const LayerFile f = read_layer_file(path);
  REQUIRE(f.layers.size() == layers.size());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    CHECK(f.layers[k].z == Approx(layers[k].z).margin(tol));
    REQUIRE(f.layers[k].polylines.size() == 2);
    CHECK(f.layers[k].polylines[0].dir == 1);
    CHECK(f.layers[k].polylines[1].dir == 0);
    REQUIRE(f.layers[k].hatch_segments.size() == layers[k].hatches.size());
    for (std::size_t i = 0; i < layers[k].hatches.size(); ++i)
      for (int e = 0; e < 2; ++e)
        CHECK((f.layers[k].hatch_segments[i][static_cast<std::size_t>(e)] -
               layers[k].hatches[i][static_cast<std::size_t>(e)])
                  .norm() < tol);
  }
  // inspect's sanity check: scan length x spacing / area = 1 (the hatches fill the part).
  const LayerScanStats s = layer_scan_stats(f.layers[0]);
  CHECK(s.hatches == layers[0].hatches.size());
  CHECK(s.spacing == Approx(0.1).margin(1e-5));
  CHECK(s.inner_area == Approx(84.0).margin(1e-4));
  CHECK(s.fill_ratio == Approx(1.0).epsilon(0.02));
  CHECK(s.scan_length == Approx(840.0).margin(1e-3));
}

}  // namespace

TEST_CASE("CLI with hatches: ASCII and binary round trips", "[layers][hatch]") {
  test::TempDir d;
  CliOptions a;
  write_cli(d.file("a.cli"), hatched_squares(), a);
  check_round_trip(d.file("a.cli"), 1e-6);
  std::ifstream in(d.file("a.cli"));
  std::stringstream text;
  text << in.rdbuf();
  // Hatches after the layer's polylines.
  const std::string t = text.str();
  CHECK(t.find("$$HATCHES/1,140,") != std::string::npos);
  CHECK(t.find("$$POLYLINE") < t.find("$$HATCHES"));
  CliOptions b;
  b.binary = true;
  write_cli(d.file("b.cli"), hatched_squares(), b);
  check_round_trip(d.file("b.cli"), 2e-6);  // float32 at 10 mm: 1e-6
}

TEST_CASE("PNG layers: one 8-bit image a layer and a manifest", "[layers][png]") {
  test::TempDir d;
  Layer l;
  l.z = 0.05;
  SliceContour o, h;
  o.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  h.points = {{3, 3}, {3, 7}, {7, 7}, {7, 3}};
  h.outer = false;
  l.contours = {o, h};
  const PixelGrid g = write_png_layers(d.file("png"), {l, l}, 0.1);
  CHECK(g.width == 102);  // from x = -0.1 (one pixel of margin) past x = 10
  CHECK(g.height == 102);
  std::ifstream in(d.file("png") + "/layer_00002.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(bytes.size() > 33);
  CHECK(bytes.substr(1, 3) == "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  CHECK(bytes.substr(12, 4) == "IHDR");
  CHECK(be32(16) == 102u);
  CHECK(be32(20) == 102u);
  CHECK(static_cast<int>(bytes[24]) == 8);  // bit depth
  CHECK(static_cast<int>(bytes[25]) == 0);  // greyscale
  std::ifstream m(d.file("png") + "/manifest.json");
  std::stringstream ms;
  ms << m.rdbuf();
  CHECK(ms.str().find("\"layer_00001.png\"") != std::string::npos);
  CHECK(ms.str().find("\"pixel_size_mm\": 0.1") != std::string::npos);
}
