#include "core/morse_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/noise_estimate.hpp"
#include "core/sample_parts.hpp"
#include "core/zero_set_orientation.hpp"

namespace mlslice {

namespace {
class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - t_).count();
    t_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point t_ = std::chrono::steady_clock::now();
};

// The paper's checks on its critical points and Reeb graph (Euler identity, cycle rank,
// Table 2's degrees, ζ against the arcs, both extrema); failures go to a.failures.
void check_critical_points(MorseAnalysis& a) {
  const auto& ents = a.entities.entities;
  for (const CriticalPoint& e : ents) a.euler_characteristic += e.euler;
  a.components = static_cast<int>(a.reeb.components);
  const int twice_genus = 2 * a.components - a.euler_characteristic;
  a.genus = twice_genus / 2;
  auto fail = [&](const std::string& s) { a.failures.push_back(s); };
  if (twice_genus % 2 != 0 || twice_genus < 0) {
    std::ostringstream s;
    s << "Euler identity: χ = " << a.euler_characteristic << " with " << a.components
      << " component(s) gives no genus (2C - χ must be even and >= 0)";
    fail(s.str());
  }
  const long cycle_rank =
      static_cast<long>(a.reeb.arcs.size()) - static_cast<long>(ents.size()) + static_cast<long>(a.components);
  if (cycle_rank != a.genus) {
    std::ostringstream s;
    s << "the Reeb graph has " << cycle_rank << " independent loop(s), the critical points give genus " << a.genus;
    fail(s.str());
  }
  for (const auto& s : a.reeb.failures) fail("Reeb graph: " + s);
  // A line that reaches no entity is a failure when the graph misses an arc because of it;
  // when the graph still has every arc Table 2 asks for (degenerate entities send lines
  // from both ends, so one line can be spare), it is reported as a warning.
  for (const auto& s : a.morse_smale.failures) {
    if (a.reeb.failures.empty())
      a.warnings.push_back("Morse-Smale complex: " + s + " (the graph is complete without it)");
    else
      fail("Morse-Smale complex: " + s);
  }
  // ζ(z) from the entities against the arcs crossing z, between consecutive heights.
  for (std::size_t i = 0; i + 1 < ents.size(); ++i) {
    if (ents[i + 1].height - ents[i].height < 1e-9) continue;
    const double z = 0.5 * (ents[i].height + ents[i + 1].height);
    const int zeta = contour_count(ents, z), crossing = arcs_crossing(a.reeb, ents, z);
    if (zeta != crossing || zeta < 0) {
      std::ostringstream s;
      s << "ζ(" << z << ") = " << zeta << " but " << crossing << " Reeb arc(s) cross that height";
      fail(s.str());
    }
  }
  if (!ents.empty() && contour_count(ents, ents.back().height + 1.0) != 0) fail("ζ above the highest entity is not 0");
  // Every closed surface has a highest and a lowest point.
  bool has_max = false, has_min = false;
  for (const CriticalPoint& e : ents) {
    has_max |= e.type == CriticalType::Max;
    has_min |= e.type == CriticalType::Min;
  }
  if (!has_max || !has_min)
    fail(std::string("no ") + (!has_max ? "maximum" : "minimum") +
         " was found: a closed surface has both (its critical points were lost or cancelled)");
}

// The combinatorial surface's own checks, independent of the critical points: every
// component a closed surface (χ even, at most 2), and no more than kMaxFarArea h² of it
// away from the samples.
std::vector<std::string> combinatorial_failures(const CombinatorialAnalysis& c) {
  const SurfaceTopology& t = c.topology;
  std::vector<std::string> own;
  for (const SurfaceComponent& k : t.components)
    if (!k.negligible && (k.euler > 2 || k.euler % 2 != 0)) {
      std::ostringstream s;
      s << "a component of the combinatorial surface has χ = " << k.euler << " (a closed surface has an even χ <= 2)";
      own.push_back(s.str());
    }
  // Surface where no data is: the combinatorial surface built its topology from signs
  // the samples do not support (past a blade's edge the two sides' planes call the gap
  // between them inside, up to the samples' box).
  const double far_limit = kMaxFarArea * c.surface.h * c.surface.h;
  if (t.far_area > far_limit) {
    std::ostringstream s;
    s << "the combinatorial surface has " << t.far_area << " mm² farther than " << kFarRadius
      << " h from every sample (more than " << far_limit << " mm²), around (" << t.far_at.x() << ", " << t.far_at.y()
      << ", " << t.far_at.z() << ")";
    own.push_back(s.str());
  }
  return own;
}

double max_pocket_area(const CombinatorialAnalysis& c) { return kMaxPocketArea * c.surface.h * c.surface.h; }

std::string pocket_failure(const MorseAnalysis& a, double limit) {
  std::ostringstream s;
  s << "the combinatorial surface has " << a.pocket_area << " mm² that is no part of the MLS surface (pockets "
    << "of g inside walls thinner than the kernel, more than " << limit << " mm²), around (" << a.pocket_at.x() << ", "
    << a.pocket_at.y() << ", " << a.pocket_at.z() << ")"
    << (a.combinatorial && a.combinatorial->surface.side == CornerSide::WindingNumber
            ? ": the MLS surface lost walls or fins there, and where they are thinner than the grid's cell the "
              "surface's genus counts the holes the grid leaves in them"
            : ": its genus counts their handles");
  return s.str();
}

std::string disagreement(const MorseAnalysis& a, const SurfaceTopology& t) {
  std::ostringstream s;
  s << "the critical points give genus " << a.genus << " and " << a.components
    << " component(s), the combinatorial surface genus " << t.genus << " and " << t.counted;
  return s.str();
}

// The critical points' checks can all hold with a wrong count of minima and maxima; then
// their component count parts from the samples' own (an independent count) while the
// combinatorial surface's matches it, and the critical points are the wrong ones (seen
// once: 3 components for 1 on the corpus stairs, in the sheet-weight trial of
// docs/mls-surface.md).
void check_points_against_parts(MorseAnalysis& a, const SurfaceTopology& t) {
  const bool points_miscount =
      static_cast<std::size_t>(a.components) != a.sample_parts && t.counted == a.sample_parts && t.genus >= 0;
  if (!a.failures.empty() || !points_miscount) return;
  std::ostringstream s;
  s << "the critical points give " << a.components << " component(s), the samples form " << a.sample_parts
    << " part(s)";
  a.failures.push_back(s.str());
}

// The combinatorial surface's topology is the analysis's; the critical points' failures
// become warnings.
void take_surface_topology(MorseAnalysis& a, const SurfaceTopology& t) {
  for (const std::string& f : a.failures) a.warnings.push_back("critical points: " + f);
  a.failures.clear();
  a.zeta_source = ZetaSource::CombinatorialSurface;
  a.euler_characteristic = t.euler;
  a.components = static_cast<int>(t.counted);
  a.genus = t.genus;
}

// settle_topology against a closed combinatorial surface.
void settle_against_surface(MorseAnalysis& a, const CombinatorialAnalysis& c) {
  const SurfaceTopology& t = c.topology;
  std::vector<std::string> own = combinatorial_failures(c);
  const double pocket_limit = max_pocket_area(c);
  const bool pockets = a.pocket_area > pocket_limit;
  check_points_against_parts(a, t);
  const bool points_hold = a.failures.empty();
  const bool disagree = t.genus != a.genus || static_cast<int>(t.counted) != a.components;
  if (points_hold && disagree && (!own.empty() || pockets)) {
    // A referee that fails its own checks referees nothing: critical points that pass
    // every check and disagree with such a surface stay the analysis's, the surface's
    // failures and the disagreement warnings. Measured on Debian's LetterBlock (100k
    // points): at the acute wedges between the strokes of its "M" pocket the surface has
    // 161 mm² far from every sample and 106 mm² of pockets, hence genus 4, while the
    // critical points' genus 0 and their ζ(z) are right on all 100 layers. Where the two
    // agree, the surface's failures stand: both can count the same false handles.
    if (pockets) own.push_back(pocket_failure(a, pocket_limit));
    own.push_back(disagreement(a, t));
    for (const std::string& f : own) a.warnings.push_back("no referee: " + f);
    return;
  }
  const bool surface_parts = t.counted == a.sample_parts;
  if (points_hold && disagree && surface_parts && c.surface.side == CornerSide::WindingNumber) {
    // A winding-number surface that holds its own checks, with as many components as the
    // samples form parts, wins (docs/morse-analysis.md, "Which one the analysis uses").
    a.failures.push_back(disagreement(a, t));  // becomes a "critical points:" warning
    take_surface_topology(a, t);
  } else if (points_hold && disagree) {
    own.push_back(disagreement(a, t));
  } else if (!points_hold && own.empty()) {
    take_surface_topology(a, t);
  }
  // After the choice of ζ's source: pockets make the genus wrong, not the layers' loops,
  // which are tested one by one (core/slicer.cpp, level_loops).
  if (pockets) own.push_back(pocket_failure(a, pocket_limit));
  a.failures.insert(a.failures.end(), own.begin(), own.end());
}

std::string unclosed_surface_failure(const CombinatorialAnalysis& c) {
  std::ostringstream s;
  if (c.surface.status == CombinatorialStatus::TooLarge)
    s << "the combinatorial surface needs more grid cells than allowed (cell " << c.surface.cell << " mm)";
  else
    s << "the combinatorial surface is not closed (" << c.topology.boundary_edges << " boundary edges)";
  return s.str();
}

// Independent of both topologies: the samples' own parts (docs/morse-analysis.md).
void check_sample_parts(MorseAnalysis& a) {
  if (static_cast<std::size_t>(a.components) == a.sample_parts) return;
  std::ostringstream s;
  s << (a.zeta_source == ZetaSource::CombinatorialSurface ? "the combinatorial surface" : "the Reeb graph") << " has "
    << a.components << " component(s) but the samples form " << a.sample_parts
    << " separate part(s) (neighbours within " << kSamplePartsRadius << " h)";
  a.failures.push_back(s.str());
}

}  // namespace

// Genus, components, the source of ζ and the final verdict. When the critical points pass
// every check they stay the analysis's, and the combinatorial surface, where its own
// checks hold, must agree with them (a winding-number surface that disagrees and has the
// samples' parts wins instead: settle_against_surface). When they fail and the combinatorial surface is
// closed, its topology is the analysis's (exact by construction: docs/morse-analysis.md)
// and the critical-point failures become warnings: on flat faces, creases and facets the
// smooth system has no isolated solutions and they fail on parts whose topology is right
// (measured: every corpus part with flat faces). Without a closed combinatorial surface
// the paper's verdict stands.
void settle_topology(MorseAnalysis& a) {
  const CombinatorialAnalysis* c = a.combinatorial.get();
  if (c && c->surface.status == CombinatorialStatus::Ok && c->topology.boundary_edges == 0)
    settle_against_surface(a, *c);
  else if (c)
    a.failures.push_back(unclosed_surface_failure(*c));
  check_sample_parts(a);
}

namespace {

// The MLS surface keeps a part's topology only where it averages the noise away: g at a
// point weighs the samples within about h, so its zero set wanders by about σ / √k for k
// samples within h. Where that is a sizeable fraction of h, g's zero set grows handles
// and pockets through the noise, and both the critical points and the combinatorial
// surface faithfully count them.
void check_noise(const MlsSurface& surface, MorseAnalysis& a, unsigned threads) {
  a.noise_sigma = estimate_noise(surface, kNoiseProbes, threads).sigma;
  const PointCloud& cloud = surface.cloud();
  const std::size_t probes = std::min<std::size_t>(kNoiseDensityProbes, cloud.size());
  std::vector<std::uint32_t> near;
  double within = 0.0;
  for (std::size_t i = 0; i < probes; ++i) {
    surface.index().radius_search(cloud.points[i * cloud.size() / probes], surface.h(), near);
    within += static_cast<double>(near.size());
  }
  a.samples_within_h = probes > 0 ? within / static_cast<double>(probes) : 0.0;
  a.noise_wander = a.samples_within_h > 0 ? a.noise_sigma / (surface.h() * std::sqrt(a.samples_within_h)) : 0.0;
  if (!(a.noise_wander > kMaxNoiseWander)) return;
  std::ostringstream s;
  s << "the samples' noise (σ = " << a.noise_sigma << " mm, " << a.samples_within_h
    << " samples within h) moves the MLS surface by " << a.noise_wander << " h, above " << kMaxNoiseWander
    << " h: it has spurious handles and pockets at this h (raise --mls-h)";
  a.failures.push_back(s.str());
}

// Whether the combinatorial surface alone settles the topology: closed, its own checks
// hold and its pocket area is within kMaxPocketArea h².
bool combinatorial_settles(const MorseAnalysis& a) {
  const CombinatorialAnalysis& c = *a.combinatorial;
  if (c.surface.status != CombinatorialStatus::Ok || c.topology.boundary_edges != 0) return false;
  if (c.topology.counted == 0) return false;  // nothing counts: no topology, no height range
  if (!combinatorial_failures(c).empty()) return false;
  return a.pocket_area <= max_pocket_area(c);
}

// TopologyRoute::CombinatorialFirst when the combinatorial surface settles the topology:
// it is ζ's source, and only the checks independent of the critical points are made (the
// samples' parts, the noise).
void settle_without_critical_points(const MlsSurface& surface, MorseAnalysis& a, unsigned threads) {
  Stopwatch clock;
  const SurfaceTopology& t = a.combinatorial->topology;
  a.critical_points_computed = false;
  a.zeta_source = ZetaSource::CombinatorialSurface;
  a.euler_characteristic = t.euler;
  a.components = static_cast<int>(t.counted);
  a.genus = t.genus;
  a.sample_parts = count_sample_parts(surface, kSamplePartsRadius * surface.h());
  a.timing.emplace_back("sample_parts", clock.lap());
  settle_topology(a);
  check_noise(surface, a, threads);
  a.timing.emplace_back("noise_check", clock.lap());
}

}  // namespace

MorseAnalysis analyse_morse(const MlsSurface& surface, const MorseOptions& o) {
  MorseAnalysis a;
  a.f = o.f;
  Stopwatch clock;
  CombinatorialOptions cmb = o.combinatorial;
  cmb.threads = o.threads;
  a.combinatorial = analyse_combinatorial(surface, o.f, cmb);
  a.timing.emplace_back("combinatorial", clock.lap());
  if (a.combinatorial) {
    const PocketArea pockets = pocket_area(surface, *a.combinatorial, o.threads);
    a.pocket_area = pockets.area;
    a.pocket_at = pockets.at;
    a.timing.emplace_back("pockets", clock.lap());
  }
  if (o.route == TopologyRoute::CombinatorialFirst && a.combinatorial && combinatorial_settles(a)) {
    settle_without_critical_points(surface, a, o.threads);
    return a;
  }
  CandidateOptions co = o.candidates;
  co.threads = o.threads;
  const std::vector<RefinedPoint> refined = find_critical_candidates(surface, o.f, co, a.candidates);
  clock.lap();
  a.timing.emplace_back("candidates", a.candidates.seconds_candidates);
  a.timing.emplace_back("refine", a.candidates.seconds_refine);
  EntityOptions eo = o.entities;
  eo.threads = o.threads;
  a.entities = build_critical_entities(surface, o.f, refined, eo);
  a.timing.emplace_back("entities", clock.lap());
  a.morse_smale = build_morse_smale(surface, o.f, a.entities.entities, o.threads);
  a.timing.emplace_back("integral_lines", clock.lap());
  a.reeb = build_reeb_graph(surface, o.f, a.entities.entities, a.morse_smale, o.threads);
  a.timing.emplace_back("reeb", clock.lap());

  check_critical_points(a);
  a.sample_parts = count_sample_parts(surface, kSamplePartsRadius * surface.h());
  a.timing.emplace_back("sample_parts", clock.lap());
  settle_topology(a);
  check_noise(surface, a, o.threads);
  a.timing.emplace_back("noise_check", clock.lap());
  a.warnings.insert(a.warnings.begin(), a.entities.warnings.begin(), a.entities.warnings.end());
  return a;
}

HeightRange surface_height_range(const MorseAnalysis& analysis) {
  const HeightFunction& f = analysis.f;
  HeightRange r;
  const auto& ents = analysis.entities.entities;
  if (!ents.empty()) {
    r.valid = true;
    r.low = ents.front().height;
    r.high = ents.back().height;
    return r;
  }
  if (!analysis.combinatorial) return r;
  const CombinatorialSurface& cs = analysis.combinatorial->surface;
  const SurfaceTopology& t = analysis.combinatorial->topology;
  for (std::size_t v = 0; v < cs.vertices.size(); ++v) {
    if (t.components[t.vertex_component[v]].negligible) continue;
    const double z = f(cs.vertices[v]);
    r.low = r.valid ? std::min(r.low, z) : z;
    r.high = r.valid ? std::max(r.high, z) : z;
    r.valid = true;
  }
  return r;
}

}  // namespace mlslice
