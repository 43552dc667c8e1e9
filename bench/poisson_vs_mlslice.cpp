// The benchmark of the slicing issue: what a user does today — CGAL's Poisson surface
// reconstruction (poisson_surface_reconstruction_delaunay) of the points, then
// CGAL::Polygon_mesh_slicer at the planes — against mlslice (MLS surface, Morse analysis,
// Reeb-graph-seeded marching) on the same points and the same planes, in the same run.
//
//   build/bin/mlslice_bench_poisson CLOUD.ply [--layers N] [--threads T]
//
// Prints each side's time per stage, the number of contours per side, the ratio, and the
// peak memory (VmHWM) after each side. Built with -DMLSLICE_BUILD_BENCH=ON
// (bench/poisson_vs_mlslice.sh does that and runs it on a 100k-point scan).
#include "core/morse_analysis.hpp"
#include "core/slicer.hpp"
#include "core/spatial_sort.hpp"
#include "core/uniform_grid_index.hpp"
#include "core/surface_fit.hpp"
#include "core/open_boundary.hpp"
#include "io/point_cloud_normals.hpp"
#include "io/read_point_cloud.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

long peak_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mlslice_bench_poisson CLOUD.ply [--layers N] [--threads T]\n");
    return 1;
  }
  const std::string path = argv[1];
  int layers = 100;
  unsigned threads = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--layers") == 0) layers = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--threads") == 0) threads = static_cast<unsigned>(std::atoi(argv[i + 1]));
  }
  const mlslice::ReadPointsResult read = mlslice::read_point_cloud(path);
  if (!read.normals_in_file) {
    std::fprintf(stderr, "%s: the benchmark needs a cloud with normals (Poisson needs them too)\n", path.c_str());
    return 1;
  }
  const mlslice::BoundingBox box = mlslice::bounding_box(read.cloud.points);
  const double zmin = box.min.z(), zmax = box.max.z(), step = (zmax - zmin) / layers;
  std::vector<double> planes;
  for (int k = 0; k < layers; ++k) planes.push_back(zmin + (k + 0.5) * step);
  std::printf("%s: %zu points, %d planes\n\n", path.c_str(), read.cloud.size(), layers);

  // --- mlslice ---
  const double m0 = now();
  mlslice::PointCloud cloud = read.cloud;
  const double spacing = mlslice::average_spacing(cloud, 6);
  double h = 2.0 * spacing;
  mlslice::spatial_sort(cloud, 3 * h);
  auto index = std::make_unique<mlslice::UniformGridIndex>(cloud.points, 3 * h);
  auto surface = std::make_unique<mlslice::MlsSurface>(cloud, *index, h);
  if (mlslice::measure_surface_fit(*surface, 2000, threads).spread > 0.1 * spacing) {  // as the command line does
    h = 3.0 * spacing;
    index = std::make_unique<mlslice::UniformGridIndex>(cloud.points, 3 * h);
    surface = std::make_unique<mlslice::MlsSurface>(cloud, *index, h);
  }
  // The command line refuses an open scan (apps/input_options.cpp): the same test here.
  const mlslice::OpenBoundary open = mlslice::find_open_boundary(
      cloud, *index, mlslice::kBoundaryRadiusFactor * h, mlslice::kBoundaryMaxGap, threads);
  if (mlslice::is_open(open)) {
    std::fprintf(stderr, "%s: the scan is not closed (%zu open-boundary samples)\n", path.c_str(), open.samples.size());
    return 1;
  }
  const double m1 = now();
  mlslice::MorseOptions mo;
  mo.threads = threads;
  const mlslice::MorseAnalysis a = mlslice::analyse_morse(*surface, mo);
  const double m2 = now();
  mlslice::SliceOptions so;
  so.threads = threads;
  const auto sliced = mlslice::slice_layers(*surface, a, mlslice::HeightFunction{}, planes, so);
  const double m3 = now();
  std::size_t m_contours = 0, m_mismatch = 0;
  for (const auto& l : sliced) {
    m_contours += l.contours.size();
    m_mismatch += l.status == mlslice::LayerStatus::Mismatch;
  }
  const long m_peak = peak_kb();
  std::printf("mlslice  surface %.3f s, Morse analysis %.3f s, slicing %.3f s, total %.3f s; %zu contours, "
              "%zu layers differing from ζ, genus %d, peak %ld MB\n",
              m1 - m0, m2 - m1, m3 - m2, m3 - m0, m_contours, m_mismatch, a.genus, m_peak / 1024);

  // --- CGAL Poisson + Polygon_mesh_slicer ---
  const double p0 = now();
  std::vector<std::pair<Point, Vector>> pwn;
  pwn.reserve(read.cloud.size());
  for (std::size_t i = 0; i < read.cloud.size(); ++i) {
    const auto& p = read.cloud.points[i];
    const auto& n = read.cloud.normals[i];
    pwn.emplace_back(Point(p.x(), p.y(), p.z()), Vector(n.x(), n.y(), n.z()));
  }
  const double cgal_spacing = CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
      pwn, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector>>()));
  Mesh mesh;
  const bool ok = CGAL::poisson_surface_reconstruction_delaunay(
      pwn.begin(), pwn.end(), CGAL::First_of_pair_property_map<std::pair<Point, Vector>>(),
      CGAL::Second_of_pair_property_map<std::pair<Point, Vector>>(), mesh, cgal_spacing);
  const double p1 = now();
  if (!ok) {
    std::printf("Poisson reconstruction failed\n");
    return 2;
  }
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::size_t p_contours = 0;
  for (double z : planes) {
    std::vector<std::vector<Point>> polylines;
    slicer(Kernel::Plane_3(0, 0, 1, -z), std::back_inserter(polylines));
    p_contours += polylines.size();
  }
  const double p2 = now();
  std::printf("Poisson  reconstruction %.3f s (%zu faces), Polygon_mesh_slicer %.3f s, total %.3f s; %zu polylines, "
              "peak %ld MB\n",
              p1 - p0, static_cast<std::size_t>(mesh.number_of_faces()), p2 - p1, p2 - p0, p_contours,
              peak_kb() / 1024);
  std::printf("\nratio (Poisson + slicer) / mlslice, end to end: %.2f\n", (p2 - p0) / (m3 - m0));
  return 0;
}
