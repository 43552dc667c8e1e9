#include "io/read_point_cloud.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>

#include "core/analytic_shape.hpp"
#include "core/input_error.hpp"
#include "io/write_point_cloud.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;

namespace {
PointCloud torus(std::size_t n) {
  Random rng(3);
  return sample_shape(*make_shape(ShapeKind::TorusStanding), n, 0.0, rng);
}

std::string ply_binary(const std::string& type, int n, bool normals, bool big_endian = false) {
  std::string s = "ply\nformat " + std::string(big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(n) + "\n";
  for (const char* p : {"x", "y", "z"}) s += "property " + type + " " + p + "\n";
  if (normals)
    for (const char* p : {"nx", "ny", "nz"}) s += "property " + type + " " + p + "\n";
  s += "end_header\n";
  const PointCloud c = torus(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < (normals ? 6 : 3); ++k) {
      const double v = k < 3 ? c.points[i][k] : c.normals[i][k - 3];
      char bytes[8];
      std::size_t size;
      if (type == "float") {
        const float f = static_cast<float>(v);
        std::memcpy(bytes, &f, 4);
        size = 4;
      } else {
        std::memcpy(bytes, &v, 8);
        size = 8;
      }
      if (big_endian) std::reverse(bytes, bytes + size);
      s.append(bytes, size);
    }
  }
  return s;
}
}  // namespace

TEST_CASE("PLY binary float and double, with and without normals, both endians", "[read]") {
  test::TempDir dir;
  const std::string type = GENERATE("float", "double");
  const bool normals = GENERATE(true, false);
  const bool big = GENERATE(false, true);
  CAPTURE(type, normals, big);
  const auto path = dir.write("c.ply", ply_binary(type, 200, normals, big));
  const ReadPointsResult r = read_point_cloud(path);
  REQUIRE(r.cloud.size() == 200);
  CHECK(r.normals_in_file == normals);
  CHECK(r.cloud.has_normals() == normals);
  const PointCloud c = torus(200);
  const double tol = type == "float" ? 1e-5 : 0.0;
  for (std::size_t i = 0; i < 200; ++i) REQUIRE((r.cloud.points[i] - c.points[i]).norm() <= tol * 20);
}

TEST_CASE("every writer's output reads back", "[read][write]") {
  test::TempDir dir;
  const auto fmt = GENERATE(PointFormat::Ply, PointFormat::Xyz, PointFormat::Pwn, PointFormat::Off);
  CAPTURE(format_name(fmt));
  const PointCloud c = torus(300);
  const std::string path = dir.file("c." + format_name(fmt));
  write_point_cloud(c, path, fmt);
  const ReadPointsResult r = read_point_cloud(path);
  REQUIRE(r.cloud.size() == 300);
  REQUIRE(r.normals_in_file);
  for (std::size_t i = 0; i < 300; ++i) {
    REQUIRE(r.cloud.points[i] == c.points[i]);  // 17 digits or raw doubles: exact
    REQUIRE(r.cloud.normals[i] == c.normals[i]);
  }
}

TEST_CASE("ASCII PLY and XYZ without normals", "[read]") {
  test::TempDir dir;
  std::string ply =
      "ply\nformat ascii 1.0\ncomment hi\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0.5\n";
  const ReadPointsResult r = read_point_cloud(dir.write("a.ply", ply));
  CHECK(r.cloud.size() == 3);
  CHECK(!r.normals_in_file);
  CHECK(r.cloud.points[2] == Eigen::Vector3d(0, 1, 0.5));
  const ReadPointsResult x = read_point_cloud(dir.write("a.xyz", "# comment\n1 2 3\n\n4 5 6\n7 8 9\n"));
  CHECK(x.cloud.size() == 3);
  CHECK(x.cloud.points[1] == Eigen::Vector3d(4, 5, 6));
}

TEST_CASE("malformed files give the file, the line and what was expected", "[read]") {
  test::TempDir dir;
  auto msg = [&](const std::string& name, const std::string& bytes) {
    const std::string p = dir.write(name, bytes);
    try {
      read_point_cloud(p);
    } catch (const InputError& e) {
      std::string m = e.what();
      return m.substr(m.find(name));  // drop the temp folder
    }
    return std::string("no error");
  };
  CHECK(msg("a.xyz", "1 2 3\n1 2 3 4\n") == "a.xyz:2: expected 3 or 6 numbers, got 4");
  CHECK(msg("b.xyz", "1 2 3\n4 5 6 0 0 1\n") == "b.xyz:2: expected 3 numbers like line 1, got 6");
  CHECK(msg("c.xyz", "1 2 3\n4 five 6\n") == "c.xyz:2: 'five' is not a number, expected 3 or 6 numbers");
  CHECK(msg("d.xyz", "1 2 3\n4 nan 6\n") == "d.xyz:2: y = nan, expected a finite number");
  CHECK(msg("e.xyz", "1 2 3\ninf 5 6\n") == "e.xyz:2: x = inf, expected a finite number");
  CHECK(msg("f.pwn", "1 2 3\n") == "f.pwn:1: expected 6 numbers (x y z nx ny nz), got 3");
  CHECK(msg("g.ply", "plx\n") == "g.ply:1: expected 'ply' as the first line of a PLY file, got 'plx'");
  CHECK(msg("h.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n") ==
        "h.ply:5: the PLY header has no end_header line, expected one before the data");
  CHECK(msg("i.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n") ==
        "i.ply: the vertex element has no property 'z', expected x, y and z");
  CHECK(msg("j.ply", ply_binary("float", 10, true).substr(0, 200)) ==
        "j.ply: the header promises 10 vertices (24 bytes each), the file holds 1");
  std::string huge = ply_binary("float", 20, false);
  huge.replace(huge.find("vertex 20"), 9, "vertex 1099511627776");
  CHECK(msg("k.ply", huge) == "k.ply: the header promises 1099511627776 vertices (12 bytes each), the file holds 20");
  CHECK(msg("l.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
            "z\nend_header\n1 2 3\n4 5\n") == "l.ply:9: expected 3 numbers for a vertex, got 2");
  CHECK(msg("m.off", "OFF\n5 0 0\n1 2 3\n") == "m.off: the header promises 5 vertices, the file holds 1");
  CHECK(msg("n.obj", "v 1 2 3\n") ==
        "n.obj: unknown extension 'obj', expected .ply, .xyz, .pwn or .off (or give --format)");
}

TEST_CASE("missing files, folders and empty files are named", "[read]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(read_point_cloud(dir.file("none.ply")), dir.file("none.ply") + ": no such file");
  CHECK_THROWS_WITH(read_point_cloud(dir.path()), dir.path() + ": is a directory, expected a point-cloud file");
  CHECK_THROWS_WITH(read_point_cloud(dir.write("e.xyz", "")),
                    dir.file("e.xyz") + ": file is empty, expected a point cloud");
}

TEST_CASE("PLY coordinates must be float or double (found by fuzzing)", "[read][ply]") {
  mlslice::test::TempDir d;
  const std::string f = d.file("int.ply");
  std::ofstream(f, std::ios::binary) << "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                                        "property int32 y\nproperty float z\nend_header\n"
                                     << std::string(12, '\0');
  CHECK_THROWS_WITH(mlslice::read_point_cloud(f), f + ": the vertex property 'y' is int32, expected float or double");
}

TEST_CASE("a PLY property declared twice is refused (found by fuzzing)", "[read][ply]") {
  mlslice::test::TempDir d;
  const std::string f = d.file("twice.ply");
  std::ofstream(f, std::ios::binary) << "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                                        "property float y\nproperty float z\nproperty float ny\nproperty uchar ny\n"
                                        "end_header\n"
                                     << std::string(17, '\0');
  CHECK_THROWS_WITH(mlslice::read_point_cloud(f), f + ":8: property 'ny' declared twice in element 'vertex'");
}

TEST_CASE("a PLY element declared twice is refused (found by fuzzing)", "[read][ply]") {
  mlslice::test::TempDir d;
  const std::string f = d.file("twice.ply");
  std::ofstream(f, std::ios::binary) << "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                                        "property float y\nproperty float z\nelement vertex 1\nproperty uchar x\n"
                                        "end_header\n"
                                     << std::string(13, '\0');
  CHECK_THROWS_WITH(mlslice::read_point_cloud(f), f + ":7: element 'vertex' declared twice");
}

TEST_CASE("a PLY element with records but no properties is refused (found by fuzzing)", "[read][ply]") {
  mlslice::test::TempDir d;
  const std::string f = d.file("empty.ply");
  std::ofstream(f, std::ios::binary) << "ply\nformat binary_little_endian 1.0\nelement rTex 159910599101627\n"
                                        "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                                        "end_header\n"
                                     << std::string(12, '\0');
  CHECK_THROWS_WITH(mlslice::read_point_cloud(f),
                    f + ":4: element 'rTex' has 159910599101627 records but no properties, expected a property "
                        "line after its element line");
  const std::string g = d.file("empty_last.ply");
  std::ofstream(g, std::ios::binary) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                        "property float y\nproperty float z\nelement face 3\nend_header\n0 0 0\n";
  CHECK_THROWS_WITH(mlslice::read_point_cloud(g),
                    g + ":8: element 'face' has 3 records but no properties, expected a property line after its "
                        "element line");
}
