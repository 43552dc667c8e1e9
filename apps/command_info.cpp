// mlslice info FILE [--json]: validates a cloud as a slice would and reports it, with a
// projection of up to --probe samples onto the MLS surface.
#include <algorithm>
#include <array>
#include <iomanip>
#include <iostream>

#include "apps/command_line.hpp"
#include "apps/input_options.hpp"
#include "apps/timer.hpp"
#include "core/mls_projection.hpp"
#include "io/json_writer.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

struct ProbeReport {
  std::size_t samples = 0;
  std::array<std::size_t, 5> by_status{};  // indexed by ProjectionStatus
  double mean_iterations = 0, mean_move = 0, max_move = 0, max_residual = 0;
};

ProbeReport probe_projection(const PreparedInput& in, std::size_t probes) {
  ProbeReport r;
  const std::size_t n = in.cloud.size();
  const std::size_t count = std::min(probes, n);
  if (count == 0) return r;
  const double stride = static_cast<double>(n) / static_cast<double>(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& start = in.cloud.points[static_cast<std::size_t>(k * stride)];
    const Projection p = project_to_surface(*in.surface, start);
    ++r.by_status[static_cast<std::size_t>(p.status)];
    if (p.status != ProjectionStatus::Converged) continue;
    const double move = (p.point - start).norm() / in.h;
    r.mean_iterations += p.iterations;
    r.mean_move += move;
    r.max_move = std::max(r.max_move, move);
    r.max_residual = std::max(r.max_residual, p.residual);
  }
  r.samples = count;
  const std::size_t ok = r.by_status[0];
  if (ok > 0) {
    r.mean_iterations /= static_cast<double>(ok);
    r.mean_move /= static_cast<double>(ok);
  }
  return r;
}

const ProjectionStatus kStatuses[] = {ProjectionStatus::Converged, ProjectionStatus::NoNeighbours,
                                      ProjectionStatus::NotConverged, ProjectionStatus::FalseSheet};

const char* status_key(ProjectionStatus s) {
  switch (s) {
    case ProjectionStatus::Converged:
      return "converged";
    case ProjectionStatus::NoNeighbours:
      return "no_neighbours";
    case ProjectionStatus::NotConverged:
      return "not_converged";
    case ProjectionStatus::FalseSheet:
      return "false_sheet";
  }
  return "unknown";
}

void print_json(const PreparedInput& in, const ProbeReport& probe, double total) {
  JsonWriter j(std::cout);
  const BoundingBox box = bounding_box(in.cloud.points);
  j.begin_object();
  j.field("file", in.path);
  j.field("format", format_name(in.format));
  j.field("points", in.cloud.size());
  j.key("bbox").begin_object().field("min", box.min).field("max", box.max).field("size", box.extent()).end_object();
  j.field("normals", in.normals_estimated ? "estimated" : "file");
  if (in.normals_estimated) {
    j.key("normal_estimation").begin_object();
    j.field("components", in.normal_report.components);
    j.field("flipped", in.normal_report.flipped);
    j.field("unoriented", in.normal_report.unoriented);
    j.end_object();
  }
  j.field("unit_factor", in.unit_factor);
  j.field("average_spacing", in.average_spacing);
  j.field("h", in.h);
  j.field("h_automatic", in.h_automatic);
  if (in.h_automatic) j.field("noise_sigma", in.noise_sigma).field("fit_spread", in.fit_spread);
  j.field("cutoff", in.surface->kernel().cutoff());
  write_stray_json(j, in);
  write_cut_json(j, in);
  j.key("boundary").begin_object();
  j.field("closed", !is_open(in)).field("open_boundary_samples", in.boundary.samples.size());
  if (!in.boundary.samples.empty())
    j.field("centre", in.boundary.centre).field("min", in.boundary.min).field("max", in.boundary.max);
  j.end_object();
  j.key("projection").begin_object();
  j.field("samples", probe.samples);
  for (ProjectionStatus s : kStatuses) j.field(status_key(s), probe.by_status[static_cast<std::size_t>(s)]);
  j.field("mean_iterations", probe.mean_iterations);
  j.field("mean_move_h", probe.mean_move);
  j.field("max_move_h", probe.max_move);
  j.field("max_residual", probe.max_residual);
  j.end_object();
  StageTimes timing = in.timing;
  timing.emplace_back("total", total);
  j.field("timing_s", timing);
  j.end_object();
}

void print_text(const PreparedInput& in, const ProbeReport& probe, double total) {
  const BoundingBox box = bounding_box(in.cloud.points);
  auto v3 = [](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s << std::setprecision(6) << v.x() << ", " << v.y() << ", " << v.z();
    return s.str();
  };
  std::ostream& o = std::cout;
  o << std::setprecision(6);
  o << "file        " << in.path << " (" << format_name(in.format) << ", " << in.cloud.size() << " points)\n";
  o << "bbox        [" << v3(box.min) << "] .. [" << v3(box.max) << "] mm, size " << v3(box.extent()) << "\n";
  if (in.normals_estimated)
    o << "normals     estimated (" << in.normal_report.components << " part(s) oriented, " << in.normal_report.flipped
      << " flipped outward, " << in.normal_report.unoriented << " unoriented)\n";
  else
    o << "normals     from the file\n";
  o << "spacing     " << in.average_spacing << " mm (mean distance to the 6 nearest neighbours)\n";
  o << "h           " << in.h << " mm ("
    << (!in.h_automatic                                     ? "--mls-h"
        : in.h > kAutoHFactor * in.average_spacing * 1.0001 ? "3 x spacing: the surface at 2 x fits the samples loosely"
                                                            : "2 x spacing")
    << "), cutoff " << in.surface->kernel().cutoff() << " mm\n";
  if (in.h_automatic)
    o << "noise       " << in.noise_sigma << " mm estimated (the samples about their same-side neighbours' planes)\n"
      << "fit         " << in.fit_spread << " mm (spread of the samples about the surface at 2 x spacing; over "
      << kFitThreshold * in.average_spacing << " mm raises h)\n";
  if (is_open(in))
    o << "boundary    open: " << in.boundary.samples.size() << " samples on an open boundary around ["
      << v3(in.boundary.centre) << "], box [" << v3(in.boundary.min) << "] .. [" << v3(in.boundary.max)
      << "]; analyze and slice refuse it\n";
  else
    o << "boundary    closed (" << in.boundary.samples.size() << " samples on an open boundary, fewer than "
      << kOpenBoundaryMinSamples << ")\n";
  o << "projection  " << probe.samples << " samples: " << probe.by_status[0] << " converged";
  for (std::size_t s = 1; s < probe.by_status.size(); ++s)
    if (probe.by_status[s] > 0) o << ", " << probe.by_status[s] << " " << to_string(kStatuses[s]);
  o << "; " << std::setprecision(3) << probe.mean_iterations << " iterations on average, move mean " << probe.mean_move
    << " h, max " << probe.max_move << " h\n";
  o << "timing      ";
  for (const auto& [stage, s] : in.timing) o << stage << " " << std::setprecision(3) << s << " s, ";
  o << "total " << total << " s\n";
}

}  // namespace

int run_info(const Args& args) {
  InputOptions input;
  std::string file;
  bool json = false;
  std::size_t probes = 2000;
  po::options_description options("Options");
  options.add_options()("input", po::value(&file)->required(), "point cloud (.ply .xyz .pwn .off)")(
      "json", po::bool_switch(&json), "print one JSON object on stdout")(
      "probe", po::value(&probes)->default_value(2000), "samples projected onto the surface for the report");
  options.add(input_options_description(input));
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  if (!parse_command(args, "mlslice info FILE [--json] [input options]",
                     "Reads and validates a point cloud as a slice would, estimates normals if needed,\n"
                     "and reports points, bounding box, normals, average spacing, h, a projection test\n"
                     "and the time of each stage.",
                     options, positional, vm))
    return 0;
  Timer total;
  PreparedInput in = prepare_input(file, input);
  if (!in.size_warning.empty()) std::cerr << "warning: " << file << ": " << in.size_warning << "\n";
  for (const std::string& w : stray_warnings(in)) std::cerr << "warning: " << file << ": " << w << "\n";
  if (!describe_cut(in).empty()) std::cerr << describe_cut(in) << "\n";
  if (!cut_warning(in).empty()) std::cerr << "warning: " << file << ": " << cut_warning(in) << "\n";
  Timer t;
  const ProbeReport probe = probe_projection(in, probes);
  in.timing.emplace_back("projection", t.lap());
  if (json)
    print_json(in, probe, total.seconds());
  else
    print_text(in, probe, total.seconds());
  return 0;
}

}  // namespace mlslice
