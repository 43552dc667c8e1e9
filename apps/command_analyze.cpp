// mlslice analyze INPUT --json OUT.json [--ply ARCS.ply] [--direction x,y,z]: the Morse
// analysis of the height function on the MLS surface.
#include <iostream>
#include <sstream>

#include "apps/analysis_options.hpp"
#include "apps/command_line.hpp"
#include "apps/input_options.hpp"
#include "apps/timer.hpp"
#include "core/input_error.hpp"
#include "core/morse_analysis.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/write_graph_ply.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

Eigen::Vector3d parse_direction(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d d;
  char c1 = 0, c2 = 0;
  if (!(in >> d.x() >> c1 >> d.y() >> c2 >> d.z()) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof() ||
      !d.allFinite() || !(d.norm() > 0))
    throw InputError("--direction: '" + text + "', expected three numbers x,y,z not all zero");
  return d.normalized();
}

void write_polyline(JsonWriter& j, const std::vector<Eigen::Vector3d>& poly) {
  j.begin_array();
  for (const auto& p : poly) j.value(p);
  j.end_array();
}

void write_json(const std::string& path, const PreparedInput& in, const MorseAnalysis& a, double persistence,
                const StageTimes& timing) {
  AtomicFile file(path);
  JsonWriter j(file.stream());
  const auto& ents = a.entities.entities;
  j.begin_object();
  j.field("file", in.path);
  j.field("points", in.cloud.size());
  j.field("h", in.h);
  write_stray_json(j, in);
  write_cut_json(j, in);
  j.field("average_spacing", in.average_spacing);
  j.field("persistence", persistence);
  j.field("components", a.components);
  j.field("sample_parts", a.sample_parts);
  j.field("critical_points_computed", a.critical_points_computed);
  j.key("critical_points").begin_array();
  for (const CriticalPoint& e : ents) {
    j.begin_object();
    j.field("id", e.id);
    j.field("type", to_string(e.type));
    j.field("position", e.position);
    j.field("z", e.height);
    j.field("lambda", e.lambda);
    j.field("degenerate", e.degenerate);
    j.field("delta_contours", e.delta_contours);
    j.field("euler", e.euler);
    j.field("contours_below", e.contours_below);
    j.field("contours_above", e.contours_above);
    j.key("eigenvalues").begin_array().value(e.eigenvalues[0]).value(e.eigenvalues[1]).end_array();
    if (e.degenerate) j.field("members", e.members.size());
    j.key("boundary").begin_array();
    for (const auto& b : e.boundary) write_polyline(j, b);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("cancelled_pairs").begin_array();
  for (const CancelledCluster& c : a.entities.cancelled) {
    j.begin_object();
    j.field("position", c.position);
    j.field("z", c.height);
    j.key("members").begin_array();
    for (CriticalType t : c.members) j.value(to_string(t));
    j.end_array();
    j.field("reason", c.reason);
    j.end_object();
  }
  j.end_array();
  j.key("reeb_graph").begin_object();
  j.key("nodes").begin_array();
  for (const CriticalPoint& e : ents) j.value(e.id);
  j.end_array();
  j.key("arcs").begin_array();
  for (const GraphArc& arc : a.reeb.arcs) {
    j.begin_object();
    j.field("from", arc.upper);
    j.field("to", arc.lower);
    j.key("polyline");
    write_polyline(j, arc.polyline);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.field("euler_characteristic", a.euler_characteristic);
  j.field("genus", a.genus);
  j.field("noise_sigma", a.noise_sigma);
  j.field("samples_within_h", a.samples_within_h);
  j.field("noise_wander_h", a.noise_wander);
  if (a.combinatorial) {
    const CombinatorialAnalysis& c = *a.combinatorial;
    j.key("combinatorial").begin_object();
    j.field("used", a.zeta_source == ZetaSource::CombinatorialSurface);
    j.field("cell_mm", c.surface.cell);
    j.field("cubes", c.surface.cubes);
    j.field("vertices", c.surface.vertices.size());
    j.field("triangles", c.surface.triangles.size());
    j.field("boundary_edges", c.topology.boundary_edges);
    j.field("nonmanifold_edges", c.topology.nonmanifold_edges);
    j.field("far_area_mm2", c.topology.far_area);
    j.field("pocket_area_mm2", a.pocket_area);
    if (c.topology.boundary_edges > 0) {
      j.key("boundary_at").begin_array();
      for (int q = 0; q < 3; ++q) j.value(c.topology.boundary_at(q));
      j.end_array();
    }
    j.key("component_boxes").begin_array();
    for (const SurfaceComponent& k : c.topology.components) {
      j.begin_array();
      for (int q = 0; q < 3; ++q) j.value(k.min(q));
      for (int q = 0; q < 3; ++q) j.value(k.max(q));
      j.end_array();
    }
    j.end_array();
    j.key("component_genus").begin_array();
    for (const SurfaceComponent& k : c.topology.components) j.value(k.genus);
    j.end_array();
    j.key("component_negligible").begin_array();
    for (const SurfaceComponent& k : c.topology.components) j.value(k.negligible);
    j.end_array();
    j.field("components", c.topology.counted);
    j.field("euler_characteristic", c.topology.euler);
    j.field("genus", c.topology.genus);
    j.key("component_areas_mm2").begin_array();
    for (const SurfaceComponent& k : c.topology.components) j.value(k.area);
    j.end_array();
    j.key("flat_face_heights").begin_array();
    for (const double z : c.flat_heights) j.value(z);
    j.end_array();
    j.key("face_heights").begin_array();
    for (const double z : c.face_heights) j.value(z);
    j.end_array();
    j.end_object();
  }
  j.key("candidates").begin_object();
  j.field("samples", a.candidates.samples);
  j.field("prefiltered", a.candidates.prefiltered);
  j.field("candidates", a.candidates.candidates);
  j.field("refined", a.candidates.refined);
  j.field("converged", a.candidates.converged);
  j.field("not_converged", a.candidates.not_converged.size());
  j.field("unique_points", a.entities.unique_points);
  j.end_object();
  j.field("integral_lines", a.morse_smale.lines_traced);
  j.field("checks_failed", a.failures);
  j.field("warnings", a.warnings);
  j.field("timing_s", timing);
  j.end_object();
  file.commit();
}

void write_ply(const std::string& path, const MorseAnalysis& a) {
  std::vector<GraphPlyVertex> v;
  std::vector<std::pair<int, int>> edges;
  for (const CriticalPoint& e : a.entities.entities) {
    GraphPlyVertex p{e.position, 255, 255, 255};
    if (e.type == CriticalType::Max) p = {e.position, 255, 0, 255};
    if (e.type == CriticalType::TopSaddle) p = {e.position, 0, 200, 0};
    if (e.type == CriticalType::BottomSaddle) p = {e.position, 230, 230, 0};
    v.push_back(p);
  }
  for (const GraphArc& arc : a.reeb.arcs) {
    int prev = arc.upper;
    for (std::size_t i = 1; i + 1 < arc.polyline.size(); ++i) {
      v.push_back({arc.polyline[i], 128, 128, 128});
      edges.emplace_back(prev, static_cast<int>(v.size()) - 1);
      prev = static_cast<int>(v.size()) - 1;
    }
    edges.emplace_back(prev, arc.lower);
  }
  write_graph_ply(path, v, edges);
}

}  // namespace

int run_analyze(const Args& args) {
  InputOptions input;
  AnalysisOptions analysis;
  std::string file, json, ply, direction = "0,0,1";
  double persistence = 0;
  po::options_description options("Options");
  options.add_options()("input", po::value(&file)->required(), "point cloud (.ply .xyz .pwn .off)")(
      "json", po::value(&json)->required(), "write the analysis as JSON to this file")(
      "ply", po::value(&ply), "write critical points and Reeb arcs as a PLY of edges")(
      "direction", po::value(&direction)->default_value("0,0,1"), "height direction x,y,z")(
      "persistence", po::value(&persistence),
      "critical points closer in height than this (mm) and within 3 h of each other form one entity "
      "(default 0.5 h)");
  options.add(analysis_options_description(analysis));
  options.add(input_options_description(input));
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  if (!parse_command(args, "mlslice analyze INPUT --json OUT.json [--ply ARCS.ply] [--direction x,y,z]",
                     "Finds the critical points of the height function on the MLS surface (Lagrange system,\n"
                     "bordered Hessian), its degenerate regions, the Morse-Smale complex and the enhanced\n"
                     "Reeb graph, and checks them (Euler identity, node degrees, contour counts). Where\n"
                     "they fail (flat faces, creases, facets, knife edges), genus, components and the\n"
                     "contour counts come from a combinatorial surface of the sampled part (each grid\n"
                     "corner's side from the samples' winding number), exact by construction.\n"
                     "Exit status 3 if a check fails.",
                     options, positional, vm))
    return 0;
  if (vm.count("persistence") && !(persistence > 0))
    throw InputError("--persistence: expected a positive height in mm");
  const TopologyRoute route = topology_route(analysis);
  Timer total;
  PreparedInput in = prepare_input(file, input);
  if (!in.size_warning.empty()) std::cerr << "warning: " << file << ": " << in.size_warning << "\n";
  for (const std::string& w : stray_warnings(in)) std::cerr << "warning: " << file << ": " << w << "\n";
  if (!describe_cut(in).empty()) std::cerr << describe_cut(in) << "\n";
  if (!cut_warning(in).empty()) std::cerr << "warning: " << file << ": " << cut_warning(in) << "\n";
  require_closed(in);
  MorseOptions mo;
  mo.f.d = parse_direction(direction);
  mo.entities.persistence = persistence;
  mo.route = route;
  mo.threads = input.threads;
  const MorseAnalysis a = analyse_morse(*in.surface, mo);
  StageTimes timing = in.timing;
  timing.insert(timing.end(), a.timing.begin(), a.timing.end());
  timing.emplace_back("total", total.seconds());
  write_json(json, in, a, persistence > 0 ? persistence : 0.5 * in.h, timing);
  if (!ply.empty()) write_ply(ply, a);
  int counts[4] = {0, 0, 0, 0};
  for (const CriticalPoint& e : a.entities.entities) ++counts[static_cast<int>(e.type)];
  std::cout << file << ": " << a.entities.entities.size() << " critical entities (" << counts[0] << " max, "
            << counts[1] << " top saddle, " << counts[2] << " bottom saddle, " << counts[3]
            << " min), χ = " << a.euler_characteristic << ", genus " << a.genus << ", " << a.reeb.arcs.size()
            << " Reeb arcs, " << a.entities.cancelled.size() << " cancelled";
  if (a.zeta_source == ZetaSource::CombinatorialSurface)
    std::cout << "; topology from the combinatorial surface (" << a.components << " component(s))";
  if (!a.critical_points_computed) std::cout << "; critical points not computed (--topology surface)";
  std::cout << "\n";
  for (const auto& w : a.warnings) std::cerr << "warning: " << w << "\n";
  if (!a.failures.empty()) {
    for (const auto& f : a.failures) std::cerr << "check failed: " << f << "\n";
    std::cerr << "error: " << file << ": the topology checks failed (" << a.failures.size() << "), see " << json
              << "\n";
    return 3;
  }
  return 0;
}

}  // namespace mlslice
