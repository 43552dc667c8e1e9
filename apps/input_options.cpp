#include "apps/input_options.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "apps/timer.hpp"
#include "core/input_error.hpp"
#include "core/morse_analysis.hpp"
#include "core/noise_estimate.hpp"
#include "core/spatial_sort.hpp"
#include "core/surface_fit.hpp"
#include "core/uniform_grid_index.hpp"
#include "core/validate_cloud.hpp"
#include "io/cgal_kd_tree_index.hpp"
#include "io/read_point_cloud.hpp"

namespace mlslice {

namespace po = boost::program_options;

po::options_description input_options_description(InputOptions& o) {
  po::options_description d("Input options");
  d.add_options()("format", po::value(&o.format), "input format: ply, xyz, pwn or off (default: from the extension)")(
      "scale", po::value(&o.scale)->default_value(1.0), "multiply coordinates by S (after --units)")(
      "units", po::value(&o.units)->default_value("mm"), "units of the input: mm, inch or m (output is mm)")(
      "rotate-x", po::value(&o.rotate_x)->default_value(0.0), "rotate the part about x first, degrees")(
      "rotate-y", po::value(&o.rotate_y)->default_value(0.0), "then about y, degrees")(
      "rotate", po::value(&o.rotate_z)->default_value(0.0),
      "then about z, degrees (PrusaSlicer's names; always x, y, z in that order)")(
      "normals", po::value(&o.normals)->default_value("auto"),
      "auto (the file's if it has them, else estimate), file, or estimate")(
      "normal-k", po::value(&o.normal_k)->default_value(18), "neighbours for normal estimation")(
      "normal-fit", po::value(&o.normal_fit)->default_value("jet"), "normal estimation: jet or pca")(
      "mls-h", po::value(&o.mls_h), "MLS Gaussian width h in mm (default: 2 x average spacing)")(
      "index", po::value(&o.index)->default_value("grid"),
      "neighbour search: grid (cell-sorted uniform grid) or kdtree (CGAL)")(
      "threads", po::value(&o.threads), "worker threads of every stage (default: all cores)")(
      "cut", po::value(&o.cut),
      "keep what lies above a plane Z mm above the part's lowest point, closed there (a scan with no bottom); "
      "auto: just above an open boundary in the part's lower half")(
      "keep-small-parts", po::bool_switch(&o.keep_small_parts),
      "slice small clusters of samples (under 1 % of the largest part's) as parts instead of dropping them");
  return d;
}

namespace {

double unit_factor(const InputOptions& o) {
  double f;
  if (o.units == "mm")
    f = 1.0;
  else if (o.units == "inch")
    f = 25.4;
  else if (o.units == "m")
    f = 1000.0;
  else
    throw InputError("--units: '" + o.units + "', expected mm, inch or m");
  if (!(std::isfinite(o.scale) && o.scale > 0))
    throw InputError("--scale: " + std::to_string(o.scale) + ", expected a positive number");
  return f * o.scale;
}

// --rotate-x, then --rotate-y, then --rotate, on points and normals.
void rotate_cloud(PointCloud& cloud, const InputOptions& o) {
  if (o.rotate_x == 0 && o.rotate_y == 0 && o.rotate_z == 0) return;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(o.rotate_z * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(o.rotate_y * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(o.rotate_x * kDeg, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  for (auto& p : cloud.points) p = r * p;
  for (auto& n : cloud.normals) n = r * n;
}

std::string size_warning(const PointCloud& cloud, const InputOptions& o) {
  if (cloud.points.empty()) return "";
  const Eigen::Vector3d e = bounding_box(cloud.points).extent();
  const double side = e.maxCoeff();
  if (side >= kMinPartSize && side <= kMaxPartSize) return "";
  std::ostringstream m;
  m << std::fixed << std::setprecision(side < kMinPartSize ? 3 : 0) << "the part is " << e.x() << " x " << e.y()
    << " x " << e.z() << " mm (--units " << o.units << ", --scale " << std::defaultfloat << o.scale
    << "): " << (side < kMinPartSize ? "under 1 mm" : "over 2 m")
    << ", almost always a unit mistake: is the file in " << o.units << "? (--units mm, inch or m; --scale S)";
  return m.str();
}

void check_options(const InputOptions& o) {
  for (const double a : {o.rotate_x, o.rotate_y, o.rotate_z})
    if (!std::isfinite(a)) throw InputError("--rotate, --rotate-x, --rotate-y: expected degrees");
  if (o.normals != "auto" && o.normals != "file" && o.normals != "estimate")
    throw InputError("--normals: '" + o.normals + "', expected auto, file or estimate");
  if (o.normal_fit != "jet" && o.normal_fit != "pca")
    throw InputError("--normal-fit: '" + o.normal_fit + "', expected jet or pca");
  if (o.normal_k < 3 || o.normal_k > 1000)
    throw InputError("--normal-k: " + std::to_string(o.normal_k) + ", expected 3 to 1000");
  if (o.mls_h < 0 || !std::isfinite(o.mls_h))
    throw InputError("--mls-h: " + std::to_string(o.mls_h) + ", expected a positive length in mm");
  if (o.index != "grid" && o.index != "kdtree") throw InputError("--index: '" + o.index + "', expected grid or kdtree");
  if (!o.format.empty() && !parse_point_format(o.format))
    throw InputError("--format: '" + o.format + "', expected ply, xyz, pwn or off");
  if (!o.cut.empty() && o.cut != "auto") {
    std::size_t used = 0;
    double z = NAN;
    try {
      z = std::stod(o.cut, &used);
    } catch (const std::exception&) {
    }
    if (used != o.cut.size() || !std::isfinite(z) || !(z > 0))
      throw InputError("--cut: '" + o.cut + "', expected a height in mm above the part's lowest point, or auto");
  }
}

std::string format_point(const Eigen::Vector3d& p) {
  std::ostringstream m;
  m << std::setprecision(4) << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return m.str();
}

// --cut's plane (f = z), or nullopt for --cut auto on a closed scan. Throws InputError
// when --cut auto finds no cut that would close the scan, or a height is above the part.
std::optional<double> cut_height(const PreparedInput& in, const InputOptions& o, const HeightFunction& f, double lo,
                                 double hi) {
  if (o.cut != "auto") {
    const double z = std::stod(o.cut), margin = kCutMargin * in.h;
    if (!(lo + z < hi) || !(z > margin)) {
      std::ostringstream m;
      m << std::setprecision(4) << "--cut: " << z << " mm, expected a height between " << margin << " mm ("
        << kCutMargin << " h: the cap lies that far below the cut) and the part's " << hi - lo
        << " mm (above its lowest point), or auto";
      throw InputError(m.str());
    }
    return lo + z;
  }
  if (!is_open(in.boundary)) return std::nullopt;
  const AutoCut cut = auto_cut_height(in.cloud, in.boundary, f, MlsKernel{in.h}.cutoff(), in.h);
  if (cut.status == AutoCutStatus::Ok) return cut.z;
  std::ostringstream m;
  m << std::setprecision(4) << in.path << ": --cut auto: the scan's open boundary (" << in.boundary.samples.size()
    << " samples around " << format_point(in.boundary.centre) << " mm, z " << in.boundary.min.z() << " to "
    << in.boundary.max.z() << ") ";
  if (cut.status == AutoCutStatus::Elsewhere)
    m << "does not lie in the lower half of the part (z " << lo << " to " << hi << "): no cut closes it";
  else
    m << "lies too close to the part's top (z " << hi << "): the cut, " << cut.z - in.boundary.max.z()
      << " mm above the boundary (the MLS support and the cap's margin), would leave nothing";
  m << "; fill the hole or scan the missing side";
  throw InputError(m.str());
}

// Outliers, and small clusters unless --keep-small-parts, dropped from the cloud and the
// surface made again without them.
template <class Rebuild>
void drop_stray_samples(PreparedInput& in, const InputOptions& o, Rebuild&& rebuild_surface) {
  in.stray = find_stray_samples(*in.surface, kSamplePartsRadius * in.h);
  in.small_clusters_kept = o.keep_small_parts;
  std::vector<std::uint32_t> drop = in.stray.outliers;
  if (!o.keep_small_parts) {
    drop.insert(drop.end(), in.stray.cluster_samples.begin(), in.stray.cluster_samples.end());
    std::sort(drop.begin(), drop.end());
  }
  if (drop.empty()) return;
  if (static_cast<double>(drop.size()) > kMaxStrayFraction * static_cast<double>(in.cloud.size())) {
    std::ostringstream m;
    m << std::setprecision(4) << in.path << ": " << drop.size() << " of " << in.cloud.size()
      << " samples have fewer than " << kMinSupport << " others within " << MlsKernel{in.h}.cutoff()
      << " mm or lie in small clusters: h = " << in.h << " mm does not fit samples " << in.average_spacing
      << " mm apart (--mls-h too small?), or the scan is mostly noise";
    throw InputError(m.str());
  }
  // The spacing and h stay as measured with the strays: they are under 5 % of the samples.
  in.cloud = without_samples(in.cloud, drop);
  rebuild_surface();
}

// --cut: the cloud cut at the plane and capped, the surface and the boundary made again
// (h kept: the samples above the cut are the scan's own).
template <class Rebuild>
void apply_cut(PreparedInput& in, const InputOptions& o, Rebuild&& rebuild_surface) {
  const HeightFunction f;  // the cut is horizontal, after the rotation options
  double lo = INFINITY, hi = -INFINITY;  // the part's heights before the cut
  for (const Eigen::Vector3d& p : in.cloud.points) lo = std::min(lo, f(p)), hi = std::max(hi, f(p));
  const std::optional<double> z = cut_height(in, o, f, lo, hi);
  in.cut_automatic = o.cut == "auto";
  in.cut = PlanarCut{};
  if (!z) {
    in.cut->status = CutStatus::NotNeeded;
    return;
  }
  // How high the open boundary reaches (--cut auto: the cut less the support and margin).
  if (in.cut_automatic) in.boundary_fraction = (*z - MlsKernel{in.h}.cutoff() - kCutMargin * in.h - lo) / (hi - lo);
  PlanarCut cut = cut_and_cap(*in.surface, f, *z, in.average_spacing);
  if (cut.status != CutStatus::Ok) {
    std::ostringstream m;
    m << std::setprecision(4) << in.path << ": --cut " << o.cut << ": the plane z = " << *z << " mm ";
    if (cut.status == CutStatus::NoCrossSection)
      m << "meets no surface of the scan";
    else
      m << "meets the surface in " << cut.open_pieces << " piece(s) that do not close (an open boundary "
        << "within reach of it?): cut a little higher";
    throw InputError(m.str());
  }
  in.cloud = std::move(cut.cloud);
  cut.cloud = PointCloud{};
  in.cut = std::move(cut);
  rebuild_surface();
  in.boundary = find_open_boundary(in.cloud, *in.index, kBoundaryRadiusFactor * in.h, kBoundaryMaxGap, o.threads);
}

}  // namespace

PreparedInput prepare_input(const std::string& path, const InputOptions& o) {
  check_options(o);
  PreparedInput in;
  in.path = path;
  in.unit_factor = unit_factor(o);
  Timer timer;

  std::optional<PointFormat> format;
  if (!o.format.empty()) format = parse_point_format(o.format);
  ReadPointsResult read = read_point_cloud(path, format);
  in.format = read.format;
  in.normals_in_file = read.normals_in_file;
  in.cloud = std::move(read.cloud);
  in.timing.emplace_back("read", timer.lap());

  if (in.unit_factor != 1.0)
    for (auto& p : in.cloud.points) p *= in.unit_factor;
  rotate_cloud(in.cloud, o);
  in.size_warning = size_warning(in.cloud, o);
  const bool estimate = o.normals == "estimate" || (o.normals == "auto" && !in.normals_in_file);
  if (o.normals == "file" && !in.normals_in_file)
    throw InputError(path + ": the file has no normals (--normals file), expected nx ny nz or use --normals estimate");
  if (estimate) in.cloud.normals.clear();
  validate_cloud(in.cloud, path);
  for (auto& n : in.cloud.normals) n.normalize();
  in.timing.emplace_back("validate", timer.lap());

  if (estimate) {
    in.normal_report = estimate_normals(in.cloud, static_cast<std::size_t>(o.normal_k),
                                        o.normal_fit == "pca" ? NormalFit::Pca : NormalFit::Jet, o.threads);
    in.normals_estimated = true;
  }
  in.timing.emplace_back("normals", timer.lap());

  in.average_spacing = average_spacing(in.cloud, 6, o.threads);
  if (!(in.average_spacing > 0)) throw InputError(path + ": the points have zero spacing (duplicates only?)");
  in.h_automatic = !(o.mls_h > 0);
  in.h = in.h_automatic ? kAutoHFactor * in.average_spacing : o.mls_h;
  in.timing.emplace_back("spacing", timer.lap());

  auto build_surface = [&in] {
    const double cutoff = MlsKernel{in.h}.cutoff();
    spatial_sort(in.cloud, cutoff);  // neighbours close in memory: about 2x faster evaluation
    if (in.index_kind == "kdtree")
      in.index = std::make_unique<CgalKdTreeIndex>(in.cloud.points);
    else
      in.index = std::make_unique<UniformGridIndex>(in.cloud.points, cutoff);
    in.surface = std::make_unique<MlsSurface>(in.cloud, *in.index, in.h);
  };
  in.index_kind = o.index;
  build_surface();
  in.timing.emplace_back("index", timer.lap());
  drop_stray_samples(in, o, build_surface);
  in.timing.emplace_back("stray", timer.lap());
  if (in.h_automatic) {
    in.noise_sigma = estimate_noise(*in.surface, kNoiseProbes, o.threads).sigma;
    in.fit_spread = measure_surface_fit(*in.surface, kFitProbes, o.threads).spread;
    if (in.fit_spread > kFitThreshold * in.average_spacing) {
      in.h = kNoisyHFactor * in.average_spacing;
      build_surface();
    }
    in.timing.emplace_back("noise", timer.lap());
  }
  in.boundary = find_open_boundary(in.cloud, *in.index, kBoundaryRadiusFactor * in.h, kBoundaryMaxGap, o.threads);
  in.timing.emplace_back("boundary", timer.lap());
  if (!o.cut.empty()) {
    apply_cut(in, o, build_surface);
    in.timing.emplace_back("cut", timer.lap());
  }
  return in;
}

std::string describe_cut(const PreparedInput& in) {
  if (!in.cut) return "";
  const PlanarCut& c = *in.cut;
  std::ostringstream m;
  m << std::setprecision(4) << in.path << ": ";
  if (c.status == CutStatus::NotNeeded) {
    m << "--cut auto: the scan is closed, nothing cut";
    return m.str();
  }
  m << (in.cut_automatic ? "--cut auto" : "--cut") << ": cut at z = " << c.z << " mm, " << c.dropped
    << " samples below it dropped, the cross-section (" << c.contours << " contour(s), " << c.cap_area
    << " mm²) closed with " << c.cap_samples << " samples";
  return m.str();
}

std::vector<std::string> stray_warnings(const PreparedInput& in) {
  std::vector<std::string> out;
  const StraySamples& s = in.stray;
  if (!s.outliers.empty()) {
    std::ostringstream m;
    m << std::setprecision(4) << s.outliers.size() << " outlier sample(s) dropped (fewer than " << kMinSupport
      << " other samples within " << MlsKernel{in.h}.cutoff() << " mm, the MLS kernel's reach)";
    out.push_back(m.str());
  }
  if (!s.small_clusters.empty()) {
    std::ostringstream m;
    m << std::setprecision(4) << s.small_clusters.size() << " small cluster(s) of samples (under "
      << 100 * kSmallPartFraction << " % of the largest part's) "
      << (in.small_clusters_kept ? "kept as parts" : "not sliced") << ": ";
    for (std::size_t k = 0; k < s.small_clusters.size() && k < 3; ++k)
      m << (k ? ", " : "") << s.small_clusters[k].samples << " samples around "
        << format_point(s.small_clusters[k].centre) << " mm";
    if (s.small_clusters.size() > 3) m << ", ...";
    m << (in.small_clusters_kept ? " (--keep-small-parts)" : "; --keep-small-parts slices them");
    out.push_back(m.str());
  }
  return out;
}

void write_stray_json(JsonWriter& j, const PreparedInput& in) {
  j.key("stray").begin_object();
  j.field("outliers_dropped", in.stray.outliers.size()).field("small_clusters_kept", in.small_clusters_kept);
  j.key("small_clusters").begin_array();
  for (const SampleCluster& c : in.stray.small_clusters) {
    j.begin_object();
    j.field("samples", c.samples).field("centre", c.centre).field("min", c.box.min).field("max", c.box.max);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

std::string cut_warning(const PreparedInput& in) {
  if (!in.cut || in.cut->status != CutStatus::Ok || !in.cut_automatic || in.boundary_fraction <= kHighBoundaryFraction)
    return "";
  std::ostringstream m;
  m << std::setprecision(3) << "--cut auto: the open boundary reaches " << 100 * in.boundary_fraction
    << " % of the part's height, and the cut is at z = " << in.cut->z
    << " mm: is it a hole low in a side rather than a missing bottom?";
  return m.str();
}

void write_cut_json(JsonWriter& j, const PreparedInput& in) {
  if (!in.cut) return;
  const PlanarCut& c = *in.cut;
  j.key("cut").begin_object();
  j.field("automatic", in.cut_automatic).field("applied", c.status == CutStatus::Ok);
  if (c.status == CutStatus::Ok) {
    j.field("z", c.z).field("dropped_samples", c.dropped).field("cap_samples", c.cap_samples);
    j.field("contours", c.contours)
        .field("cap_area_mm2", c.cap_area)
        .field("boundary_height_fraction", in.boundary_fraction);
  }
  j.end_object();
}

bool is_open(const PreparedInput& in) { return is_open(in.boundary); }

void require_closed(const PreparedInput& in) {
  if (!is_open(in)) return;
  std::ostringstream m;
  m << std::setprecision(4) << in.path << ": the scan is not closed";
  if (in.cut && in.cut->status == CutStatus::Ok) m << " above the cut at z = " << in.cut->z << " mm";
  m << ": " << in.boundary.samples.size() << " samples lie on an open boundary around "
    << format_point(in.boundary.centre) << " mm, z " << in.boundary.min.z() << " to " << in.boundary.max.z()
    << "; mlslice slices closed surfaces only: fill the hole or scan the missing side";
  // The way on for a scan with no bottom.
  if (!in.cut) {
    const AutoCut cut = auto_cut_height(in.cloud, in.boundary, HeightFunction{}, MlsKernel{in.h}.cutoff(), in.h);
    if (cut.status == AutoCutStatus::Ok)
      m << ", or cut it off with --cut auto (it lies in the part's lower half: the cut would be at z = " << cut.z
        << " mm)";
  }
  throw InputError(m.str());
}

}  // namespace mlslice
