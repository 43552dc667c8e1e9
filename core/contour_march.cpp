#include "core/contour_march.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>
#include <unordered_map>

#include "core/uniform_grid_index.hpp"

namespace mlslice {

namespace {
// Newton's step, relative to h, below which a point is on the zero set: Newton converges
// quadratically, so after a step of 1e-6 h the point is within about (1e-6)² h of it
// (and far within the contours' chord tolerance, 5e-3 h and more, where it is linear
// next to a tangency). A bound of 1e-10 h, as before, cost one more MLS evaluation per
// vertex (3 instead of 2 on most).
constexpr double kNewtonStepTol = 1e-6;
}  // namespace

PlanePoint refine_on_plane(const MlsSurface& surface, const SlicePlane& plane, const Eigen::Vector3d& start) {
  PlanePoint out;
  const Eigen::Vector3d& d = plane.f.d;
  const double h = surface.h();
  Eigen::Vector3d x = plane.f.onto(start, plane.height);
  for (int it = 0; it < 40; ++it) {
    const MlsSample e = surface.evaluate(x, MlsOrder::Gradient);
    if (e.status != MlsStatus::Ok) return out;
    const Eigen::Vector3d gp = e.grad - e.grad.dot(d) * d;
    const double gp2 = gp.squaredNorm();
    if (!(gp2 > 1e-8 * e.grad.squaredNorm())) {
      out.status = PlanePointStatus::Tangent;
      out.x = x;
      return out;
    }
    Eigen::Vector3d step = -(e.g / gp2) * gp;
    const double len = step.norm();
    if (len > 0.5 * h) step *= 0.5 * h / len;
    x += step;
    if (len < kNewtonStepTol * h) {
      // Accept only the energy-minimum sheet (see mls_projection.hpp).
      if (!on_true_sheet(e, x, h)) return out;
      out.status = PlanePointStatus::Ok;
      out.x = x;
      out.grad = e.grad;
      return out;
    }
  }
  return out;
}

namespace {

Eigen::Vector3d tangent(const Eigen::Vector3d& d, const Eigen::Vector3d& grad) { return d.cross(grad).normalized(); }

double distance_to_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// A last point closer to the start than this fraction of the shortest step is dropped
// (it would make a near-duplicate vertex).
constexpr double kCloseMergeFraction = 0.5;

// A march that comes back along its own track (within kRevisitCell h, heading the same way
// to within 25°, after kRevisitTravel h of travel) is circling a loop it will never close
// on (its start is off the loop): it ends as lost at once. A loop that closes comes back
// through the cells of its first kRevisitTravel h: there it is given kDepartureSteps steps
// to close before it is taken for lost. Measured on the corpus heat
// sink (bench/corpus): a march on a plane just off a flat face ran 4 million points
// (69 s) before max_points stopped it.
constexpr double kRevisitCell = 0.25;
constexpr double kRevisitTravel = 2.0;
constexpr double kRevisitCos = 0.9;
constexpr int kDepartureSteps = 16;

enum class Revisit { None, Departure, Track };

// The cells a march has passed through, each with where it first entered it.
class TrackMemory {
 public:
  explicit TrackMemory(double cell) : inv_(1.0 / cell) {}
  // Whether x (tangent t, after `travelled` mm) repeats a visit of its cell made min_gap mm
  // or more before: a visit of the first min_gap mm (Departure) or a later one (Track).
  Revisit revisits(const Eigen::Vector3d& x, const Eigen::Vector3d& t, double travelled, double min_gap) {
    const auto key = [&](double v) { return static_cast<std::int64_t>(std::floor(v * inv_)) & 0x1fffff; };
    const std::uint64_t k = (static_cast<std::uint64_t>(key(x.x())) << 42) |
                            (static_cast<std::uint64_t>(key(x.y())) << 21) | static_cast<std::uint64_t>(key(x.z()));
    const auto [it, inserted] = cells_.try_emplace(k, Visit{t, travelled});
    if (inserted || travelled - it->second.travelled <= min_gap || it->second.tangent.dot(t) <= kRevisitCos)
      return Revisit::None;
    return it->second.travelled > min_gap ? Revisit::Track : Revisit::Departure;
  }

 private:
  struct Visit {
    Eigen::Vector3d tangent;
    double travelled;
  };
  double inv_;
  std::unordered_map<std::uint64_t, Visit> cells_;
};

// Open pieces whose ends meet across gaps of the zero set (a departure from the paper,
// which merges sub-contours only at saddles, Figure 5): piece P's last point within
// MarchOptions::join_gap_factor h of piece Q's first (every piece runs the marching's
// way, so P continues into Q; Q may be P itself), over all pairs the closest first, each
// end used once; pieces stopped at a saddle are not joined. A chain of pieces that comes
// back to its first is one closed contour when the pieces are more than
// kJoinLengthFactor times as long as the gaps together (march_contour's rule for a
// piece's own ends). Measured on the corpus LetterBlock (100k points, h = 1.92 mm): at
// each acute wedge of material between the strokes of its "M" pocket the zero set folds
// into a false sheet and the march is lost, so the pocket's contour came in two pieces,
// each lost at both wedges' tips, and was dropped on 41 of 100 layers (kJoinGapFactor).
// Not guarded: two contours each broken at the same place (a hole beside the outline, a
// wall thinner than the gap) could be joined into one; the layer's count against ζ(z)
// then flags it.
constexpr double kJoinLengthFactor = 10.0;

double polyline_length(const std::vector<Eigen::Vector3d>& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

// An open piece's ends can lie off the surface: before it is lost a march can run along
// a false sheet (at the boxes' convex vertical edges, where the zero set bulges out, 3 h
// off the box's side with 20k samples). Its end points with no sample within
// kJoinSupportRadius h are dropped before the ends are matched.
constexpr double kJoinSupportRadius = 1.0;

void trim_unsupported_ends(const MlsSurface& surface, Contour& c) {
  const auto supported = [&](const Eigen::Vector3d& p) {
    return has_point_within(surface.index(), p, kJoinSupportRadius * surface.h());
  };
  std::size_t last = c.points.size();
  while (last > 0 && !supported(c.points[last - 1])) --last;
  std::size_t first = 0;
  while (first < last && !supported(c.points[first])) ++first;
  c.points = std::vector<Eigen::Vector3d>(c.points.begin() + static_cast<std::ptrdiff_t>(first),
                                          c.points.begin() + static_cast<std::ptrdiff_t>(last));
}

bool joinable(const Contour& c) { return c.status == ContourStatus::Open && !c.at_saddle && c.points.size() >= 2; }

// For each open piece, the piece its last point continues into (-1: none), and the gap.
std::vector<std::pair<int, double>> match_piece_ends(const std::vector<Contour>& found, double max_gap) {
  struct End {
    double gap;
    int from, to;
  };
  std::vector<End> pairs;
  for (std::size_t a = 0; a < found.size(); ++a) {
    if (!joinable(found[a])) continue;
    for (std::size_t b = 0; b < found.size(); ++b) {
      if (!joinable(found[b])) continue;
      const double gap = (found[a].points.back() - found[b].points.front()).norm();
      if (gap < max_gap) pairs.push_back({gap, static_cast<int>(a), static_cast<int>(b)});
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const End& x, const End& y) { return std::tie(x.gap, x.from, x.to) < std::tie(y.gap, y.from, y.to); });
  std::vector<std::pair<int, double>> next(found.size(), {-1, 0.0});
  std::vector<bool> entered(found.size(), false);
  for (const End& e : pairs) {
    if (next[e.from].first >= 0 || entered[e.to]) continue;
    next[e.from] = {e.to, e.gap};
    entered[e.to] = true;
  }
  return next;
}

// Joins the open pieces of `found` that close into chains (each chain's first piece
// becomes the closed contour, the others are marked Failed); returns how many pieces
// were joined.
int join_open_pieces(const MlsSurface& surface, std::vector<Contour>& found, double max_gap) {
  for (Contour& c : found)
    if (c.status == ContourStatus::Open) trim_unsupported_ends(surface, c);
  const std::vector<std::pair<int, double>> next = match_piece_ends(found, max_gap);
  std::vector<bool> seen(found.size(), false);
  int joined = 0;
  for (std::size_t first = 0; first < found.size(); ++first) {
    if (seen[first] || next[first].first < 0) continue;
    std::vector<int> chain;
    double gaps = 0.0, widest = 0.0;
    int k = static_cast<int>(first);
    while (k >= 0 && !seen[k]) {
      seen[k] = true;
      chain.push_back(k);
      gaps += next[k].second;
      widest = std::max(widest, next[k].second);
      k = next[k].first;
    }
    if (k != static_cast<int>(first)) continue;  // not a cycle
    std::vector<Eigen::Vector3d> points;
    double pieces_length = 0.0;
    for (int piece : chain) {
      points.insert(points.end(), found[piece].points.begin(), found[piece].points.end());
      pieces_length += polyline_length(found[piece].points);
    }
    if (pieces_length <= kJoinLengthFactor * gaps) continue;
    Contour& c = found[first];
    c.length = polyline_length(points) + (points.front() - points.back()).norm();
    c.points = std::move(points);
    c.status = ContourStatus::Closed;
    c.gap = widest;
    for (std::size_t i = 1; i < chain.size(); ++i) found[chain[i]].status = ContourStatus::Failed;
    joined += static_cast<int>(chain.size());
  }
  return joined;
}

}  // namespace

double neck_limit(const SlicePlane& plane, const Eigen::Vector3d& x, double h, double otherwise) {
  double limit = otherwise;
  for (const SlicePlane::NearSaddle& n : plane.near_saddles)
    if ((x - n.x).norm() < std::max(4.0 * n.gap, 0.5 * h)) limit = std::min(limit, 0.25 * n.gap);
  return limit;
}

MarchResult march_one_way(const MlsSurface& surface, const SlicePlane& plane, const PlanePoint& start, double sign,
                          const MarchOptions& o, std::vector<Eigen::Vector3d>& out) {
  const double h = surface.h();
  const double s_max = o.max_step_factor * h;
  const double s_min = std::min(o.chord_tol, 0.05 * h);
  const Eigen::Vector3d& d = plane.f.d;
  Eigen::Vector3d x = start.x;
  Eigen::Vector3d t = sign * tangent(d, start.grad);
  double s = 0.25 * s_max;
  double travelled = 0;
  // A start next to a saddle on the plane (a branch leaving it) closes at the saddle, not on
  // itself: the loop's arriving branch passes close by.
  bool may_close = true;
  for (const Eigen::Vector3d& p : plane.saddles) may_close &= (p - start.x).norm() > 4.0 * plane.stop_radius;
  TrackMemory track(kRevisitCell * h);
  int departure_steps = 0;
  while (out.size() < o.max_points) {
    s = std::max(std::min(s, neck_limit(plane, x, h, s_max)), std::min(s_min, s));
    // Predictor along the tangent, corrector back onto plane ∩ surface.
    PlanePoint next;
    Eigen::Vector3d t_next;
    bool accepted = false;
    for (int tries = 0; tries < 12; ++tries) {
      next = refine_on_plane(surface, plane, x + s * t);
      if (next.status == PlanePointStatus::Ok) {
        t_next = sign * tangent(d, next.grad);
        const double chord = (next.x - x).norm();
        const double turn = std::acos(std::clamp(t.dot(t_next), -1.0, 1.0));
        // Chord error of an arc of curvature κ ≈ turn / chord: κ chord² / 8.
        const double err = chord > 0 ? turn * chord / 8.0 : 0.0;
        // At the shortest step a turn of any size is accepted as long as the point lies
        // ahead: next to sharp edges the MLS contour can have a real corner (a crease),
        // which no step size would pass with a bounded turn.
        const bool ahead = (next.x - x).dot(t) > 0.5 * chord;
        if (chord > 0.25 * s && ((turn < 0.5 && err <= o.chord_tol) || (s <= s_min && ahead))) {
          accepted = true;
          // Next step from the local curvature, to keep the chord error at the tolerance.
          const double kappa = turn / chord;
          const double ideal = kappa > 0 ? std::sqrt(8.0 * o.chord_tol / kappa) : s_max;
          s = std::clamp(std::min(ideal, 2.0 * s), s_min, s_max);
          break;
        }
      }
      if (s <= s_min) break;
      s = std::max(0.5 * s, s_min);
    }
    if (!accepted) {
      // A gap in the zero set (an artefact next to a sharp corner, measured on the box
      // fixture: about 0.3 mm where its edges meet): leap over it with steps up to 2 h
      // along the tangent. The chord then cuts the corner by at most the leap.
      for (double leap : {0.5 * h, h, 2.0 * h}) {
        next = refine_on_plane(surface, plane, x + leap * t);
        if (next.status != PlanePointStatus::Ok) continue;
        t_next = sign * tangent(d, next.grad);
        if ((next.x - x).dot(t) > 0.25 * leap && t.dot(t_next) > 0) {
          accepted = true;
          s = s_min;
          break;
        }
      }
      if (!accepted) return {MarchEnd::Lost, -1};
    }
    // Paper Figure 5: at a saddle on the plane t_p vanishes; marching stops next to it.
    for (std::size_t k = 0; k < plane.saddles.size(); ++k)
      if (distance_to_segment(x, next.x, plane.saddles[k]) < plane.stop_radius)
        return {MarchEnd::AtSaddle, static_cast<int>(k)};
    const double chord = (next.x - x).norm();
    travelled += chord;
    // Closing: back within one step of the start, heading towards it, after a detour.
    const Eigen::Vector3d to_start = start.x - next.x;
    if (may_close && travelled > 3 * s_min && to_start.norm() <= std::max(s, chord) && to_start.dot(t_next) > 0 &&
        travelled > 2.0 * to_start.norm() + 2 * s_min) {
      // Keep the last point unless it all but coincides with the start: without it the
      // closing edge x -> start is up to chord + s long and its chord error up to 4 x the
      // tolerance (measured on a sphere's equator: 2.1 x at --chord-tol 0.005); with it
      // the closing edge is at most max(s, chord), a step the tolerance allows here.
      if (to_start.norm() > kCloseMergeFraction * s_min) out.push_back(next.x);
      return {MarchEnd::Closed, -1};
    }
    const Revisit again = track.revisits(next.x, t_next, travelled, kRevisitTravel * h);
    if (again == Revisit::Track || (again == Revisit::Departure && ++departure_steps > kDepartureSteps))
      return {MarchEnd::Lost, -1};
    out.push_back(next.x);
    x = next.x;
    t = t_next;
  }
  return {MarchEnd::Lost, -1};
}

Contour march_contour(const MlsSurface& surface, const SlicePlane& plane, const Eigen::Vector3d& seed,
                      const MarchOptions& options) {
  Contour c;
  const PlanePoint start = refine_on_plane(surface, plane, seed);
  if (start.status != PlanePointStatus::Ok) return c;
  std::vector<Eigen::Vector3d> forward{start.x};
  const MarchEnd ahead = march_one_way(surface, plane, start, 1.0, options, forward).end;
  if (ahead == MarchEnd::Closed) {
    c.status = ContourStatus::Closed;
    c.points = std::move(forward);
  } else {
    std::vector<Eigen::Vector3d> backward;
    const MarchEnd behind = march_one_way(surface, plane, start, -1.0, options, backward).end;
    c.status = ContourStatus::Open;
    c.at_saddle = ahead == MarchEnd::AtSaddle || behind == MarchEnd::AtSaddle;
    c.points.assign(backward.rbegin(), backward.rend());
    c.points.insert(c.points.end(), forward.begin(), forward.end());
    // The two ends met across a gap of the zero set (measured at the box-with-hole's
    // vertical edges with 100k samples: the MLS contour bulges ~h out at a convex corner and
    // breaks there, ends 0.28 mm = 1 h apart): a piece whose own ends are within
    // max_gap_factor h, and that is much longer than the gap, is closed by the chord, the
    // sub-contours merged as in the paper's Figure 5.
    const double gap = c.points.size() > 2 ? (c.points.front() - c.points.back()).norm() : INFINITY;
    if (gap < options.max_gap_factor * surface.h() && polyline_length(c.points) > kJoinLengthFactor * gap) {
      c.status = ContourStatus::Closed;
      c.gap = gap;
    }
  }
  c.length = polyline_length(c.points);
  if (c.status == ContourStatus::Closed && c.points.size() > 1) c.length += (c.points.front() - c.points.back()).norm();
  return c;
}

std::vector<Contour> march_from_seeds(const MlsSurface& surface, const SlicePlane& plane,
                                      const std::vector<Eigen::Vector3d>& seeds, const MarchOptions& march, int& open,
                                      const std::vector<Contour>& known) {
  const double h = surface.h();
  std::vector<Contour> found;
  open = 0;
  // Seeds next to a contour already marched are skipped; the vertices of the contours
  // found so far are kept in a grid of 0.5 h cells for that test.
  std::vector<Eigen::Vector3d> marched;
  std::unique_ptr<UniformGridIndex> marched_index;
  // Points at most a quarter h apart, so that the grid test sees every part of the contour.
  auto remember = [&](const Contour& c) { densify_contour(c, 0.25 * h, marched); };
  auto reindex = [&] { marched_index = std::make_unique<UniformGridIndex>(marched, 0.5 * h); };
  for (const Contour& c : known) {
    found.push_back(c);
    remember(c);
  }
  if (!known.empty()) reindex();  // once for all of them
  for (const Eigen::Vector3d& seed : seeds) {
    // The raw seed already lies on a known contour.
    if (marched_index && has_point_within(*marched_index, seed, neck_limit(plane, seed, h, 0.5 * h))) continue;
    const PlanePoint start = refine_on_plane(surface, plane, seed);
    if (start.status != PlanePointStatus::Ok) continue;
    if (marched_index && has_point_within(*marched_index, start.x, neck_limit(plane, start.x, h, 0.5 * h))) continue;
    Contour c = march_contour(surface, plane, start.x, march);
    if (c.status == ContourStatus::Failed) continue;
    // A contour that does not close runs into another critical point on this plane, or
    // into an artefact sheet of the MLS surface at a sharp edge; it is not counted as a
    // boundary of the entity (but remembered, so that its seeds are not tried again).
    if (c.status == ContourStatus::Open) ++open;
    remember(c);
    reindex();
    found.push_back(std::move(c));
  }
  if (march.join_gap_factor > 0) open -= join_open_pieces(surface, found, march.join_gap_factor * h);
  found.erase(
      std::remove_if(found.begin(), found.end(), [](const Contour& c) { return c.status != ContourStatus::Closed; }),
      found.end());
  return found;
}

std::vector<std::uint32_t> seed_samples_near_plane(const PointCloud& cloud, const HeightFunction& f, double z,
                                                   double h) {
  std::vector<std::pair<double, std::uint32_t>> near;
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    const double d = std::abs(f(cloud.points[i]) - z);
    if (d < kSeedSlab * h && std::abs(cloud.normals[i].dot(f.d)) < kSeedFaceParallel) near.emplace_back(d, i);
  }
  std::sort(near.begin(), near.end());
  std::vector<std::uint32_t> out;
  out.reserve(near.size());
  for (const auto& [d, i] : near) out.push_back(i);
  return out;
}

void densify_contour(const Contour& c, double step, std::vector<Eigen::Vector3d>& out) {
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const Eigen::Vector3d& a = c.points[i];
    const Eigen::Vector3d& b = c.points[(i + 1) % c.points.size()];
    const int pieces = 1 + static_cast<int>((b - a).norm() / step);
    for (int k = 0; k < pieces; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
}

double distance_to_contour(const Contour& c, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = c.points.size();
  if (n == 0) return best;
  if (n == 1) return (c.points[0] - p).norm();
  const std::size_t segments = c.status == ContourStatus::Closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) best = std::min(best, distance_to_segment(c.points[i], c.points[(i + 1) % n], p));
  return best;
}

}  // namespace mlslice
