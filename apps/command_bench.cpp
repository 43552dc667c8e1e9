// mlslice bench: speed of the MLS engine on a sampled torus, the CGAL kd-tree and the
// uniform grid measured side by side in the same run (the kd-tree is the baseline).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <thread>

#include "apps/command_line.hpp"
#include "apps/timer.hpp"
#include "core/analytic_shape.hpp"
#include "core/mls_surface.hpp"
#include "core/parallel_for.hpp"
#include "core/spatial_sort.hpp"
#include "core/uniform_grid_index.hpp"
#include "io/cgal_kd_tree_index.hpp"
#include "io/point_cloud_normals.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

// Runs body(t, begin, end) for each thread t over its contiguous chunk of [0, n), on
// core's parallel_for (one index per thread).
template <class Body>
void parallel_chunks(std::size_t n, unsigned threads, Body body) {
  parallel_for(threads, threads, [&](std::size_t t) { body(t, n * t / threads, n * (t + 1) / threads); });
}

struct Rates {
  double search_us = 0;  // µs per radius query
  double grad_us = 0;    // µs per g + ∇g (search included)
  double hess_us = 0;    // µs per g + ∇g + H (search included)
  double neighbours = 0;
};

double checksum_sink = 0;  // keeps the optimiser from dropping the evaluations

Rates measure_once(const SpatialIndex& index, const MlsSurface& surface, const std::vector<Eigen::Vector3d>& q,
                   unsigned threads) {
  Rates r;
  const double cutoff = surface.kernel().cutoff();
  std::vector<double> partial(threads, 0.0);
  Timer t;
  parallel_chunks(q.size(), threads, [&](std::size_t th, std::size_t b, std::size_t e) {
    std::vector<std::uint32_t> buf;
    std::size_t total = 0;
    for (std::size_t i = b; i < e; ++i) {
      index.radius_search(q[i], cutoff, buf);
      total += buf.size();
    }
    partial[th] = static_cast<double>(total);
  });
  r.search_us = t.lap() * 1e6 / static_cast<double>(q.size()) * threads;
  for (double p : partial) r.neighbours += p;
  r.neighbours /= static_cast<double>(q.size());
  for (MlsOrder order : {MlsOrder::Gradient, MlsOrder::Hessian}) {
    std::vector<double> sums(threads, 0.0);
    t.lap();
    parallel_chunks(q.size(), threads, [&](std::size_t th, std::size_t b, std::size_t e) {
      double s = 0;
      for (std::size_t i = b; i < e; ++i) {
        const MlsSample m = surface.evaluate(q[i], order);
        s += m.g + m.grad.x() + m.hess(0, 0);
      }
      sums[th] = s;
    });
    const double us = t.lap() * 1e6 / static_cast<double>(q.size()) * threads;
    (order == MlsOrder::Gradient ? r.grad_us : r.hess_us) = us;
    for (double s : sums) checksum_sink += s;
  }
  return r;
}

// Best of three runs: the least disturbed by whatever else the machine does.
Rates measure(const SpatialIndex& index, const MlsSurface& surface, const std::vector<Eigen::Vector3d>& q,
              unsigned threads) {
  Rates best = measure_once(index, surface, q, threads);
  for (int rep = 1; rep < 3; ++rep) {
    const Rates r = measure_once(index, surface, q, threads);
    best.search_us = std::min(best.search_us, r.search_us);
    best.grad_us = std::min(best.grad_us, r.grad_us);
    best.hess_us = std::min(best.hess_us, r.hess_us);
  }
  return best;
}

}  // namespace

int run_bench(const Args& args) {
  std::size_t n = 100000, queries = 200000;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::uint64_t seed = 1;
  bool unsorted = false;
  po::options_description options("Options");
  options.add_options()("points", po::value(&n)->default_value(100000), "points sampled on the torus")(
      "queries", po::value(&queries)->default_value(200000), "query points near the surface")(
      "threads", po::value(&threads), "threads for the multi-thread row (default: all cores)")(
      "seed", po::value(&seed)->default_value(1), "random seed")("unsorted", po::bool_switch(&unsorted),
                                                                 "keep the points in sampling order (no spatial sort)");
  po::positional_options_description positional;
  po::variables_map vm;
  if (!parse_command(args, "mlslice bench [--points N] [--queries Q] [--threads T]",
                     "Samples a flat torus (R 10, r 4 mm) with exact normals, h = 2 x average spacing, and\n"
                     "times the neighbour search alone, g + grad g and g + grad g + Hessian for the CGAL\n"
                     "kd-tree (baseline) and the uniform grid, at query points within 0.5 h of the\n"
                     "surface, in random order and in slice order (sorted along z, then around the axis,\n"
                     "as marching visits them). Each row is the best of three runs.",
                     options, positional, vm))
    return 0;
  if (n < 100 || queries < 1) throw po::error("--points must be at least 100 and --queries at least 1");
  threads = std::max(1u, threads);

  Random rng(seed);
  const auto torus = make_shape(ShapeKind::TorusFlat);
  PointCloud cloud = sample_shape(*torus, n, 0.0, rng);
  Timer t;
  const double spacing = average_spacing(cloud, 6);
  const double t_spacing = t.lap();
  const double h = 2.0 * spacing;
  if (!unsorted) spatial_sort(cloud, 3.0 * h);
  const double t_sort = t.lap();
  const CgalKdTreeIndex kdtree(cloud.points);
  const double t_kd = t.lap();
  const UniformGridIndex grid(cloud.points, 3.0 * h);
  const double t_grid = t.lap();
  const MlsSurface on_kd(cloud, kdtree, h), on_grid(cloud, grid, h);

  std::vector<Eigen::Vector3d> random_order(queries);
  for (auto& x : random_order) {
    const std::size_t i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)) % n;
    x = cloud.points[i] + rng.uniform(-0.5, 0.5) * h * cloud.normals[i];
  }
  std::vector<Eigen::Vector3d> slice_order = random_order;
  std::sort(slice_order.begin(), slice_order.end(), [h](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const long za = std::lround(std::floor(a.z() / h)), zb = std::lround(std::floor(b.z() / h));
    if (za != zb) return za < zb;
    return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x());
  });

  std::cout << std::fixed << std::setprecision(3);
  std::cout << "mlslice bench: flat torus, " << n << " points, " << queries << " queries, h = " << h
            << " mm (2 x spacing " << spacing << "), cutoff 3h\n";
  std::cout << "setup: average spacing " << t_spacing << " s, spatial sort " << t_sort << " s"
            << (unsorted ? " (skipped: --unsorted)" : "") << ", kd-tree build " << t_kd << " s, grid build " << t_grid
            << " s\n\n";
  std::cout << "one thread, microseconds per query (M/s in brackets)\n";
  std::cout << std::left << std::setw(34) << "row" << std::right << std::setw(18) << "kdtree (baseline)"
            << std::setw(18) << "grid" << std::setw(14) << "kdtree/grid"
            << "\n";
  for (const auto& [label, q] :
       {std::pair<const char*, const std::vector<Eigen::Vector3d>*>{"random order", &random_order},
        {"slice order", &slice_order}}) {
    const Rates a = measure(kdtree, on_kd, *q, 1);
    const Rates b = measure(grid, on_grid, *q, 1);
    auto row = [&](const std::string& name, double x, double y) {
      std::ostringstream cx, cy;
      cx << std::fixed << std::setprecision(2) << x << " (" << std::setprecision(2) << 1.0 / x << ")";
      cy << std::fixed << std::setprecision(2) << y << " (" << std::setprecision(2) << 1.0 / y << ")";
      std::cout << std::left << std::setw(34) << (std::string(label) + ", " + name) << std::right << std::setw(18)
                << cx.str() << std::setw(18) << cy.str() << std::setw(14) << std::setprecision(2) << x / y << "\n";
    };
    row("search only", a.search_us, b.search_us);
    row("g + grad g", a.grad_us, b.grad_us);
    row("g + grad g + Hessian", a.hess_us, b.hess_us);
    std::cout << std::left << std::setw(34) << (std::string(label) + ", search share of g+grad") << std::right
              << std::setw(17) << std::setprecision(0) << 100.0 * a.search_us / a.grad_us << "%" << std::setw(17)
              << 100.0 * b.search_us / b.grad_us << "%\n";
    std::cout << std::left << std::setw(34) << (std::string(label) + ", neighbours per query") << std::right
              << std::setw(18) << std::setprecision(1) << a.neighbours << std::setw(18) << b.neighbours << "\n"
              << std::setprecision(3);
  }
  const Rates one = measure(grid, on_grid, slice_order, 1);
  const Rates many = measure(grid, on_grid, slice_order, threads);
  std::cout << "\ngrid, slice order, g + grad g: 1 thread " << std::setprecision(2) << 1.0 / one.grad_us << " M/s, "
            << threads << " threads " << threads / many.grad_us << " M/s, speedup "
            << one.grad_us * threads / many.grad_us << "x\n";
  if (checksum_sink == 12345.678) std::cout << "";  // never true; uses the sink
  return 0;
}

}  // namespace mlslice
