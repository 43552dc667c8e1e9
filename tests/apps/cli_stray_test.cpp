// Outliers and small clusters of samples (core/stray_samples.hpp) through the command
// line: dropped with a warning and in the report, the part sliced as without them, and
// --keep-small-parts.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "core/analytic_shape.hpp"
#include "core/random.hpp"
#include "support/cli_ascii.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace mlslice;
using mlslice::test::run_mlslice;
using mlslice::test::slurp;

namespace {

void add_rows(std::ostringstream& s, const PointCloud& c, const Eigen::Vector3d& offset) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3d p = c.points[i] + offset;
    s << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << c.normals[i].x() << ' ' << c.normals[i].y() << ' '
      << c.normals[i].z() << '\n';
  }
}

// The sphere (radius 10) at 8000 samples, 7 outliers 5-30 mm off its surface, and a
// cluster of 60 samples on a sphere of radius 1.5 mm 20 mm beside it (0.75 % of the
// sphere's samples).
std::string scan_with_strays() {
  Random rng(1);
  std::ostringstream s;
  s.precision(17);
  add_rows(s, sample_shape(*make_shape(ShapeKind::Sphere), 8000, 0.0, rng), Eigen::Vector3d::Zero());
  const double off[7][3] = {{25, 0, 0},   {0, -22, 3},   {-18, 18, 0}, {0, 0, 40},
                            {12, 12, 12}, {-30, -5, -8}, {5, 5, -25}};
  for (const auto& o : off) s << o[0] << ' ' << o[1] << ' ' << o[2] << " 0 0 1\n";
  PointCloud small;
  for (int i = 0; i < 60; ++i) {
    Eigen::Vector3d n(rng.normal(), rng.normal(), rng.normal());
    n.normalize();
    small.points.push_back(1.5 * n);
    small.normals.push_back(n);
  }
  add_rows(s, small, Eigen::Vector3d(32, 0, 0));
  return s.str();
}

}  // namespace

TEST_CASE("outliers and a small cluster are dropped with a warning, and the part is sliced as without them",
          "[cli][stray]") {
  test::TempDir d;
  const std::string f = d.write("scan.xyz", scan_with_strays());
  const auto r = run_mlslice(
      {"slice", f, "-o", d.file("s.cli"), "--layer-height", "0.5", "--report", d.file("r.json"), "--progress", "none"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("warning: " + f + ": 7 outlier sample(s) dropped (fewer than 6 other samples within ") !=
        std::string::npos);
  CHECK(r.err.find("warning: " + f +
                   ": 1 small cluster(s) of samples (under 1 % of the largest part's) not sliced: 60 "
                   "samples around (31.9") != std::string::npos);
  CHECK(r.err.find("; --keep-small-parts slices them\n") != std::string::npos);
  const std::string report = slurp(d.file("r.json"));
  CHECK(report.find("\"outliers_dropped\": 7") != std::string::npos);
  CHECK(report.find("\"small_clusters_kept\": false") != std::string::npos);
  // One contour a layer: the sphere's, within its radius.
  const auto layers = test::parse_cli_ascii(slurp(d.file("s.cli")));
  REQUIRE(layers.size() == 40);
  for (const auto& l : layers) {
    CAPTURE(l.z);
    REQUIRE(l.polylines.size() == 1);
    for (const Eigen::Vector2d& q : l.polylines[0]) CHECK(q.norm() < 10.05);
  }
  // info says the same.
  const auto i = run_mlslice({"info", f});
  CHECK(i.status == 0);
  CHECK(i.err.find(": 7 outlier sample(s) dropped") != std::string::npos);
}

TEST_CASE("keep-small-parts keeps a small cluster as a part", "[cli][stray]") {
  test::TempDir d;
  const std::string f = d.write("scan.xyz", scan_with_strays());
  const auto r = run_mlslice({"info", f, "--keep-small-parts", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find(" kept as parts: 60 samples around (31.9") != std::string::npos);
  CHECK(r.err.find(" (--keep-small-parts)\n") != std::string::npos);
  CHECK(r.out.find("\"small_clusters_kept\": true") != std::string::npos);
  // The sphere's 8000 and the cluster's 60 remain; the 7 outliers do not.
  CHECK(r.out.find("\"points\": 8060") != std::string::npos);
  // Sliced, the cluster is a part of its own: the layers through it have a second contour,
  // around x = 32.
  const auto s =
      run_mlslice({"slice", f, "-o", d.file("k.cli"), "--keep-small-parts", "--planes", "0.05", "--progress", "none"});
  CAPTURE(s.err);
  REQUIRE(s.status == 0);
  const auto layers = test::parse_cli_ascii(slurp(d.file("k.cli")));
  REQUIRE(layers.size() == 1);
  REQUIRE(layers[0].polylines.size() == 2);
  int far = 0;
  for (const auto& poly : layers[0].polylines) far += poly.front().x() > 25;
  CHECK(far == 1);
}

TEST_CASE("an h far under the samples' spacing is an error, not most of the scan dropped", "[cli][stray][bad]") {
  test::TempDir d;
  const std::string f = d.write("scan.xyz", scan_with_strays());
  // The sphere's spacing is about 0.35 mm: with h = 0.05 mm almost no sample has 6 others
  // within 3 h.
  const auto r = run_mlslice({"slice", f, "-o", d.file("s.cli"), "--mls-h", "0.05"});
  CAPTURE(r.err);
  CHECK(r.status == 1);
  CHECK(r.err.rfind("error: " + f + ": ", 0) == 0);
  CHECK(r.err.find(" samples have fewer than 6 others within 0.15 mm or lie in small clusters: h = 0.05 mm does not "
                   "fit samples ") != std::string::npos);
  CHECK(r.err.find(" mm apart (--mls-h too small?), or the scan is mostly noise\n") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(d.file("s.cli")));
}
