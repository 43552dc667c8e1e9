#pragma once
// What the samples say about a layer's contours, which neither ζ(z) nor the marching can
// see: both come from the MLS surface, and where the surface loses a feature or reaches
// past one they agree with each other and not with the part.
//
// Inputs: the samples (mm, unit normals), the height function f and the plane f = zs
// (mm), the MLS scale h (mm) and the layer's contours (mm, on the plane). Both tests look
// at the samples of the coverage slab, within kCoverSlab h of the plane.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/contour_march.hpp"
#include "core/height_function.hpp"
#include "core/point_cloud.hpp"

namespace mlslice {

// The slab, in h: as kEventBand (core/slicer.hpp, the same band about the plane); a cone's
// tip lost at one layer has about 3 samples in it at 100k points.
constexpr double kCoverSlab = 0.25;
constexpr double kFaceParallel = kSeedFaceParallel;  // core/contour_march.hpp
// The kernel's reach (its cutoff, 3 h): a sample farther from every contour point weighs on
// none of them, and a contour farther from every slab sample is extrapolated from samples
// off its height. (1.5 h flagged 5 correct layers of the corpus stairs, where a plane 0.1 mm
// under a tread cuts the MLS surface's rounding of the nosing, more than 1.5 h from the
// riser's samples.)
constexpr double kCoverRadius = 3.0;
// A steep sample this far inside the contours (in h) is buried. The MLS surface rounds a
// concave corner within about 0.4 h of it, and noise of 0.2 % of the part moves samples by
// 0.2 h at the corpus's h; a hole the surface closes leaves its walls' samples at its
// radius from every contour. Measured on the corpus at 100k points (the 20 parts, clean
// and 0.2 % noise; docs/real-parts.md): at 1.5 h the boss plate's layer certified `ok`
// with a hole 2.7 mm across closed (1 contour for 2, its wall's samples 1.9-2.3 h from
// the outline), and (offline, on the layers of the runs before it) 3 correct `ok` layers
// at 0.2 % noise and 1 clean; at 1 h, 4 and 2.
constexpr double kBuriedRadius = 1.5;
static_assert(kBuriedRadius <= kCoverRadius, "a sample within the buried radius is covered (check_coverage)");
// A steep slab sample counts for either test only where no slab sample on a face nearly
// parallel to the plane lies between its height and the plane within this many h along
// it: such a face ends the sample's face before the plane (a stair's tread over its riser,
// a hole's ceiling over its wall), the plane does not cut it, and its samples stand for
// nothing lost there. The face's samples start within a spacing or two of the edge it
// makes; 2 h keeps a face elsewhere on the part from excusing a lost feature's samples.
constexpr double kFaceEndReach = 2.0;
constexpr double kCoverStep = 0.25;        // contours densified to this many h for the test
constexpr std::size_t kMinUncovered = 3;   // uncovered samples that make a layer Uncovered
constexpr std::size_t kBesideProbes = 16;  // points of a contour asked for samples beside it (all if fewer)
constexpr double kBesideFraction = 0.5;    // ... of which fewer than this fraction: unsupported

// Samples the contours leave out: slab samples on faces more than about 45° from parallel
// to the plane (|n·d| < kFaceParallel, as for recovery seeds; a face nearly parallel to it
// can lie in the slab far from where it is cut), whose face does not end before the plane
// (kFaceEndReach), farther than kCoverRadius h (along the plane) from every contour, where
// the MLS surface lost the feature they sample (a fin thinner than the kernel, a cone's
// tip, a thin wall's cross-section). Returns how many, and one of them in `where`.
std::size_t uncovered_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                              const std::vector<Contour>& contours, Eigen::Vector3d& where);

// The same samples as indices into the cloud, in slab order (core/slicer.cpp marches
// from them when the analysis failed its checks).
std::vector<std::uint32_t> uncovered_sample_indices(const PointCloud& cloud, const std::vector<std::uint32_t>& slab,
                                                    const HeightFunction& f, double zs, double h,
                                                    const std::vector<Contour>& contours);

// Samples the contours bury: slab samples on faces more than about 45° from parallel to
// the plane, whose face does not end before it (as above), that lie inside the material
// the contours enclose (an odd number of them around the sample, on the plane) farther
// than kBuriedRadius h from every contour, where the MLS surface closed a hole or filled a
// pocket narrower than its kernel; those samples are nearer the other walls than
// kCoverRadius h, so uncovered_samples does not see them. Returns how many, and one of
// them in `where`.
std::size_t buried_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                           double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where);

// Both counts in one pass over the slab (the slicer's use), with a sample of each.
struct CoverageCheck {
  std::size_t uncovered = 0, buried = 0;
  Eigen::Vector3d uncovered_at = Eigen::Vector3d::Zero(), buried_at = Eigen::Vector3d::Zero();
};
CoverageCheck check_coverage(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                             double zs, double h, const std::vector<Contour>& contours);

// The converse: contours with no slab sample within kCoverRadius h of kBesideFraction of
// their probes, where the MLS surface reaches past a face (below a small flat face facing
// down it rounds the face's edge and bulges under it: measured on OpenSCAD's candleStand
// at 100k points, a contour 2.2 mm across 0.35 mm = 0.32 h under a cup's bottom face,
// where the mesh has none, certified `ok` because ζ had it too). A contour of the part has
// the samples of the faces it cuts in the slab beside it, whatever their slope (on the
// low-poly knob's top, facets 40° from the plane are all there is); that one had none: the
// face's own samples lie above the slab and its walls above them. A bulge less than
// kCoverSlab h under a face is not seen. Returns how many, and a point of one in `where`.
std::size_t unsupported_contours(const PointCloud& cloud, const HeightFunction& f, double zs, double h,
                                 const std::vector<Contour>& contours, Eigen::Vector3d& where);

// The slab's samples (indices into the cloud), for a caller that runs both tests on one
// plane: each test's form with `slab` skips its own pass over the whole cloud.
std::vector<std::uint32_t> slab_samples(const PointCloud& cloud, const HeightFunction& f, double zs, double h);

// Whether `slab` (slab_samples) holds kMinUncovered or more samples on each side of the
// plane zs, whatever their faces' slopes: the samples say the part crosses the plane. For
// a layer with no contour, the MLS surface and ζ have then both lost what the plane cuts
// (measured on the corpus, 100k points: the first and last layers of Debian's example013,
// 0.4 mm inside its tips, 8 and 13 samples below and above, certified `ok` with 0
// contours for the mesh's 2; every corpus layer with no contour, clean, had 1 or more in
// the mesh and samples on both sides).
bool samples_straddle(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                      double zs);

// Samples of faces nearly parallel to the plane (the ones the tests above leave out) on
// the wrong side of the contours: such a face within the slab has the part's material on
// its inner side (against its normal), so the plane a fraction of h past it cuts
// material under the sample's point when the sample is above the plane and faces up (or
// is below and faces down), and air otherwise. A sample whose point on the plane is
// farther than kBuriedRadius h from every contour (the MLS surface rounds a face's edge
// within it) and inside the contours where air is due, or outside where material is, is
// on the wrong side: the MLS surface closed a slit or rounded a face's edge away (the
// corpus stairs, a plane 0.02 mm over the bottom of a horizontal duct 5.3 mm across: the
// duct's floor under the plane faces up, and the contours filled the slit it cuts).
// Samples within kOnPlane h of the plane have no side. Returns how many, and one of them
// in `where`; none without normals.
constexpr double kOnPlane = 1e-6;
std::size_t wrong_side_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                               double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where);

// Steep slab samples (as for uncovered_samples, whose face does not end before the plane)
// that face against the contour nearest them within kCoverRadius h: the contour's outward
// normal there and the sample's normal, both along the plane, more than 90° apart. Where
// the MLS surface merged a wall or ring thinner than its kernel into one contour between
// the two faces (at 0.2 % noise the corpus's example001, a ring 1.75 mm = 0.95 h wide
// round the top of its hole: 1 contour for 2), the samples of one face are on it, within
// every radius above, and face against it. Returns how many, and one of them in `where`;
// none without normals.
std::size_t misfacing_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                              double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where);

// Whether the samples of `slab` agree with the contours with no exception, stricter than
// the tests that make a layer Uncovered (kMinUncovered samples or more): no slab sample
// left out (uncovered_samples), buried (buried_samples), on the wrong side
// (wrong_side_samples) or facing against the contours (misfacing_samples), every contour with samples beside it
// (unsupported_contours), and with no contour, no samples on both sides of the plane (samples_straddle). The slicer
// asks it of a layer whose count may be on the wrong side of an event of the
// combinatorial surface (core/slicer.cpp, settle_near_event) and of one the loop recovery
// gave ζ contours (settle_recovered).
bool samples_agree(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f, double zs,
                   double h, const std::vector<Contour>& contours);

std::size_t uncovered_samples(const PointCloud& cloud, const std::vector<std::uint32_t>& slab, const HeightFunction& f,
                              double zs, double h, const std::vector<Contour>& contours, Eigen::Vector3d& where);
std::size_t unsupported_contours(const PointCloud& cloud, const std::vector<std::uint32_t>& slab,
                                 const HeightFunction& f, double zs, double h, const std::vector<Contour>& contours,
                                 Eigen::Vector3d& where);

}  // namespace mlslice
