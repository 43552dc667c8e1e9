#include "core/slicer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/bias_correction.hpp"
#include "core/loop_fragments.hpp"
#include "core/loop_recovery.hpp"
#include "core/parallel_for.hpp"
#include "core/point_in_polygon.hpp"
#include "core/polygon_crossing.hpp"
#include "core/saddle_contours.hpp"
#include "core/sample_coverage.hpp"
#include "core/signed_area.hpp"
#include "core/spread_indices.hpp"
#include "core/uniform_grid_index.hpp"
#include "core/zero_set_orientation.hpp"

namespace mlslice {

std::vector<double> layer_heights(double zmin, double zmax, double layer_height, double z_origin) {
  std::vector<double> z;
  if (!(layer_height > 0) || !(zmax > zmin)) return z;
  const long first = static_cast<long>(std::ceil((zmin - z_origin) / layer_height - 0.5));
  for (long k = std::max(first, 0L);; ++k) {
    const double at = z_origin + (static_cast<double>(k) + 0.5) * layer_height;
    if (at > zmax) break;
    if (at >= zmin) z.push_back(at);
    if (z.size() > 10000000) break;
  }
  return z;
}

std::string to_string(LayerStatus status) {
  switch (status) {
    case LayerStatus::Ok:
      return "ok";
    case LayerStatus::Recovered:
      return "recovered";
    case LayerStatus::Mismatch:
      return "mismatch";
    case LayerStatus::Unverified:
      return "unverified";
    case LayerStatus::NearEvent:
      return "near_event";
    case LayerStatus::Uncovered:
      return "uncovered";
  }
  return "unknown";
}

static_assert(kCoverSlab == kEventBand, "the coverage slab is the near-event band (core/sample_coverage.hpp)");

namespace {

// The combinatorial surface, when ζ comes from it (core/morse_analysis.hpp, ZetaSource).
const CombinatorialAnalysis* certifying_surface(const MorseAnalysis& analysis) {
  const CombinatorialAnalysis* c = analysis.combinatorial.get();
  if (!c || analysis.zeta_source != ZetaSource::CombinatorialSurface) return nullptr;
  return c;
}

// The plane kFaceReach h past a flat face is past the MLS surface's rounding of the face's
// edge (over about h); the recovery rungs look there, and level_loops keeps its fragments nearer a face.
constexpr double kFaceReach = 1.0;

// The face of `faces` (CombinatorialAnalysis::flat_heights or face_heights) nearest the
// plane zs if it lies within kFaceReach h of it, else null.
const double* near_flat_face(const std::vector<double>& faces, double zs, double h) {
  const auto nearest = std::min_element(faces.begin(), faces.end(),
                                        [&](double a, double b) { return std::abs(a - zs) < std::abs(b - zs); });
  if (nearest == faces.end() || !(std::abs(*nearest - zs) < kFaceReach * h)) return nullptr;
  return &*nearest;
}

// The level-set loops at zs on the combinatorial surface's components that count. On a
// surface whose sides came from the MLS rule, less those that are no part of the MLS
// surface (energy maxima along n: pockets of g inside walls thinner than the kernel,
// core/zero_set_orientation.hpp), which `pockets` (if given) collects. A surface whose
// sides came from the winding number does not follow g's pockets: where g has no energy
// minimum on it, g lost a part of the part (a fin thinner than the kernel), and the loop
// counts (docs/slicing.md, step 2). Less the fragments (core/loop_fragments.hpp).
std::vector<LevelLoop> level_loops(const CombinatorialAnalysis& c, const MlsSurface& surface, double zs,
                                   std::vector<Eigen::Vector3d>* pockets = nullptr) {
  std::vector<LevelLoop> loops = c.levels->loops(zs);
  loops.erase(std::remove_if(loops.begin(), loops.end(),
                             [&](const LevelLoop& l) {
                               if (c.topology.components[l.component].negligible) return true;
                               if (c.surface.side == CornerSide::WindingNumber) return false;
                               if (is_surface_loop(surface, l.points)) return false;
                               if (pockets) pockets->push_back(l.points.front());
                               return true;
                             }),
              loops.end());
  // Not within kFaceReach h of a flat face: there the loops count the rounding of the face's
  // edge, which the flat-face rung (recover_with_loops) replaces by the outline h past the
  // face when the count is not ζ; left out as fragments, the rounding would be kept as the
  // layer's contours (measured: the sampled box with a hole, 0.05 mm over its bottom face,
  // a hole 13.7 mm across for 12).
  if (!near_flat_face(c.flat_heights, zs, surface.h())) drop_fragments(loops, surface.h(), c.surface.cell);
  return loops;
}

// Marched contours that are no part of the MLS surface (as level_loops) are dropped, and
// a point of each added to `pockets`.
void drop_artefact_contours(const MlsSurface& surface, std::vector<Contour>& contours,
                            std::vector<Eigen::Vector3d>& pockets) {
  contours.erase(std::remove_if(contours.begin(), contours.end(),
                                [&](const Contour& c) {
                                  if (is_surface_loop(surface, c.points)) return false;
                                  if (!c.points.empty()) pockets.push_back(c.points.front());
                                  return true;
                                }),
                 contours.end());
}

// The report says where loops and contours were left out as pockets.
void note_pockets(const std::vector<Eigen::Vector3d>& pockets, Layer& layer) {
  if (pockets.empty()) return;
  std::ostringstream w;
  w << "z = " << layer.z << ": " << pockets.size() << " loop(s) or contour(s) left out as no part of the MLS "
    << "surface (energy maxima along n: a pocket of g inside a wall or gap thinner than the kernel), one near ("
    << pockets.front().x() << ", " << pockets.front().y() << ", " << pockets.front().z() << ")";
  layer.warnings.push_back(w.str());
}

// Closer to a face than this (in h) a plane is on it, with no side.
constexpr double kOnFace = 1e-6;

// Whether the combinatorial surface's count is ζ a band (kEventBand h) below and above the
// plane too: no event where the grid could have put it on the wrong side of the plane
// (short loops are taken only then, and the plane h past a flat face is used only then).
bool count_is_settled(const CombinatorialAnalysis& c, const MlsSurface& surface, double zs, int zeta) {
  const double band = kEventBand * surface.h();
  return static_cast<int>(level_loops(c, surface, zs - band).size()) == zeta &&
         static_cast<int>(level_loops(c, surface, zs + band).size()) == zeta;
}

// The flat face within kFaceReach h of the plane zs, the plane `beyond` kFaceReach h past
// it on zs's side and the loops there (level_loops, on that plane); false where there is
// no such face, the plane lies on it (kOnFace) or another flat face lies between the face
// and `beyond`. Both flat-face rungs of a layer look at the one plane it finds.
struct PastFace {
  double face = 0.0, beyond = 0.0;  // mm along f
  std::vector<LevelLoop> loops;
};
bool past_flat_face(const CombinatorialAnalysis& comb, const MlsSurface& surface, double zs, PastFace& out) {
  const double h = surface.h();
  const double* nearest = near_flat_face(comb.face_heights, zs, h);
  if (!nearest || std::abs(*nearest - zs) < kOnFace * h) return false;
  out.face = *nearest;
  out.beyond = out.face + std::copysign(kFaceReach * h, zs - out.face);
  for (const double other : comb.face_heights)
    if (other != out.face && (other - out.face) * (other - out.beyond) <= 0) return false;
  out.loops = level_loops(comb, surface, out.beyond);
  return true;
}

// Within kFaceReach h of a flat face, where marching from one seed per loop did not give
// ζ: there the MLS surface rounds the face's edge, and the loops and the contours count
// and follow the rounding. The contours marched on the plane h past the face (as many as
// its loops there), moved onto this plane, are the layer's, and their count its ζ: exact
// on walls square to the face, off by a sloped wall's slope times the planes' distance
// (up to h) wherever the layer cuts one, near the face or not. The paper's route takes
// the face's boundary the same way (use_region_boundaries). Declines where the count h
// past the face is not settled there (count_is_settled: that plane lies next to another
// event, such as a face the combinatorial surface does not see as flat), where one of
// those contours has no loop of this plane within kFaceInset h (a part starting between
// the two planes), and where a loop of this plane at least kBridgeMinLength h long has
// none of them within kFaceInset h (a part ending between them). A shorter loop with
// none is left out: the rounding's wobble on the face; a small part ending between the
// planes would leave its samples far from every contour and the layer `uncovered`
// (note_coverage). Measured in docs/real-parts.md ("The outline h past a flat face").
// The rounding insets this plane's loops from the outline h past the face by up to about
// h, and a little more at the face itself.
constexpr double kFaceInset = 2.0;
bool take_contours_past_flat_face(const CombinatorialAnalysis& comb, const MlsSurface& surface, const HeightFunction& f,
                                  double zs, const std::vector<LevelLoop>& here, const PastFace& face,
                                  const MarchOptions& march, std::vector<Contour>& contours, int& zeta, int& open) {
  const double h = surface.h();
  const std::vector<LevelLoop>& past = face.loops;
  if (past.empty() || !count_is_settled(comb, surface, face.beyond, static_cast<int>(past.size()))) return false;
  const SlicePlane plane(f, face.beyond);
  std::vector<Eigen::Vector3d> seeds;
  for (const LevelLoop& l : past) seeds.push_back(l.points.front());
  std::vector<Eigen::Vector3d> dropped;
  std::vector<Contour> taken = march_from_seeds(surface, plane, seeds, march, open);
  drop_artefact_contours(surface, taken, dropped);
  if (taken.size() != past.size()) {
    taken = march_from_seeds(surface, plane, dense_loop_seeds(past, h), march, open);
    drop_artefact_contours(surface, taken, dropped);
  }
  if (taken.size() != past.size()) return false;
  for (Contour& c : taken)
    for (Eigen::Vector3d& p : c.points) p = f.onto(p, zs);
  // loop_near_contour's reach is kLoopMatchFactor times its last argument.
  const double inset = kFaceInset * h;
  for (const Contour& c : taken)
    if (std::none_of(here.begin(), here.end(), [&](const LevelLoop& l) { return loop_near_contour(l, c, inset); }))
      return false;
  for (const LevelLoop& l : here)
    if (!(l.length < kBridgeMinLength * h) &&
        std::none_of(taken.begin(), taken.end(), [&](const Contour& c) { return loop_near_contour(l, c, inset); }))
      return false;
  contours = std::move(taken);
  zeta = static_cast<int>(contours.size());
  return true;
}

// Next to a flat face the MLS surface rounds the face's edge over about h, and the
// combinatorial surface's loops and the marched contours there count the rounding's
// wobbles too (measured: the corpus's chamfered block 0.25 h above its bottom face, 3 loops
// and 4 contours for the part's 2). The plane kFaceReach h beyond the face, on this
// plane's side: its loops, moved onto this plane, say which of this
// plane's contours are the part's (each loop followed by a contour of its own,
// loop_follows_contour; a sloped wall moves by its
// slope times the distance between the planes, within that). The rung declines (returns
// false) where a loop finds no contour, where a contour it would leave out lies on one of
// this plane's own loops (a part starting or ending between the planes), where the plane
// lies on the face itself (which side is the part's is not known there) and where another
// flat face lies between the face and the plane beyond, and then leaves `contours` as it
// was. Otherwise `contours` holds the followed contours only, and `zeta` their count (the
// count h past the face). The paper's
// route does the like with its degenerate regions' boundaries (use_region_boundaries).
bool keep_contours_past_flat_face(const MlsSurface& surface, const HeightFunction& f, double zs,
                                  const std::vector<LevelLoop>& here, const PastFace& face,
                                  std::vector<Contour>& contours, int& zeta) {
  const double h = surface.h();
  std::vector<LevelLoop> loops = face.loops;
  for (LevelLoop& l : loops)
    for (Eigen::Vector3d& p : l.points) p = f.onto(p, zs);
  std::vector<char> taken(contours.size(), 0);
  for (const LevelLoop& l : loops) {
    bool found = false;
    for (std::size_t k = 0; k < contours.size() && !found; ++k)
      if (!taken[k] && loop_follows_contour(l, contours[k], h)) taken[k] = found = true;
    if (!found) return false;
  }
  // Only a contour on none of this plane's own loops is the rounding's (a part that starts
  // or ends between the two planes has its loops here: measured on Debian's example018,
  // letters ending between a layer and the plane h past the face below it).
  for (std::size_t k = 0; k < contours.size(); ++k)
    if (!taken[k] &&
        std::any_of(here.begin(), here.end(), [&](const LevelLoop& l) { return loop_near_contour(l, contours[k], h); }))
      return false;
  std::vector<Contour> kept;
  for (std::size_t k = 0; k < contours.size(); ++k)
    if (taken[k]) kept.push_back(std::move(contours[k]));
  contours = std::move(kept);
  zeta = static_cast<int>(loops.size());
  return true;
}

// Where the marched contours and the combinatorial loops part: loops no contour passes
// near, contours near no loop (within kLoopMatchFactor h), worded for the report.
std::string loop_disagreement(const std::vector<LevelLoop>& loops, const std::vector<Contour>& contours, double h) {
  auto near = [&](const LevelLoop& l, const Contour& c) { return loop_near_contour(l, c, h); };
  std::ostringstream w;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    if (std::any_of(contours.begin(), contours.end(), [&](const Contour& c) { return near(loops[k], c); })) continue;
    const Eigen::Vector3d& p = loops[k].points.front();
    w << "; no contour on the surface's loop near (" << p.x() << ", " << p.y() << ", " << p.z() << "), "
      << loops[k].length << " mm long";
  }
  for (const Contour& c : contours) {
    if (c.points.empty() || std::any_of(loops.begin(), loops.end(), [&](const LevelLoop& l) { return near(l, c); }))
      continue;
    const Eigen::Vector3d& p = c.points.front();
    w << "; a contour near (" << p.x() << ", " << p.y() << ", " << p.z() << ") lies on no loop of the surface";
  }
  return w.str();
}

// The recovery of a layer whose ζ comes from the combinatorial surface and whose contours
// marched from one seed per loop (`marched_once` of them) are not ζ, rung by rung
// (docs/slicing.md, step 4): the outline h past a flat face; seeds all along the loops;
// loops no contour follows, bridged; the contours h past a flat face kept; contours that
// join two loops, split. Seeds from the samples or nearby planes are not tried: the loops
// are where the zero set is, so what they do not find is the marching's (or the grid's)
// fault, and the warning says where. `pockets` collects what was left out as no part of
// the MLS surface.
struct LoopRecovery {
  std::vector<Contour> contours;
  LayerStatus status = LayerStatus::Mismatch;
  // Whether the samples may settle a Recovered layer (settle_recovered): not where the
  // split rung replaced a contour by the loops it follows, which are the grid's, not the
  // MLS surface's: measured on the clean corpus at 100k points, two such layers had
  // samples agreeing and a wrong count (example001 5 contours for 2 next to its bottom,
  // example013 4 for 3).
  bool samples_may_settle = true;
  int zeta = 0;  // the layer's ζ: the loops' count, or the count h past a flat face
  int open = 0;  // pieces marched that did not close
  std::string warning;
};

LoopRecovery recover_with_loops(const CombinatorialAnalysis& comb, const MlsSurface& surface, const SlicePlane& plane,
                                const std::vector<LevelLoop>& loops, const MarchOptions& march,
                                const std::vector<Contour>& through_saddles, std::size_t marched_once, int zeta,
                                double z, std::vector<Eigen::Vector3d>& pockets) {
  const double h = surface.h();
  const HeightFunction& f = plane.f;
  const double zs = plane.height;
  LoopRecovery r;
  r.zeta = zeta;
  std::ostringstream w;
  w << "z = " << z << ": " << marched_once << " contour(s) from one seed per loop, ζ = " << zeta;
  auto done = [&](LayerStatus status) {
    r.status = status;
    r.warning = w.str();
    return std::move(r);
  };
  PastFace face;
  const bool near_face = past_flat_face(comb, surface, zs, face);
  int face_zeta = 0;
  // (Not through saddles on this plane: their loops are marched on it, and the plane past
  // the face has none.)
  if (near_face && through_saddles.empty() &&
      take_contours_past_flat_face(comb, surface, f, zs, loops, face, march, r.contours, face_zeta, r.open)) {
    w << "; recovered next to the flat face at z = " << face.face << ": the " << face_zeta << " contour(s) "
      << kFaceReach << " h past it, moved onto this plane (ζ taken there)";
    r.zeta = face_zeta;
    return done(LayerStatus::Recovered);
  }
  r.contours = march_from_seeds(surface, plane, dense_loop_seeds(loops, h), march, r.open, through_saddles);
  drop_artefact_contours(surface, r.contours, pockets);
  if (static_cast<int>(r.contours.size()) == zeta) {
    w << "; recovered with seeds all along the loops";
    return done(LayerStatus::Recovered);
  }
  const std::size_t marched = r.contours.size();
  const bool settled = count_is_settled(comb, surface, zs, zeta);
  const BridgeCount bridged = bridge_unfollowed_loops(surface, plane, loops, r.contours, settled);
  if (bridged.bridged > 0)
    w << "; " << bridged.bridged << " loop(s) where marching broke off taken onto the MLS zero set point by point";
  if (bridged.as_loop > 0)
    w << " (" << bridged.as_loop << " of them as the combinatorial surface's loop, within a grid cell of it)";
  if (static_cast<int>(r.contours.size()) == zeta) {
    w << "; recovered";
    return done(LayerStatus::Recovered);
  }
  const std::size_t before_face = r.contours.size();
  if (near_face && keep_contours_past_flat_face(surface, f, zs, loops, face, r.contours, face_zeta)) {
    // (`r.contours` is changed only where the rung holds.)
    w << "; " << before_face << " with seeds all along the loops; recovered next to the flat face at z = " << face.face
      << ": the " << face_zeta << " contour(s) the surface has " << kFaceReach << " h past it kept, "
      << before_face - r.contours.size() << " of the face's rounding left out (ζ taken there)";
    r.zeta = face_zeta;
    return done(LayerStatus::Recovered);
  }
  if (static_cast<int>(r.contours.size()) < zeta) {
    const SplitCount split = split_merged_contours(surface, plane, loops, zeta, r.contours, settled);
    if (split.split > 0) {
      w << "; recovered: " << split.split << " contour(s) following " << split.loops_taken
        << " loops (joined across a gap narrower than the kernel) replaced by those loops";
      if (split.as_loop > 0) w << " (" << split.as_loop << " of them as the loop itself, within a grid cell of it)";
      r.samples_may_settle = false;
      return done(LayerStatus::Recovered);
    }
  }
  w << "; " << marched << " with seeds all along the loops" << (bridged.bridged > 0 ? " (before the bridged)" : "")
    << loop_disagreement(loops, r.contours, h);
  return done(LayerStatus::Mismatch);
}

// Within kEventBand h of a change in the combinatorial surface's count, a layer is
// NearEvent: when its marched count equals ζ (ok) and ζ differs a band below or above, and
// when it differs from ζ (mismatch) but equals the count a band below or above, the grid
// having put the event on the other side of the plane from the MLS surface.
void note_near_event(const CombinatorialAnalysis& c, const MlsSurface& surface, double zs, Layer& layer) {
  const double band = kEventBand * surface.h();
  const int below = static_cast<int>(level_loops(c, surface, zs - band).size());
  const int above = static_cast<int>(level_loops(c, surface, zs + band).size());
  const int marched = static_cast<int>(layer.contours.size());
  const bool near = layer.status == LayerStatus::Ok ? below != layer.zeta || above != layer.zeta
                                                    : marched == below || marched == above;
  if (!near) return;
  layer.status = LayerStatus::NearEvent;
  std::ostringstream w;
  w << "z = " << layer.z << ": the contour count changes within " << band << " mm (" << below << " below, "
    << layer.zeta << " here, " << above << " above, " << marched << " marched): the count is the MLS surface's, "
    << "and the part's own may change on the other side of this plane";
  layer.warnings.push_back(w.str());
}

// A layer note_near_event made NearEvent from Ok is Ok again where the slab's samples
// agree with its contours with no exception (core/sample_coverage.hpp, samples_agree),
// and its warning `band_warning` is dropped. Next to an event the doubt is on which side
// of the plane the part's own event lies; had the part a contour the MLS surface lacks
// here, its samples within kCoverSlab h of the plane would lie far from every contour or
// inside one, had it one fewer, the extra contour would have no samples beside it, had
// the surface closed a slit there, the slit's floor or ceiling would lie on the wrong
// side of the contours, and had it merged a thin wall or ring into one contour, one of
// its faces' samples would face against that contour. Measured on the corpus at 100k points (docs/real-parts.md):
// clean, 100 of 164 such layers Ok again, each with the mesh's count, the 28 with a
// wrong count still NearEvent; at 0.2 % noise 14, each right.
// Returns whether it settled the layer.
bool settle_near_event(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                       double zs, double h, const std::vector<Contour>& contours, std::size_t band_warning,
                       Layer& layer) {
  if (layer.status != LayerStatus::NearEvent || !samples_agree(cloud, slab, f, zs, h, contours)) return false;
  layer.status = LayerStatus::Ok;
  layer.warnings.erase(layer.warnings.begin() + static_cast<std::ptrdiff_t>(band_warning));
  return true;
}

// A layer the loop recovery gave ζ contours (Recovered, on the combinatorial surface's
// route) is Ok where the slab's samples agree with its contours with no exception
// (samples_agree, as settle_near_event asks), and its recovery warning (index
// `recovery_warning`; none past the end where the rung may not be settled,
// LoopRecovery::samples_may_settle) says so. The rungs take their seeds or ζ from the
// same grid as the loops, or from the plane h past a flat face, so the count alone proves
// nothing (docs/slicing.md, step 4: a spurious loop of example016 at 0.2 % noise reached
// ζ with seeds all along the loops); the samples do not come from that grid.
// Returns whether it settled the layer.
bool settle_recovered(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                      double zs, double h, const std::vector<Contour>& contours, std::size_t recovery_warning,
                      Layer& layer) {
  if (layer.status != LayerStatus::Recovered || recovery_warning >= layer.warnings.size() ||
      !samples_agree(cloud, slab, f, zs, h, contours))
    return false;
  layer.status = LayerStatus::Ok;
  std::ostringstream w;
  w << "; certified: every sample within " << kCoverSlab << " h of the plane agrees with the contours";
  layer.warnings[recovery_warning] += w.str();
  return true;
}

// A layer whose count agrees (Ok) with a contour no sample supports is NearEvent
// (core/sample_coverage.hpp, unsupported_contours).
void note_unsupported(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                      double zs, double h, const std::vector<Contour>& contours, Layer& layer) {
  if (layer.status != LayerStatus::Ok) return;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  const std::size_t unsupported = unsupported_contours(cloud, slab, f, zs, h, contours, where);
  if (unsupported == 0) return;
  layer.status = LayerStatus::NearEvent;
  std::ostringstream w;
  w << "z = " << layer.z << ": " << unsupported << " contour(s) have no sample beside them at this height, one at ("
    << where.x() << ", " << where.y() << ", " << where.z()
    << "): the MLS surface reaches past a face there, and the part's own count may be smaller";
  layer.warnings.push_back(w.str());
}

// A layer (but a Mismatch) whose contours leave kMinUncovered samples or more out, or bury
// as many, is Uncovered (core/sample_coverage.hpp, uncovered_samples and buried_samples).
void note_coverage(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                   double zs, double h, const std::vector<Contour>& contours, Layer& layer) {
  if (layer.status == LayerStatus::Mismatch) return;
  const CoverageCheck c = check_coverage(cloud, slab, f, zs, h, contours);
  std::ostringstream w;
  if (c.uncovered >= kMinUncovered) {
    w << "z = " << layer.z << ": " << c.uncovered << " sample(s) near the plane lie farther than " << kCoverRadius * h
      << " mm from every contour, one at (" << c.uncovered_at.x() << ", " << c.uncovered_at.y() << ", "
      << c.uncovered_at.z() << "): the MLS surface lost a feature there (thinner than its h = " << h << " mm?)";
  } else if (c.buried >= kMinUncovered) {
    w << "z = " << layer.z << ": " << c.buried << " sample(s) near the plane lie inside the contours, farther than "
      << kBuriedRadius * h << " mm from every one, one at (" << c.buried_at.x() << ", " << c.buried_at.y() << ", "
      << c.buried_at.z() << "): the MLS surface closed a hole or filled a pocket there (narrower than its kernel?)";
  } else {
    return;
  }
  layer.status = LayerStatus::Uncovered;
  layer.warnings.push_back(w.str());
}

// A layer certified with no contour whose slab has samples on both sides of the plane is
// Uncovered (core/sample_coverage.hpp, samples_straddle).
void note_no_contours(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                      double zs, Layer& layer) {
  if (!layer.contours.empty() || (layer.status != LayerStatus::Ok && layer.status != LayerStatus::Unverified)) return;
  if (!samples_straddle(cloud, slab, f, zs)) return;
  layer.status = LayerStatus::Uncovered;
  std::ostringstream w;
  w << "z = " << layer.z << ": no contour, but samples near the plane lie on both sides of it: the MLS surface lost "
    << "what the plane cuts there (thinner than its kernel?)";
  layer.warnings.push_back(w.str());
}

// With critical points for ζ, a layer whose count agrees (Ok) closer to a non-degenerate
// minimum or maximum than kEventWanders times the wander of the MLS zero set through the
// noise (MorseAnalysis::noise_wander, when over kMinEventWander) is NearEvent, as
// note_near_event makes it next to the combinatorial surface's events: the extremum's
// height is the MLS surface's to Newton's precision, and the noise moves it from the
// part's by about the wander; just outside it the plane cuts nothing of the MLS surface
// where the part may have a small loop, and just inside the converse (measured on the
// corpus at 0.2 % noise: Debian's example006 certified `ok` with 4 contours for 5, 0.02 h
// under the minimum where its fifth began, the wander 0.031 h). Saddles are left out:
// the analytic tests hold the count right 0.002 h from them (tests/core/
// saddle_contours_test.cpp), and no corpus layer was wrong next to one.
void note_near_extremum(const std::vector<CriticalPoint>& ents, double wander, double zs, double h, Layer& layer) {
  if (layer.status != LayerStatus::Ok || !(wander > kMinEventWander)) return;
  const double band = kEventWanders * wander * h;
  for (const CriticalPoint& e : ents) {
    if (e.degenerate || (e.type != CriticalType::Min && e.type != CriticalType::Max)) continue;
    if (!(std::abs(e.height - zs) < band)) continue;
    layer.status = LayerStatus::NearEvent;
    std::ostringstream w;
    w << "z = " << layer.z << ": the " << to_string(e.type) << " at z = " << e.height << " lies within " << band
      << " mm (" << kEventWanders << " times the noise's wander of the surface): the count is the MLS surface's, "
      << "and the part's own may change on the other side of this plane";
    layer.warnings.push_back(w.str());
    return;
  }
}

// With an analysis that failed its checks, ζ(z) proves nothing, and the seeds it gives
// (where the Reeb arcs cross the plane) can miss a whole part of the surface, the layer
// keeping fewer contours because ζ says so (measured on the corpus: Debian's example004
// with a spurious maximum of Δ = -3 low on one side, ζ = 0 and nothing sliced on 84 of
// its 100 layers). Where kMinUncovered samples or more lie farther than kCoverRadius h
// from every contour (core/sample_coverage.hpp), the contours marched from them are added;
// the layer is then Mismatch unless the count has become ζ (still not certified: a layer
// of a failed analysis ends Unverified at best).
// Not within kEventBand h of a critical height, where the slab holds the near-tangent
// surface far from the contour (as for note_coverage).
void add_uncovered_contours(const MlsSurface& surface, const std::vector<CriticalPoint>& ents, const SlicePlane& plane,
                            const MarchOptions& march, std::vector<Contour>& contours, Layer& layer) {
  const double h = surface.h();
  const HeightFunction& f = plane.f;
  const double zs = plane.height;
  for (const CriticalPoint& e : ents)
    if (std::abs(e.height - zs) < kEventBand * h) return;
  const PointCloud& cloud = surface.cloud();
  const std::vector<std::uint32_t> lost =
      uncovered_sample_indices(cloud, slab_samples(cloud, f, zs, h), f, zs, h, contours);
  if (lost.size() < kMinUncovered) return;
  std::vector<Eigen::Vector3d> seeds;
  for (const std::uint32_t i : lost) seeds.push_back(cloud.points[i]);
  int open = 0;
  std::vector<Contour> more = march_from_seeds(surface, plane, seeds, march, open, contours);
  layer.open_pieces += open;
  if (more.size() <= contours.size()) return;
  const std::size_t added = more.size() - contours.size();
  std::ostringstream w;
  w << "z = " << layer.z << ": " << added << " contour(s) added, marched from " << lost.size()
    << " sample(s) that no contour came near (the analysis failed its checks, so its seeds may miss a part)";
  layer.warnings.push_back(w.str());
  contours = std::move(more);
  layer.status = static_cast<int>(contours.size()) == layer.zeta ? LayerStatus::Recovered : LayerStatus::Mismatch;
}

// Slices the plane at height zs (the layer's z, or a height moved off a critical one).
// `on_plane`: the non-degenerate saddles the plane passes through (paper Figure 5).
Layer slice_plane(const MlsSurface& surface, const MorseAnalysis& analysis, const HeightFunction& f, double z,
                  double zs, const std::vector<const CriticalPoint*>& on_plane, const SliceOptions& options) {
  const MarchOptions& march = options.march;
  Layer layer;
  layer.z = z;
  const double h = surface.h();
  const auto& ents = analysis.entities.entities;
  layer.z_sliced = zs;
  layer.saddles = static_cast<int>(on_plane.size());
  // ζ on a plane through saddles counts the loops pinched at them: those just below a top
  // saddle and just above a bottom one (core/saddle_contours.hpp).
  std::vector<char> on(ents.size(), 0);
  for (const CriticalPoint* e : on_plane) on[static_cast<std::size_t>(e - ents.data())] = 1;
  layer.zeta = 0;
  for (std::size_t i = 0; i < ents.size(); ++i)
    if (on[i] ? ents[i].type == CriticalType::BottomSaddle : ents[i].height < zs) layer.zeta += ents[i].delta_contours;
  // With the combinatorial surface, ζ(z) is its number of level-set loops at zs, one per
  // arc of its Reeb graph crossing zs (docs/morse-analysis.md), less the fragments of
  // longer loops (core/loop_fragments.hpp).
  const CombinatorialAnalysis* comb = certifying_surface(analysis);
  std::vector<LevelLoop> loops;
  std::vector<Eigen::Vector3d> pockets;
  if (comb) {
    loops = level_loops(*comb, surface, zs, &pockets);
    layer.zeta = static_cast<int>(loops.size());
  }
  SlicePlane plane{f, zs};
  // Saddles just off the plane (within 0.1 h): the neck's width between the two branches,
  // from the quadratic model of f on the surface, λ0 a² + λ1 b² = 2 (zs − height).
  for (std::size_t i = 0; i < ents.size(); ++i) {
    const CriticalPoint& e = ents[i];
    if (!is_ordinary_saddle(e) || on[i]) continue;
    const double delta = zs - e.height;
    if (!(std::abs(delta) < 0.1 * h) || delta == 0.0) continue;
    const double lambda = delta > 0 ? e.eigenvalues(1) : -e.eigenvalues(0);
    if (!(lambda > 0)) continue;
    plane.near_saddles.push_back({f.onto(e.position, zs), 2.0 * std::sqrt(2.0 * std::abs(delta) / lambda)});
  }
  std::vector<Contour> through_saddles;
  std::vector<Eigen::Vector3d> pinch;
  if (!on_plane.empty()) {
    std::vector<PlaneSaddle> saddles;
    for (const CriticalPoint* e : on_plane)
      saddles.push_back({f.onto(e->position, zs), e->normal, e->type == CriticalType::TopSaddle});
    SaddleContours sc = march_through_saddles(surface, plane, saddles, march);
    if (!sc.ok) {
      layer.status = LayerStatus::Mismatch;
      layer.warnings.push_back("z = " + std::to_string(z) +
                               ": marching through the saddle(s) on the plane failed: " + sc.failure);
      return layer;
    }
    through_saddles = std::move(sc.loops);
    pinch = std::move(sc.pinch);
    plane.saddles = pinch;
    plane.stop_radius = sc.stop_radius;
  }
  // Seeds: a point of each combinatorial loop, or where each Reeb arc crosses the plane
  // (its polyline runs downward).
  std::vector<Eigen::Vector3d> seeds;
  for (const LevelLoop& l : loops) seeds.push_back(l.points.front());
  const std::vector<GraphArc> no_arcs;
  for (const GraphArc& arc : comb ? no_arcs : analysis.reeb.arcs) {
    const double top = ents[static_cast<std::size_t>(arc.upper)].height;
    const double bottom = ents[static_cast<std::size_t>(arc.lower)].height;
    if (!(bottom < zs && zs < top)) continue;
    // An arc ending at a saddle on the plane crosses it at the saddle itself, already
    // marched through.
    if (on[static_cast<std::size_t>(arc.upper)] || on[static_cast<std::size_t>(arc.lower)]) continue;
    const auto& p = arc.polyline;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double a = f(p[i - 1]), b = f(p[i]);
      if ((a - zs) * (b - zs) <= 0 && a != b) {
        seeds.push_back(p[i - 1] + (a - zs) / (a - b) * (p[i] - p[i - 1]));
        break;
      }
    }
  }
  std::vector<Contour> contours = march_from_seeds(surface, plane, seeds, march, layer.open_pieces, through_saddles);
  if (comb) drop_artefact_contours(surface, contours, pockets);
  // Paper, "When slicing plane contains degenerate region": next to a degenerate entity
  // (between it and the plane where its boundary contours were found, the band where the
  // MLS surface rounds a sharp edge and marching may not close) the entity's boundary is
  // the contour. Those boundary contours replace the marched ones near them. Tried after
  // the sample seeds, because a noisy smooth saddle can be a degenerate entity too, and its
  // boundary was found up to 4 δ away in height.
  auto use_region_boundaries = [&](std::vector<Contour>& cs, std::vector<std::string>& notes, bool extrema_only) {
    for (const CriticalPoint& e : ents) {
      if (!e.degenerate) continue;
      if (extrema_only && e.type != CriticalType::Min && e.type != CriticalType::Max) continue;
      const bool in_above = e.height < zs && zs < e.boundary_above_height;
      const bool in_below = e.boundary_below_height < zs && zs < e.height;
      if (!in_above && !in_below) continue;
      const std::size_t from = in_above ? static_cast<std::size_t>(e.contours_below) : 0;
      const std::size_t to = in_above ? e.boundary.size() : static_cast<std::size_t>(e.contours_below);
      // Marched contours of this band (next to the region's members) give way to the
      // region's boundary contours, moved onto this plane.
      auto near_region = [&](const Contour& m) {
        if (m.points.empty()) return false;
        const std::size_t stride = std::max<std::size_t>(1, e.members.size() / 2000);
        for (std::size_t k = 0; k < e.members.size(); k += stride)
          if ((e.members[k] - m.points.front()).norm() < 3.0 * h) return true;
        return false;
      };
      cs.erase(std::remove_if(cs.begin(), cs.end(), near_region), cs.end());
      for (std::size_t b = from; b < to && b < e.boundary.size(); ++b) {
        Contour c;
        c.status = ContourStatus::Closed;
        for (const Eigen::Vector3d& p : e.boundary[b]) c.points.push_back(f.onto(p, zs));
        cs.push_back(std::move(c));
      }
      notes.push_back("z = " + std::to_string(z) + ": next to the degenerate " + to_string(e.type) +
                      " at z = " + std::to_string(e.height) + ", its boundary is used as the contour");
    }
  };
  // Next to a flat face (a degenerate min or max) its boundary is the contour before any
  // other recovery: there the plane meets the MLS surface where it rounds the face's edge,
  // and seeds from the samples or a nearby plane march that rounding, or the face's
  // wobble, not the face's outline (measured: the box with a hole's first and last resin
  // layers, 0.05 mm from its faces, had the right count and IoU 0.006 against
  // PrusaSlicer's).
  std::vector<Contour> by_face;
  std::vector<std::string> face_notes;
  auto flat_face_recovers = [&]() {
    by_face = contours;
    use_region_boundaries(by_face, face_notes, true);
    return !face_notes.empty() && static_cast<int>(by_face.size()) == layer.zeta;
  };
  // The loop recovery's warning, where it ran and the samples may settle it.
  std::size_t recovery_warning = static_cast<std::size_t>(-1);
  if (comb && static_cast<int>(contours.size()) != layer.zeta) {
    LoopRecovery r = recover_with_loops(*comb, surface, plane, loops, march, through_saddles, contours.size(),
                                        layer.zeta, z, pockets);
    layer.status = r.status;
    layer.zeta = r.zeta;
    if (r.samples_may_settle) recovery_warning = layer.warnings.size();
    layer.warnings.push_back(std::move(r.warning));
    contours = std::move(r.contours);
    layer.open_pieces = r.open;
  } else if (static_cast<int>(contours.size()) != layer.zeta && flat_face_recovers()) {
    layer.status = LayerStatus::Recovered;
    std::ostringstream w;
    w << "z = " << z << ": " << contours.size() << " contour(s) from the Reeb graph's seeds, ζ = " << layer.zeta
      << "; recovered with the flat face's boundary";
    for (std::string& n : face_notes) layer.warnings.push_back(std::move(n));
    layer.warnings.push_back(w.str());
    contours = std::move(by_face);
  } else if (static_cast<int>(contours.size()) != layer.zeta) {
    // Recovery: seeds from every sample near the plane, nearest first.
    const PointCloud& cloud = surface.cloud();
    std::vector<Eigen::Vector3d> more = seeds;
    for (const std::uint32_t k : seed_samples_near_plane(cloud, f, zs, h)) more.push_back(cloud.points[k]);
    int open = 0;
    std::vector<Contour> again = march_from_seeds(surface, plane, more, march, open, through_saddles);
    std::ostringstream w;
    w << "z = " << z << ": " << contours.size() << " contour(s) from the Reeb graph's seeds, ζ = " << layer.zeta;
    std::vector<Contour> with_regions = again;
    std::vector<std::string> notes;
    use_region_boundaries(with_regions, notes, false);
    if (static_cast<int>(again.size()) == layer.zeta && analysis.failures.empty()) {
      // ζ from critical points that pass every check, and as many contours marched on the
      // MLS surface: the certificate holds whichever seeds found them. (Not so on the
      // combinatorial surface's route, whose ζ comes from the same grid as its seeds: there
      // seeds all along the loops that reach ζ leave the layer Recovered; docs/slicing.md,
      // step 4, has the layer that decided it.)
      layer.status = LayerStatus::Ok;
      w.str("");
    } else if (static_cast<int>(again.size()) == layer.zeta) {
      layer.status = LayerStatus::Recovered;
      w << "; recovered with seeds from the samples";
    } else if (!notes.empty() && static_cast<int>(with_regions.size()) == layer.zeta) {
      layer.status = LayerStatus::Recovered;
      again = std::move(with_regions);
      for (std::string& n : notes) layer.warnings.push_back(std::move(n));
      w << "; recovered with the degenerate entities' boundaries";
    } else if (!on_plane.empty()) {
      // The caller slices just above the saddle instead.
      layer.status = LayerStatus::Mismatch;
      w << "; " << again.size() << " with seeds from every sample near the plane";
    } else if (!analysis.failures.empty()) {
      // The analysis failed its checks, so ζ(z) is not to be trusted: searching nearby
      // planes for a count that matches it would only find a wrong count to certify, at
      // four more marchings of every seed (measured on the corpus heat sink at 20k points:
      // 1.2-1.8 s each, most of its 7 s a layer). The layer keeps what every sample seeded.
      layer.status = LayerStatus::Mismatch;
      w << "; " << again.size() << " with seeds from every sample near the plane (the analysis failed its "
        << "checks: no nearby plane tried)";
    } else {
      // Last resort: a plane a little higher or lower (0.1 h, 0.25 h) that passes no
      // critical height, where marching closes (next to a sharp vertical edge the MLS zero
      // set can break at one height and not at the next). Its contours are moved onto this
      // plane; on a vertical wall they are the same, elsewhere they are off by the wall's
      // slope times the offset, which the report names.
      bool found = false;
      for (double off : {0.1, -0.1, 0.25, -0.25}) {
        const double zo = zs + off * h;
        bool crosses = false;
        for (const CriticalPoint& e : ents) crosses |= (e.height - zs) * (e.height - zo) <= 0;
        if (crosses) continue;
        std::vector<Eigen::Vector3d> shifted;
        for (const Eigen::Vector3d& p : more) shifted.push_back(p + off * h * f.d);
        int open2 = 0;
        std::vector<Contour> near_plane = march_from_seeds(surface, SlicePlane{f, zo}, shifted, march, open2);
        if (static_cast<int>(near_plane.size()) != layer.zeta) continue;
        for (Contour& c : near_plane)
          for (Eigen::Vector3d& p : c.points) p -= off * h * f.d;
        again = std::move(near_plane);
        open = open2;
        layer.status = LayerStatus::Recovered;
        w << "; recovered from the plane " << off << " h away";
        found = true;
        break;
      }
      if (!found) {
        layer.status = LayerStatus::Mismatch;
        w << "; " << again.size() << " with seeds from every sample near the plane";
      }
    }
    if (!w.str().empty()) layer.warnings.push_back(w.str());
    contours = std::move(again);
    layer.open_pieces = open;
  }
  if (!comb && !analysis.failures.empty()) add_uncovered_contours(surface, ents, plane, march, contours, layer);
  Eigen::Vector3d u, v;
  f.frame(u, v);
  auto in_plane = [&](const std::vector<Contour>& cs) {
    std::vector<std::vector<Eigen::Vector2d>> out;
    for (const Contour& c : cs) {
      out.emplace_back();
      for (const auto& p : c.points) out.back().emplace_back(p.dot(u), p.dot(v));
    }
    return out;
  };
  // Loops through a saddle share its point (they touch there, and do not cross): the
  // crossing test leaves those vertices out.
  std::vector<Eigen::Vector2d> pinch_flat;
  for (const Eigen::Vector3d& p : pinch) pinch_flat.emplace_back(p.dot(u), p.dot(v));
  auto without_pinch = [&](std::vector<std::vector<Eigen::Vector2d>> polys) {
    for (auto& poly : polys)
      poly.erase(std::remove_if(poly.begin(), poly.end(),
                                [&](const Eigen::Vector2d& p) {
                                  for (const Eigen::Vector2d& q : pinch_flat)
                                    if ((p - q).norm() < 1e-9 * h) return true;
                                  return false;
                                }),
                 poly.end());
    return polys;
  };
  std::vector<std::vector<Eigen::Vector2d>> flat = in_plane(contours);
  if (options.bias_correction) {
    // Departure from the paper: the MLS zero set lies about κ h²/2 inside curved parts of
    // the sampled surface; the vertices are moved onto it (core/bias_correction.hpp). Where
    // that would make contours cross (two sheets closer than the shift, next to a saddle),
    // the layer keeps the zero set of g.
    std::vector<Contour> moved = contours;
    const BiasCorrectionStats st = correct_bias(surface, plane, moved);
    std::vector<std::vector<Eigen::Vector2d>> moved_flat = in_plane(moved);
    if (!polygons_cross(without_pinch(moved_flat)) || polygons_cross(without_pinch(flat))) {
      flat = std::move(moved_flat);
      layer.bias_shift = st.max_shift;
    } else {
      std::ostringstream w;
      w << "z = " << z << ": the MLS-bias correction would make contours cross; the layer keeps the MLS zero set";
      layer.warnings.push_back(w.str());
    }
  }
  for (auto& points : flat) {
    SliceContour s;
    s.points = std::move(points);
    s.area = signed_area(s.points);
    layer.vertices += s.points.size();
    layer.contours.push_back(std::move(s));
  }
  // Nesting, once per layer: depth = number of contours around the first vertex.
  for (std::size_t i = 0; i < layer.contours.size(); ++i) {
    int depth = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < layer.contours.size(); ++j) {
      if (i == j || !point_in_polygon(layer.contours[j].points, layer.contours[i].points.front())) continue;
      ++depth;
      if (std::abs(layer.contours[j].area) < best) {
        best = std::abs(layer.contours[j].area);
        layer.contours[i].parent = static_cast<int>(j);
      }
    }
    layer.contours[i].outer = depth % 2 == 0;
    // The marching direction (from the outward normal) must agree with the nesting.
    if (layer.contours[i].outer != (layer.contours[i].area > 0)) {
      std::ostringstream w;
      w << "z = " << z << ": contour " << i << " runs " << (layer.contours[i].area > 0 ? "counter-" : "")
        << "clockwise but is " << (layer.contours[i].outer ? "an outer boundary" : "a hole")
        << " by nesting (normals pointing inward?)";
      layer.warnings.push_back(w.str());
    }
  }
  // A count that agrees with a ζ(z) from a failed analysis proves nothing.
  if (!comb && !analysis.failures.empty() && layer.status != LayerStatus::Mismatch)
    layer.status = LayerStatus::Unverified;
  const bool recovered_doubt = comb && layer.status == LayerStatus::Recovered;
  const bool ok_before_band = layer.status == LayerStatus::Ok;
  const std::size_t band_warning = layer.warnings.size();
  if (comb && (layer.status == LayerStatus::Ok || layer.status == LayerStatus::Mismatch))
    note_near_event(*comb, surface, zs, layer);
  const bool band_doubt = comb && ok_before_band && layer.status == LayerStatus::NearEvent;
  if (!comb) note_near_extremum(ents, analysis.noise_wander, zs, h, layer);
  // Next to one of the surface's own critical heights the slab of the coverage test holds
  // the near-tangent surface about it, far along the plane from the contour (measured:
  // 30 samples 3 h off the contour 2e-3 h under a trefoil saddle); there it is not run.
  bool near_critical = layer.status == LayerStatus::NearEvent;
  for (const CriticalPoint& e : ents) near_critical |= !comb && std::abs(e.height - zs) < kEventBand * h;
  note_pockets(pockets, layer);
  // One pass over the samples for both coverage tests.
  const std::vector<std::uint32_t> slab = layer.status == LayerStatus::Ok || !near_critical || band_doubt
                                              ? slab_samples(surface.cloud(), f, zs, h)
                                              : std::vector<std::uint32_t>{};
  // A layer the samples settle has passed every test below already (samples_agree is
  // stricter than each), so they are not run again on it.
  const bool settled =
      (band_doubt && settle_near_event(surface.cloud(), slab, f, zs, h, contours, band_warning, layer)) ||
      (recovered_doubt && settle_recovered(surface.cloud(), slab, f, zs, h, contours, recovery_warning, layer));
  if (settled) return layer;
  note_unsupported(surface.cloud(), slab, f, zs, h, contours, layer);
  if (!near_critical) note_coverage(surface.cloud(), slab, f, zs, h, contours, layer);
  if (!near_critical) note_no_contours(surface.cloud(), slab, f, zs, layer);
  return layer;
}

}  // namespace

Layer slice_layer(const MlsSurface& surface, const MorseAnalysis& analysis, const HeightFunction& f, double z,
                  const SliceOptions& options) {
  const double h = surface.h();
  const auto& ents = analysis.entities.entities;
  // A plane within 1e-3 h of non-degenerate saddles only is put through them (their mean
  // height: symmetric shapes have several at one height) and sliced as the paper's
  // Figure 5 does: sub-contours merged at the saddles (core/saddle_contours.hpp).
  std::vector<const CriticalPoint*> on_plane;
  bool other = false;
  double sum = 0.0;
  for (const CriticalPoint& e : ents) {
    if (std::abs(e.height - z) >= 1e-3 * h) continue;
    if (is_ordinary_saddle(e)) {
      on_plane.push_back(&e);
      sum += e.height;
    } else {
      other = true;
    }
  }
  std::string through_saddle_warning;
  if (!on_plane.empty() && !other) {
    Layer layer = slice_plane(surface, analysis, f, z, sum / static_cast<double>(on_plane.size()), on_plane, options);
    if (layer.status != LayerStatus::Mismatch) return layer;
    through_saddle_warning = layer.warnings.empty() ? std::string() : layer.warnings.front();
  }
  // Departure from the paper: a plane exactly through an extremum would cut a point, and one
  // through a degenerate entity a flat face; where marching through a saddle fails, a
  // figure-8 that cannot be merged. We slice 1e-3 h above the critical height instead,
  // which gives the simple contours just above the event (a degenerate maximum: nothing; a
  // degenerate minimum: its boundary) and moves no vertex by more than that.
  // An ordinary minimum is passed downward instead (its slice just above is a dot-sized
  // loop; just below, nothing), so that an extremum never leaves a contour smaller than
  // the chord tolerance.
  double zs = z;
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (const CriticalPoint& e : ents)
      if (std::abs(e.height - zs) < 1e-3 * h) {
        const bool down = e.type == CriticalType::Min && !e.degenerate;
        zs = e.height + (down ? -1e-3 : 1e-3) * h;
        moved = true;
      }
    if (!moved) break;
  }
  Layer layer = slice_plane(surface, analysis, f, z, zs, {}, options);
  if (!through_saddle_warning.empty()) {
    layer.warnings.insert(layer.warnings.begin(), through_saddle_warning + "; sliced 1e-3 h above the saddle instead");
    if (layer.status == LayerStatus::Ok) layer.status = LayerStatus::Recovered;
  }
  return layer;
}

std::vector<Layer> slice_layers(const MlsSurface& surface, const MorseAnalysis& analysis, const HeightFunction& f,
                                const std::vector<double>& heights, const SliceOptions& options) {
  std::vector<Layer> layers(heights.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(heights.size(), options.threads, [&](std::size_t k) {
    layers[k] = slice_layer(surface, analysis, f, heights[k], options);
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(++done, heights.size());
    }
  });
  return layers;
}

}  // namespace mlslice
