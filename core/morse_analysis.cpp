#include "core/morse_analysis.hpp"

#include <chrono>
#include <sstream>

#include "core/sample_parts.hpp"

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
}  // namespace

MorseAnalysis analyse_morse(const MlsSurface& surface, const MorseOptions& o) {
  MorseAnalysis a;
  Stopwatch clock;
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
  // Independent of the critical points: the samples' own parts (docs/morse-analysis.md).
  a.sample_parts = count_sample_parts(surface, kSamplePartsRadius * surface.h());
  a.timing.emplace_back("sample_parts", clock.lap());
  if (static_cast<std::size_t>(a.components) != a.sample_parts) {
    std::ostringstream s;
    s << "the Reeb graph has " << a.components << " component(s) but the samples form " << a.sample_parts
      << " separate part(s) (neighbours within " << kSamplePartsRadius << " h)";
    fail(s.str());
  }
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
  a.warnings.insert(a.warnings.begin(), a.entities.warnings.begin(), a.entities.warnings.end());
  return a;
}

}  // namespace mlslice
