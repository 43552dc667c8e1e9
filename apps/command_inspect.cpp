// mlslice inspect FILE: layers, contours and bounding box of any CLI or SLC file.
#include <iomanip>
#include <iostream>
#include <limits>

#include "apps/command_line.hpp"
#include "io/layer_file_stats.hpp"
#include "io/read_layers.hpp"

namespace mlslice {

namespace po = boost::program_options;

int run_inspect(const Args& args) {
  std::string file;
  bool per_layer = false;
  po::options_description options("Options");
  options.add_options()("input", po::value(&file)->required(), "a .cli or .slc file")(
      "layers", po::bool_switch(&per_layer), "one line per layer");
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  if (!parse_command(args, "mlslice inspect FILE [--layers]",
                     "Reads a CLI (ASCII or binary) or SLC file and prints its layers, contours and bounding box.",
                     options, positional, vm))
    return 0;
  const LayerFile f = read_layer_file(file);
  std::size_t polylines = 0, points = 0, outer = 0, holes = 0, hatches = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const FileLayer& l : f.layers) {
    polylines += l.polylines.size();
    hatches += l.hatches;
    lo.z() = std::min(lo.z(), l.z);
    hi.z() = std::max(hi.z(), l.z);
    for (const FilePolyline& p : l.polylines) {
      points += p.points.size();
      outer += p.dir == 1;
      holes += p.dir == 0;
      for (const auto& q : p.points) {
        lo.head<2>() = lo.head<2>().cwiseMin(q);
        hi.head<2>() = hi.head<2>().cwiseMax(q);
      }
    }
  }
  std::cout << std::setprecision(6);
  std::cout << file << ": " << f.format << ", units " << f.units << " mm, " << f.layers.size() << " layers, "
            << polylines << " polylines (" << outer << " outer, " << holes << " holes), " << points << " points";
  if (hatches > 0) std::cout << ", " << hatches << " hatches";
  std::cout << "\n";
  if (!f.layers.empty())
    std::cout << "bbox [" << lo.x() << ", " << lo.y() << ", " << lo.z() << "] .. [" << hi.x() << ", " << hi.y() << ", "
              << hi.z() << "] mm\n";
  double scan = 0, jump = 0;
  for (const FileLayer& l : f.layers) {
    const LayerScanStats st = layer_scan_stats(l);
    scan += st.scan_length;
    jump += st.jump_length;
    if (!per_layer) continue;
    std::size_t n = 0;
    for (const FilePolyline& p : l.polylines) n += p.points.size();
    std::cout << "z " << l.z << ": " << l.polylines.size() << " polylines, " << n << " points";
    if (st.hatches > 0)
      std::cout << ", " << st.hatches << " hatches, scan " << std::fixed << std::setprecision(3) << st.scan_length
                << " mm, jump " << st.jump_length << " mm, spacing " << st.spacing << " mm, scan x spacing / area "
                << st.fill_ratio << std::defaultfloat << std::setprecision(6);
    std::cout << "\n";
  }
  if (hatches > 0)
    std::cout << "hatches: scan " << std::fixed << std::setprecision(3) << scan << " mm, jump " << jump << " mm\n";
  return 0;
}

}  // namespace mlslice
