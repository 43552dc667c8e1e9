// mlslice sample SHAPE -n N -o FILE: point clouds on analytic surfaces with exact normals.
#include <iostream>

#include "apps/command_line.hpp"
#include "core/analytic_mesh.hpp"
#include "core/analytic_shape.hpp"
#include "core/input_error.hpp"
#include "io/point_format.hpp"
#include "io/write_point_cloud.hpp"
#include "io/write_stl.hpp"

namespace mlslice {

namespace po = boost::program_options;

int run_sample(const Args& args) {
  std::string shape_arg, output, format_arg, mesh;
  std::size_t n = 20000;
  double noise = 0.0;
  std::uint64_t seed = 1;
  bool no_normals = false, list = false, single = false;
  po::options_description options("Options");
  options.add_options()("shape", po::value(&shape_arg), "shape name (see --list)")(
      "points,n", po::value(&n)->default_value(20000), "number of points")(
      "output,o", po::value(&output), "output file (.ply binary, .xyz, .pwn or .off)")(
      "format", po::value(&format_arg), "output format (default: from the extension)")(
      "noise", po::value(&noise)->default_value(0.0), "standard deviation of isotropic Gaussian noise, mm")(
      "seed", po::value(&seed)->default_value(1), "random seed (same seed, same file)")(
      "no-normals", po::bool_switch(&no_normals), "write points only")(
      "float", po::bool_switch(&single), "PLY: write float32 instead of float64 (half the size)")(
      "mesh", po::value(&mesh), "also write the exact shape as a binary STL (sphere, torus-flat, box, box-hole)")(
      "list", po::bool_switch(&list), "list the shapes and exit");
  po::positional_options_description positional;
  positional.add("shape", 1);
  po::variables_map vm;
  if (!parse_command(args, "mlslice sample SHAPE -n N -o FILE [--noise S] [--seed K] [--no-normals]",
                     "Samples N points uniformly by area on an analytic closed surface, with exact\n"
                     "outward normals. Sizes are in mm; every shape is centred on the origin.",
                     options, positional, vm))
    return 0;
  if (list) {
    for (ShapeKind k : all_shape_kinds()) {
      const auto s = make_shape(k);
      const BoundingBox b = s->bounds();
      std::cout << shape_name(k) << "  genus " << s->genus() << ", size " << b.extent().x() << " x " << b.extent().y()
                << " x " << b.extent().z() << " mm\n";
    }
    return 0;
  }
  if (shape_arg.empty()) throw po::error("missing SHAPE (see mlslice sample --list)");
  const auto kind = parse_shape_kind(shape_arg);
  if (!kind) throw InputError("unknown shape '" + shape_arg + "', expected one of mlslice sample --list");
  if (!mesh.empty()) {
    TriangleMesh m;
    try {
      m = mesh_shape(*kind, 256);
    } catch (const std::invalid_argument& e) {
      throw InputError("--mesh: " + std::string(e.what()));
    }
    write_stl(mesh, m);
    if (output.empty()) return 0;
  }
  if (output.empty()) throw po::error("missing --output FILE");
  if (n < 1 || n > 100000000) throw InputError("--points: " + std::to_string(n) + ", expected 1 to 100000000");
  if (!(noise >= 0)) throw InputError("--noise: expected a non-negative number of mm");
  PointFormat format;
  if (!format_arg.empty()) {
    const auto f = parse_point_format(format_arg);
    if (!f) throw InputError("--format: '" + format_arg + "', expected ply, xyz, pwn or off");
    format = *f;
  } else {
    format = format_from_path(output);
  }
  Random rng(seed);
  const auto shape = make_shape(*kind);
  PointCloud cloud = sample_shape(*shape, n, noise, rng);
  if (no_normals) cloud.normals.clear();
  write_point_cloud(cloud, output, format, single ? PlyScalar::Float : PlyScalar::Double);
  return 0;
}

}  // namespace mlslice
