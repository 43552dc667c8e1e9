// The real-part corpus harness's CGAL side (bench/corpus.sh drives it):
//
//   mlslice_corpus prepare MESH.stl OUT [--points N] [--noise F] [--seed S] [--no-normals]
//       [--layers L] [--diagonal D]
//     Reads a mesh (OpenSCAD's STL), scales it about its box centre to a D mm diagonal
//     (150), and writes
//       OUT.ply         N points (100000) uniform by area, face normals unless
//                       --no-normals, Gaussian noise of F x D in each coordinate (0)
//       OUT.truth.json  the mesh's truth: closed, components, Euler characteristic, genus,
//                       the L (100) mid-layer planes and each plane's closed-contour count
//       OUT.slices.txt  the exact slices (CGAL::Polygon_mesh_slicer), "z k" then one
//                       polyline a line "n x1 y1 ... xn yn"
//   mlslice_corpus compare OUT.slices.txt LAYERS.cli
//     Per plane: the contour count of mlslice's CLI layers against the exact one, and the
//     symmetric distance of the contours (both ways, point to polyline, the exact slice
//     densified to 0.05 % of D); prints one JSON object: exact_layers, max and median
//     distance over D, and the planes whose count differs.
//   mlslice_corpus poisson OUT.ply OUT.slices.txt
//     The route users take today: CGAL's Poisson reconstruction of the points (as
//     bench/poisson_vs_mlslice.cpp), Polygon_mesh_slicer at the same planes, compared the
//     same way; prints one JSON object with its seconds.
//
// Randomness is seeded (std::mt19937_64, --seed). The mesh must be closed for the truth
// to be meaningful; a mesh that is not is reported as such ("closed": false).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct P2 {
  double x, y;
};
using Polyline = std::vector<P2>;
struct SliceLayer {
  double z = 0;
  std::vector<Polyline> closed;  // closed polylines, first point repeated
};

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "mlslice_corpus: %s\n", what.c_str());
  std::exit(1);
}

std::string arg(int argc, char** argv, const char* name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  return fallback;
}
bool flag(int argc, char** argv, const char* name) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return true;
  return false;
}

Mesh read_mesh(const std::string& path) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  if (!CGAL::IO::read_polygon_soup(path, points, faces) || faces.empty()) fail(path + ": cannot read a mesh");
  PMP::repair_polygon_soup(points, faces);  // STL repeats vertices per facet: merge them
  PMP::orient_polygon_soup(points, faces);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return mesh;
}

// Scales about the box centre so that the box diagonal is `diagonal` mm.
void scale_to(Mesh& mesh, double diagonal) {
  const auto box = CGAL::bounding_box(mesh.points().begin(), mesh.points().end());
  const Point c((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
  const double d = std::sqrt(CGAL::squared_distance(box.min(), box.max()));
  for (auto v : mesh.vertices()) mesh.point(v) = c + (mesh.point(v) - c) * (diagonal / d);
}

std::vector<SliceLayer> slice_mesh(const Mesh& mesh, const std::vector<double>& planes) {
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::vector<SliceLayer> out;
  for (double z : planes) {
    std::vector<std::vector<Point>> polylines;
    slicer(Kernel::Plane_3(0, 0, 1, -z), std::back_inserter(polylines));
    SliceLayer l;
    l.z = z;
    for (const auto& p : polylines) {
      if (p.size() < 4 || p.front() != p.back()) continue;  // open: not a contour
      Polyline q;
      for (const Point& x : p) q.push_back({x.x(), x.y()});
      l.closed.push_back(q);
    }
    out.push_back(l);
  }
  return out;
}

void write_slices(const std::string& path, const std::vector<SliceLayer>& layers) {
  std::ofstream f(path);
  f.precision(9);
  for (const SliceLayer& l : layers) {
    f << "z " << l.z << " " << l.closed.size() << "\n";
    for (const Polyline& p : l.closed) {
      f << p.size();
      for (const P2& x : p) f << " " << x.x << " " << x.y;
      f << "\n";
    }
  }
}

std::vector<SliceLayer> read_slices(const std::string& path) {
  std::ifstream f(path);
  if (!f) fail(path + ": cannot read");
  std::vector<SliceLayer> layers;
  for (std::string tag; f >> tag;) {
    if (tag != "z") fail(path + ": expected 'z'");
    SliceLayer l;
    std::size_t k = 0;
    f >> l.z >> k;
    for (std::size_t i = 0; i < k; ++i) {
      std::size_t n = 0;
      f >> n;
      Polyline p(n);
      for (P2& x : p) f >> x.x >> x.y;
      l.closed.push_back(p);
    }
    layers.push_back(l);
  }
  return layers;
}

// mlslice's CLI ASCII layers: $$LAYER/z and $$POLYLINE/id,dir,n,x,y,... (units 1 mm).
std::vector<SliceLayer> read_cli(const std::string& path) {
  std::ifstream f(path);
  if (!f) fail(path + ": cannot read");
  std::vector<SliceLayer> layers;
  double units = 1;
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("$$UNITS/", 0) == 0) units = std::stod(line.substr(8));
    if (line.rfind("$$LAYER/", 0) == 0) layers.push_back({units * std::stod(line.substr(8)), {}});
    if (line.rfind("$$POLYLINE/", 0) == 0 && !layers.empty()) {
      std::vector<double> v;
      std::stringstream s(line.substr(11));
      for (std::string item; std::getline(s, item, ',');) v.push_back(std::stod(item));
      Polyline p;
      for (std::size_t i = 3; i + 1 < v.size(); i += 2) p.push_back({units * v[i], units * v[i + 1]});
      layers.back().closed.push_back(p);
    }
  }
  return layers;
}

double segment_distance(const P2& p, const P2& a, const P2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l = dx * dx + dy * dy;
  const double t = l > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

// Distances from the points of `from` (densified to `step`) to the nearest segment of `to`,
// appended to `out` (`far` when `to` is empty); a bucket grid of `to`'s segments, searched
// ring by ring, keeps it near-linear.
void distances(const std::vector<Polyline>& from, const std::vector<Polyline>& to, double step, double far,
               std::vector<double>& out) {
  struct Seg {
    P2 a, b;
  };
  std::vector<Seg> segs;
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const Polyline& p : to)
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      segs.push_back({p[i], p[i + 1]});
      lo_x = std::min({lo_x, p[i].x, p[i + 1].x}), hi_x = std::max({hi_x, p[i].x, p[i + 1].x});
      lo_y = std::min({lo_y, p[i].y, p[i + 1].y}), hi_y = std::max({hi_y, p[i].y, p[i + 1].y});
    }
  std::vector<P2> pts;
  for (const Polyline& p : from)
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double len = std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = 0; k < n; ++k)
        pts.push_back({p[i].x + (p[i + 1].x - p[i].x) * k / n, p[i].y + (p[i + 1].y - p[i].y) * k / n});
    }
  if (segs.empty()) {
    out.insert(out.end(), pts.size(), far);
    return;
  }
  const int cells = 64;
  const double cell = std::max({(hi_x - lo_x) / cells, (hi_y - lo_y) / cells, 1e-9});
  auto cx = [&](double x) { return std::clamp(static_cast<int>((x - lo_x) / cell), 0, cells - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>((y - lo_y) / cell), 0, cells - 1); };
  std::vector<std::vector<std::size_t>> grid(cells * cells);
  for (std::size_t i = 0; i < segs.size(); ++i)
    for (int x = cx(std::min(segs[i].a.x, segs[i].b.x)); x <= cx(std::max(segs[i].a.x, segs[i].b.x)); ++x)
      for (int y = cy(std::min(segs[i].a.y, segs[i].b.y)); y <= cy(std::max(segs[i].a.y, segs[i].b.y)); ++y)
        grid[x * cells + y].push_back(i);
  for (const P2& p : pts) {
    // Rings of cells around the point's (clamped) cell until the ring is farther than the
    // best distance found; a point outside the grid starts from its distance to it.
    const int px = cx(p.x), py = cy(p.y);
    const double outside = std::hypot(std::max({lo_x - p.x, 0.0, p.x - hi_x}), std::max({lo_y - p.y, 0.0, p.y - hi_y}));
    double best = far;
    for (int r = 0; r < cells; ++r) {
      if (best < outside + (r - 1) * cell) break;
      for (int x = px - r; x <= px + r; ++x)
        for (int y = py - r; y <= py + r; ++y) {
          if (x < 0 || y < 0 || x >= cells || y >= cells) continue;
          if (std::max(std::abs(x - px), std::abs(y - py)) != r) continue;
          for (std::size_t i : grid[x * cells + y]) best = std::min(best, segment_distance(p, segs[i].a, segs[i].b));
        }
    }
    out.push_back(best);
  }
}

struct Comparison {
  std::size_t exact = 0;
  std::vector<std::string> differing;  // "z: got/true"
  double max = 0, median = 0;
};

Comparison compare(const std::vector<SliceLayer>& truth, const std::vector<SliceLayer>& got, double diagonal) {
  Comparison c;
  std::vector<double> d;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const SliceLayer* g = nullptr;
    for (const SliceLayer& l : got)
      if (std::abs(l.z - truth[k].z) < 1e-4) g = &l;
    const std::size_t n = g ? g->closed.size() : 0;
    if (n == truth[k].closed.size())
      ++c.exact;
    else {
      std::ostringstream s;
      s << truth[k].z << ": " << n << "/" << truth[k].closed.size();
      c.differing.push_back(s.str());
    }
    const std::vector<Polyline> none;
    const auto& mine = g ? g->closed : none;
    distances(mine, truth[k].closed, 5e-4 * diagonal, diagonal, d);
    distances(truth[k].closed, mine, 5e-4 * diagonal, diagonal, d);
  }
  if (!d.empty()) {
    std::sort(d.begin(), d.end());
    c.max = d.back() / diagonal;
    c.median = d[d.size() / 2] / diagonal;
  }
  return c;
}

void print_comparison(const Comparison& c, std::size_t layers, const char* extra) {
  std::printf("{\"layers\": %zu, \"exact_layers\": %zu, \"max_over_diagonal\": %.6g, \"median_over_diagonal\": %.6g%s, "
              "\"differing\": [",
              layers, c.exact, c.max, c.median, extra);
  for (std::size_t i = 0; i < c.differing.size(); ++i) std::printf("%s\"%s\"", i ? ", " : "", c.differing[i].c_str());
  std::printf("]}\n");
}

double diagonal_of(const std::vector<SliceLayer>& layers) {
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const SliceLayer& l : layers)
    for (const Polyline& p : l.closed)
      for (const P2& x : p) lo_x = std::min(lo_x, x.x), hi_x = std::max(hi_x, x.x), lo_y = std::min(lo_y, x.y),
                            hi_y = std::max(hi_y, x.y);
  const double dz = layers.size() > 1 ? (layers.back().z - layers.front().z) * layers.size() / (layers.size() - 1) : 0;
  return std::sqrt((hi_x - lo_x) * (hi_x - lo_x) + (hi_y - lo_y) * (hi_y - lo_y) + dz * dz);
}

int prepare(int argc, char** argv) {
  const std::string mesh_path = argv[2], out = argv[3];
  const std::size_t n = std::stoul(arg(argc, argv, "--points", "100000"));
  const double noise = std::stod(arg(argc, argv, "--noise", "0"));
  const unsigned long seed = std::stoul(arg(argc, argv, "--seed", "1"));
  const int layers = std::stoi(arg(argc, argv, "--layers", "100"));
  const double diagonal = std::stod(arg(argc, argv, "--diagonal", "150"));
  const bool normals = !flag(argc, argv, "--no-normals");
  // A scan with no bottom, as taken on a turntable or a table: the samples below the plane
  // through the height fraction F (of the part's, from its lowest point), tilted by T
  // degrees about x (rising with y), are not written. The truth is the closed mesh's.
  const double open_below = std::stod(arg(argc, argv, "--open-below", "-1"));
  const double open_tilt = std::stod(arg(argc, argv, "--open-tilt", "0"));
  Mesh mesh = read_mesh(mesh_path);
  scale_to(mesh, diagonal);
  // Truth: closedness, components, χ = V - E + F, genus = (2C - χ) / 2.
  const bool closed = CGAL::is_closed(mesh);
  std::vector<std::size_t> comp(mesh.number_of_faces());
  const std::size_t components =
      PMP::connected_components(mesh, CGAL::make_property_map(comp));
  const long chi = static_cast<long>(mesh.number_of_vertices()) - static_cast<long>(mesh.number_of_edges()) +
                   static_cast<long>(mesh.number_of_faces());
  const long genus = (2 * static_cast<long>(components) - chi) / 2;
  const auto box = CGAL::bounding_box(mesh.points().begin(), mesh.points().end());
  std::vector<double> planes;
  for (int k = 0; k < layers; ++k) planes.push_back(box.zmin() + (k + 0.5) * (box.zmax() - box.zmin()) / layers);
  const std::vector<SliceLayer> slices = slice_mesh(mesh, planes);
  write_slices(out + ".slices.txt", slices);
  {
    std::ofstream t(out + ".truth.json");
    t.precision(9);
    t << "{\"mesh\": \"" << mesh_path << "\", \"faces\": " << mesh.number_of_faces() << ", \"closed\": "
      << (closed ? "true" : "false") << ", \"components\": " << components << ", \"euler\": " << chi
      << ", \"genus\": " << genus << ", \"diagonal\": " << diagonal << ", \"planes\": [";
    for (std::size_t k = 0; k < planes.size(); ++k) t << (k ? "," : "") << planes[k];
    t << "], \"contours\": [";
    for (std::size_t k = 0; k < slices.size(); ++k) t << (k ? "," : "") << slices[k].closed.size();
    t << "]}\n";
  }
  // Samples uniform by area: a face by its area (cumulative table), a point by the square
  // root trick, then the noise.
  std::vector<Mesh::Face_index> faces(mesh.faces().begin(), mesh.faces().end());
  std::vector<double> cumulative;
  double total = 0;
  for (auto f : faces) {
    auto h = mesh.halfedge(f);
    const Point &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
                &c = mesh.point(mesh.target(mesh.next(h)));
    total += std::sqrt(CGAL::squared_area(a, b, c));
    cumulative.push_back(total);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, noise * diagonal);
  const double cy = (box.ymin() + box.ymax()) / 2, slope = std::tan(open_tilt * 3.14159265358979323846 / 180);
  auto removed = [&](const Point& p) {
    return open_below >= 0 && p.z() < box.zmin() + open_below * (box.zmax() - box.zmin()) + slope * (p.y() - cy);
  };
  std::ostringstream rows;
  rows.precision(9);
  std::size_t written = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f =
        std::min<std::size_t>(faces.size() - 1, std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) -
                                                    cumulative.begin());
    auto h = mesh.halfedge(faces[f]);
    const Point &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
                &c = mesh.point(mesh.target(mesh.next(h)));
    const double r1 = std::sqrt(u(rng)), r2 = u(rng);
    Point p = a + (b - a) * (r1 * (1 - r2)) + (c - a) * (r1 * r2);
    if (noise > 0) p = p + Vector(g(rng), g(rng), g(rng));
    if (removed(p)) continue;
    ++written;
    rows << p.x() << " " << p.y() << " " << p.z();
    if (normals) {
      Vector nv = CGAL::cross_product(b - a, c - a);
      nv = nv / std::sqrt(nv.squared_length());
      rows << " " << nv.x() << " " << nv.y() << " " << nv.z();
    }
    rows << "\n";
  }
  std::ofstream ply(out + ".ply");
  ply << "ply\nformat ascii 1.0\nelement vertex " << written
      << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (normals) ply << "property double nx\nproperty double ny\nproperty double nz\n";
  ply << "end_header\n" << rows.str();
  std::printf(
      "{\"closed\": %s, \"components\": %zu, \"euler\": %ld, \"genus\": %ld, \"faces\": %zu, \"points\": %zu}\n",
      closed ? "true" : "false", components, chi, genus, static_cast<std::size_t>(mesh.number_of_faces()), written);
  return 0;
}

// `from`: only the truth's layers at or above this height are compared (a part cut with
// --cut starts there); the diagonal stays the whole part's.
int compare_cli(int argc, char** argv) {
  std::vector<SliceLayer> truth = read_slices(argv[2]);
  const std::vector<SliceLayer> got = read_cli(argv[3]);
  const double diagonal = diagonal_of(truth);
  const double from = std::stod(arg(argc, argv, "--from", "-1e300"));
  truth.erase(std::remove_if(truth.begin(), truth.end(), [&](const SliceLayer& l) { return l.z < from; }), truth.end());
  print_comparison(compare(truth, got, diagonal), truth.size(), "");
  return 0;
}

int poisson(char** argv) {
  const std::string cloud = argv[2];
  const std::vector<SliceLayer> truth = read_slices(argv[3]);
  const double t0 = now();
  std::vector<std::pair<Point, Vector>> pwn;
  {
    std::ifstream f(cloud);
    std::string line;
    std::size_t n = 0;
    while (std::getline(f, line) && line != "end_header")
      if (line.rfind("element vertex ", 0) == 0) n = std::stoul(line.substr(15));
    for (std::size_t i = 0; i < n; ++i) {
      double x, y, z, a, b, c;
      f >> x >> y >> z >> a >> b >> c;
      pwn.emplace_back(Point(x, y, z), Vector(a, b, c));
    }
  }
  const double t1 = now();
  using PointMap = CGAL::First_of_pair_property_map<std::pair<Point, Vector>>;
  using NormalMap = CGAL::Second_of_pair_property_map<std::pair<Point, Vector>>;
  const double spacing = CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
      pwn, 6, CGAL::parameters::point_map(PointMap()));
  Mesh mesh;
  const bool ok =
      CGAL::poisson_surface_reconstruction_delaunay(pwn.begin(), pwn.end(), PointMap(), NormalMap(), mesh, spacing);
  if (!ok) fail("Poisson reconstruction failed");
  std::vector<double> planes;
  for (const SliceLayer& l : truth) planes.push_back(l.z);
  const std::vector<SliceLayer> got = slice_mesh(mesh, planes);
  const double t2 = now();
  std::vector<std::size_t> comp(mesh.number_of_faces());
  const std::size_t components = PMP::connected_components(mesh, CGAL::make_property_map(comp));
  const long chi = static_cast<long>(mesh.number_of_vertices()) - static_cast<long>(mesh.number_of_edges()) +
                   static_cast<long>(mesh.number_of_faces());
  char extra[256];
  std::snprintf(extra, sizeof extra, ", \"seconds\": %.3f, \"components\": %zu, \"genus\": %ld, \"closed\": %s", t2 - t1,
                components, (2 * static_cast<long>(components) - chi) / 2, CGAL::is_closed(mesh) ? "true" : "false");
  print_comparison(compare(truth, got, diagonal_of(truth)), truth.size(), extra);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: mlslice_corpus prepare MESH.stl OUT [--points N] [--noise F] [--seed S] [--no-normals] [--layers L]\n"
      "                              [--open-below F] [--open-tilt DEG]\n"
      "       mlslice_corpus compare OUT.slices.txt LAYERS.cli [--from Z]\n"
      "       mlslice_corpus poisson OUT.ply OUT.slices.txt\n";
  if (argc >= 4 && std::strcmp(argv[1], "prepare") == 0) return prepare(argc, argv);
  if ((argc == 4 || argc == 6) && std::strcmp(argv[1], "compare") == 0) return compare_cli(argc, argv);
  if (argc == 4 && std::strcmp(argv[1], "poisson") == 0) return poisson(argv);
  std::fputs(usage.c_str(), stderr);
  return 1;
}
