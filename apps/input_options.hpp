#pragma once
// The input options shared by every command that reads points (info, and later analyze
// and slice): --format --scale --units --normals --normal-k --normal-fit --mls-h --index,
// and the preparation they drive: read, scale, validate, normals, spacing, h, index.
#include <boost/program_options.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/mls_surface.hpp"
#include "core/open_boundary.hpp"
#include "core/planar_cut.hpp"
#include "core/stray_samples.hpp"
#include "io/json_writer.hpp"
#include "io/point_cloud_normals.hpp"
#include "io/point_format.hpp"

namespace mlslice {

// Automatic h (unless --mls-h): kAutoHFactor x average spacing (mean distance to the 6
// nearest neighbours), raised to kNoisyHFactor x spacing when the samples' spread about
// the surface at that h (core/surface_fit.hpp: noise, and sharp edges the surface rounds)
// exceeds kFitThreshold x spacing. Measured in docs/mls-surface.md ("Choosing h"):
// 2 x spacing keeps the topology of every clean fixture and 1.5 x does not; with noise of
// 0.25-1 % of the model size, 3 x spacing keeps it on all of them and 2 x on few; on the
// corpus's clean CAD parts, whose sharp edges raise the spread, 3 x measured better than
// 2 x on five of the seven it raises, worse on one.
constexpr double kAutoHFactor = 2.0;
constexpr double kNoisyHFactor = 3.0;
constexpr double kFitThreshold = 0.1;


struct InputOptions {
  std::string format;  // empty: from the extension
  double scale = 1.0;
  std::string units = "mm";      // mm | inch | m
  // PrusaSlicer's --rotate-x, --rotate-y, --rotate (degrees, right-handed), applied in this
  // order (x, y, z) to points and normals after the units, before anything else.
  double rotate_x = 0.0, rotate_y = 0.0, rotate_z = 0.0;
  std::string normals = "auto";  // auto | file | estimate
  int normal_k = 18;
  std::string normal_fit = "jet";  // jet | pca
  double mls_h = 0.0;              // 0: automatic
  std::string index = "grid";      // grid | kdtree
  // --cut: "" (none), "auto", or a height in mm above the part's lowest point (PrusaSlicer's
  // meaning, which lays the part on the bed first): keep what lies above it, closed by a cap
  // (core/planar_cut.hpp).
  std::string cut;
  // --keep-small-parts: small clusters of samples (core/stray_samples.hpp) are sliced as
  // parts instead of dropped. Outliers are dropped either way.
  bool keep_small_parts = false;
  // --threads: the one thread count of a run. Every parallel stage takes it from here:
  // the input stages (normals, spacing, noise, open-boundary test), the Morse analysis,
  // slicing, toolpaths and hatching. 0: all cores.
  unsigned threads = 0;
};

boost::program_options::options_description input_options_description(InputOptions& options);

// A part's largest side below 1 mm or above 2 m, in mm after --units and --scale, is
// almost always a unit mistake (a file in metres read as mm, or the other way round).
constexpr double kMinPartSize = 1.0, kMaxPartSize = 2000.0;

using StageTimes = std::vector<std::pair<std::string, double>>;

struct PreparedInput {
  std::string path;
  PointFormat format = PointFormat::Ply;
  PointCloud cloud;
  bool normals_in_file = false;
  bool normals_estimated = false;
  NormalEstimate normal_report;
  double unit_factor = 1.0;  // input units to mm, scale included
  // A part under kMinPartSize or over kMaxPartSize a side (almost always a unit mistake):
  // the warning, or "".
  std::string size_warning;
  double average_spacing = 0.0;
  double h = 0.0;
  bool h_automatic = true;
  double noise_sigma = 0.0;  // the samples' noise, core/noise_estimate.hpp (automatic h only)
  double fit_spread = 0.0;   // the samples' spread about the surface at 2 x spacing (automatic h only)
  std::string index_kind = "grid";
  std::unique_ptr<SpatialIndex> index;
  std::unique_ptr<MlsSurface> surface;
  // Outliers and small clusters found (core/stray_samples.hpp); the outliers, and the
  // clusters unless `small_clusters_kept`, are no longer in `cloud`.
  StraySamples stray;
  bool small_clusters_kept = false;
  OpenBoundary boundary;  // samples on an open boundary of the scan (after the cut, if any)
  // --cut: what was cut (status Ok), or nothing (--cut auto on a closed scan: status
  // NoCrossSection, z unset). `cut_automatic`: the height came from --cut auto.
  std::optional<PlanarCut> cut;
  bool cut_automatic = false;
  double boundary_fraction = 0.0;  // --cut auto: how high the open boundary reaches, of the part's height
  StageTimes timing;
};

// Throws InputError (bad file or option value) with a message naming the file.
PreparedInput prepare_input(const std::string& path, const InputOptions& options);

// --cut's outcome in one line for stderr ("" without --cut): where it cut, what it dropped
// and added, or that --cut auto found the scan closed.
std::string describe_cut(const PreparedInput& in);

// The outliers dropped and the small clusters dropped or kept, one warning each ("" for
// none), without the file's name.
std::vector<std::string> stray_warnings(const PreparedInput& in);

// The report's "stray" object.
void write_stray_json(JsonWriter& j, const PreparedInput& in);

// --cut auto on an open boundary reaching above kHighBoundaryFraction of the part's height
// (the lower half is accepted): a warning, the boundary may be a hole low in a side rather
// than a missing bottom; or "". The corpus's open scans reach 10 % (flat) to 19 % (tilted).
constexpr double kHighBoundaryFraction = 0.2;
std::string cut_warning(const PreparedInput& in);

// The report's "cut" object (nothing without --cut).
void write_cut_json(JsonWriter& j, const PreparedInput& in);

// Whether the scan has an open boundary (kOpenBoundaryMinSamples or more samples on it).
bool is_open(const PreparedInput& in);

// Throws InputError naming the file and where its open boundary lies if the scan is open:
// the topology guarantee, and the slicing, need a closed surface. When --cut auto would
// close it (the boundary lies in the part's lower half), the message says so.
void require_closed(const PreparedInput& in);

}  // namespace mlslice
