// Every bad input of the foundation issue, through the command line: exit status 1, one
// line "error: <file>: <what>" on stderr, nothing on stdout.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/analytic_shape.hpp"
#include "support/run_command.hpp"

using namespace mlslice;
using mlslice::test::run_mlslice;

namespace {

void expect_error(const std::vector<std::string>& args, const std::string& message) {
  const auto r = run_mlslice(args);
  CAPTURE(args);
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(r.err == "error: " + message + "\n");
}

std::string xyz_rows(const PointCloud& c, bool normals) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < c.size(); ++i) {
    s << c.points[i].x() << ' ' << c.points[i].y() << ' ' << c.points[i].z();
    if (normals) s << ' ' << c.normals[i].x() << ' ' << c.normals[i].y() << ' ' << c.normals[i].z();
    s << '\n';
  }
  return s.str();
}

PointCloud sphere(std::size_t n) {
  Random rng(1);
  return sample_shape(*make_shape(ShapeKind::Sphere), n, 0.0, rng);
}

std::string binary_ply(std::size_t n) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(n) +
                  "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const PointCloud c = sphere(n);
  for (const auto& p : c.points)
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(p[k]);
      char b[4];
      std::memcpy(b, &f, 4);
      s.append(b, 4);
    }
  return s;
}

}  // namespace

TEST_CASE("missing file", "[cli][bad]") {
  test::TempDir d;
  expect_error({"info", d.file("scan.ply")}, d.file("scan.ply") + ": no such file");
}

TEST_CASE("directory instead of a file", "[cli][bad]") {
  test::TempDir d;
  expect_error({"info", d.path()}, d.path() + ": is a directory, expected a point-cloud file");
}

TEST_CASE("empty file", "[cli][bad]") {
  test::TempDir d;
  const auto f = d.write("scan.xyz", "");
  expect_error({"info", f}, f + ": file is empty, expected a point cloud");
}

TEST_CASE("truncated binary PLY", "[cli][bad]") {
  test::TempDir d;
  const std::string full = binary_ply(100);
  const auto f = d.write("scan.ply", full.substr(0, full.size() - 30));
  expect_error({"info", f}, f + ": the header promises 100 vertices (12 bytes each), the file holds 97");
}

TEST_CASE("header promises more vertices than the file holds", "[cli][bad]") {
  test::TempDir d;
  std::string ply = binary_ply(100);
  ply.replace(ply.find("vertex 100"), 10, "vertex 1099511627776");
  const auto f = d.write("scan.ply", ply);
  expect_error({"info", f}, f + ": the header promises 1099511627776 vertices (12 bytes each), the file holds 100");
}

TEST_CASE("NaN and Inf coordinates", "[cli][bad]") {
  test::TempDir d;
  std::string rows = xyz_rows(sphere(50), false);
  const auto f = d.write("nan.xyz", rows + "1 nan 2\n");
  expect_error({"info", f}, f + ":51: y = nan, expected a finite number");
  const auto g = d.write("inf.xyz", "-inf 0 0\n" + rows);
  expect_error({"info", g}, g + ":1: x = -inf, expected a finite number");
}

TEST_CASE("a line with 4 numbers in XYZ", "[cli][bad]") {
  test::TempDir d;
  const auto f = d.write("cloud.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 1 1\n");
  expect_error({"info", f}, f + ":4: expected 3 or 6 numbers, got 4");
}

TEST_CASE("fewer points than a surface needs", "[cli][bad]") {
  test::TempDir d;
  const auto f = d.write("few.xyz", xyz_rows(sphere(3), false));
  expect_error({"info", f}, f + ": 3 points, expected at least 16 for a surface");
}

TEST_CASE("all points on a line or on a plane", "[cli][bad]") {
  test::TempDir d;
  std::ostringstream line, plane;
  for (int i = 0; i < 40; ++i) {
    line << i << ' ' << 2 * i << ' ' << -i << '\n';
    plane << i % 8 << ' ' << i / 8 << " 3\n";
  }
  const auto f = d.write("line.xyz", line.str());
  expect_error({"info", f}, f + ": all points lie on a line, expected a closed surface");
  const auto g = d.write("plane.xyz", plane.str());
  expect_error({"info", g}, g + ": all points lie on a plane, expected a closed surface");
}

TEST_CASE("zero-length normals", "[cli][bad]") {
  test::TempDir d;
  PointCloud c = sphere(40);
  c.normals[9] = Eigen::Vector3d::Zero();
  const auto f = d.write("zero.xyz", xyz_rows(c, true));
  expect_error({"info", f}, f + ": point 10 of 40: normal has zero length, expected a unit vector (use --normals "
                                "estimate to recompute them)");
  // With --normals estimate the file's normals are not used, and the cloud is fine.
  const auto r = run_mlslice({"info", f, "--normals", "estimate", "--probe", "5"});
  CHECK(r.status == 0);
}

TEST_CASE("bad option values name the option", "[cli][bad]") {
  test::TempDir d;
  const auto f = d.write("ok.xyz", xyz_rows(sphere(100), true));
  expect_error({"info", f, "--units", "furlong"}, "--units: 'furlong', expected mm, inch or m");
  expect_error({"info", f, "--normals", "maybe"}, "--normals: 'maybe', expected auto, file or estimate");
  expect_error({"info", f, "--format", "stl"}, "--format: 'stl', expected ply, xyz, pwn or off");
  expect_error({"info", f, "--normal-k", "1"}, "--normal-k: 1, expected 3 to 1000");
  expect_error({"bogus"},
               "unknown command 'bogus', expected info, analyze, slice, inspect, sample or bench (see mlslice --help)");
  expect_error({"info"}, "the option '--input' is required but missing");
}

TEST_CASE("an open scan (a sphere with its cap below z = -5 missing): analyze and slice refuse it", "[cli][bad]") {
  test::TempDir d;
  PointCloud open;
  const PointCloud c = sphere(8000);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.points[i].z() > -5.0) {
      open.points.push_back(c.points[i]);
      open.normals.push_back(c.normals[i]);
    }
  for (bool normals : {true, false}) {
    CAPTURE(normals);
    const auto f = d.write(normals ? "open.xyz" : "open-points.xyz", xyz_rows(open, normals));
    const std::string head = "error: " + f + ": the scan is not closed: ";
    // The rim lies in the sphere's lower half: the message names --cut auto and where it
    // would cut (the rim's top, about -4.9, plus 5 h).
    const std::string middle =
        "; mlslice slices closed surfaces only: fill the hole or scan the missing side, or cut "
        "it off with --cut auto (it lies in the part's lower half: the cut would be at z = ";
    const std::string tail = " mm)\n";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"slice", f, "-o", d.file("open.cli")},
          std::vector<std::string>{"analyze", f, "--json", d.file("open.json")}}) {
      const auto r = run_mlslice(args);
      CAPTURE(r.err);
      CHECK(r.status == 1);
      REQUIRE(r.err.size() > head.size() + tail.size());
      CHECK(r.err.compare(0, head.size(), head) == 0);
      CHECK(r.err.compare(r.err.size() - tail.size(), tail.size(), tail) == 0);
      const auto mid = r.err.find(middle);
      REQUIRE(mid != std::string::npos);
      const double cut = std::stod(r.err.substr(mid + middle.size()));
      CHECK(cut > -4.8);
      CHECK(cut < -1.0);
      CHECK(r.err.find(" samples lie on an open boundary around (") != std::string::npos);
      // The rim's height range starts at the cut.
      const auto at = r.err.find(" mm, z ");
      REQUIRE(at != std::string::npos);
      const double z_low = std::stod(r.err.substr(at + 7));
      CHECK(z_low > -5.0);
      CHECK(z_low < -4.8);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(!std::filesystem::exists(d.file("open.cli")));
    CHECK(!std::filesystem::exists(d.file("open.json")));
    // info reports it and succeeds.
    const auto i = run_mlslice({"info", f});
    CHECK(i.status == 0);
    CHECK(i.out.find("boundary    open: ") != std::string::npos);
  }
  const auto closed = run_mlslice({"info", d.write("closed.xyz", xyz_rows(c, true))});
  CHECK(closed.out.find("boundary    closed (0 samples on an open boundary, fewer than 20)") != std::string::npos);
}
