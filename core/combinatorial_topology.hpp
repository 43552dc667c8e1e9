#pragma once
// Topology of the combinatorial surface (core/combinatorial_surface.hpp), exact by
// construction: components, Euler characteristic V − E + F and genus of each, and the
// level sets of the height function on it.
//
// The height is piecewise linear on the triangles. Ties are broken by simulation of
// simplicity: a vertex exactly at the plane's height counts as above it, so a plane never
// passes through a vertex and each crossed triangle holds exactly one level-set segment.
// The level set at z is then a set of disjoint closed polygons, one per arc of the
// surface's Reeb graph crossing z: their number is ζ(z) of the combinatorial surface.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/combinatorial_surface.hpp"
#include "core/height_function.hpp"

namespace mlslice {

struct SurfaceComponent {
  std::size_t vertices = 0, edges = 0, triangles = 0;
  int euler = 0;              // V − E + F
  int genus = 0;              // (2 − χ) / 2 (closed: χ is even)
  double area = 0.0;          // mm²
  Eigen::Vector3d min{0, 0, 0}, max{0, 0, 0};  // bounding box (mm)
  Eigen::Vector3d sample{0, 0, 0};             // one vertex of it
  // Below the MLS surface's resolution: across less than kNegligibleExtent h, or of less
  // area than kNegligibleCells² grid cells. Such components are sign flips of g in a few
  // cells (noise pockets by a noisy surface, a corner off on its own), not parts: they
  // are not counted and carry no contours. Persistence-style simplification: a bubble's
  // minimum-maximum pair is as persistent as it is tall.
  bool negligible = false;
  // Most of its vertices farther than kSupportRadius h from every sample: a zero set of g
  // away from the data (inside a slab about 3 h thick the two faces' normals cancel and g
  // has pockets of the wrong sign: measured on the double torus at 1 % noise, two pockets
  // 11 mm long at mid-slab, 1.5 mm from the nearest sample). Also negligible.
  bool unsupported = false;
};

constexpr double kNegligibleCells = 2.0;
// 2.5 h, where the kernel's taper starts: a feature smaller than its support is not
// resolved by the MLS surface (measured: the pockets of g by the noisy trefoil and by the
// noisy box's corners are 1.3-2.0 h across).
constexpr double kNegligibleExtent = 2.5;
// The zero set passes within the noise of the samples; clean, within about half the
// spacing (a quarter h).
constexpr double kSupportRadius = 0.5;
constexpr double kFarRadius = 1.0;
constexpr std::size_t kSupportProbes = 64;

struct SurfaceTopology {
  std::vector<SurfaceComponent> components;  // largest area first
  std::size_t boundary_edges = 0;            // edges of one triangle (0: closed)
  Eigen::Vector3d boundary_at{0, 0, 0};      // the midpoint of one of them (where to look)
  std::size_t nonmanifold_edges = 0;         // edges of three or more triangles (0 by construction)
  int euler = 0;                                  // over the components that count (not negligible)
  int genus = 0;                                  // summed over them
  std::size_t counted = 0;                        // components that count
  std::vector<std::uint32_t> vertex_component;  // index into components, per vertex
  // The area (mm²) of the counted components' triangles whose vertices all lie farther
  // than kFarRadius h from every sample: surface where no data is (filled by
  // drop_unsupported), and one vertex of it.
  double far_area = 0.0;
  Eigen::Vector3d far_at{0, 0, 0};
};

// The surface's edges, shared by the topology and the level sets.
struct SurfaceEdges {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // (lower vertex, higher vertex)
  std::vector<std::array<std::uint32_t, 3>> of_triangle;       // edge k joins vertices k and k+1
  std::vector<std::uint8_t> uses;                              // triangles per edge
};

SurfaceEdges surface_edges(const CombinatorialSurface& surface);

SurfaceTopology surface_topology(const CombinatorialSurface& surface, const SurfaceEdges& edges);

// Marks the components the samples do not support (SurfaceComponent::unsupported) as
// negligible, counts again, and measures the counted surface's far_area.
void drop_unsupported(SurfaceTopology& topology, const CombinatorialSurface& surface, const MlsSurface& mls,
                      unsigned threads = 0);

// Sums χ, genus and the count over the components that are not negligible.
void recount(SurfaceTopology& topology);

// One closed polygon of a level set: its points (where it crosses the surface's edges, in
// order around it), and the component of the surface it lies on.
struct LevelLoop {
  std::vector<Eigen::Vector3d> points;
  std::size_t component = 0;
  double length = 0.0;  // mm
};

// Triangles bucketed by height, so that a level set costs what it crosses.
class LevelSetIndex {
 public:
  // Holds references: the three must outlive it.
  LevelSetIndex(const CombinatorialSurface& surface, const SurfaceEdges& edges, const SurfaceTopology& topology,
                const HeightFunction& f);
  // The level set {f = z}: its closed polygons (a polygon reaching a boundary edge of an
  // open surface ends there and is left out).
  std::vector<LevelLoop> loops(double z) const;

 private:
  const CombinatorialSurface& surface_;
  const SurfaceEdges& edges_;
  std::vector<double> height_;  // f at each vertex
  double zmin_ = 0.0, bucket_ = 1.0;
  std::vector<std::vector<std::uint32_t>> buckets_;  // triangles whose height range meets each bucket
  const SurfaceTopology& topology_;
};

}  // namespace mlslice

namespace mlslice {

// The combinatorial surface with its topology and level-set index, built once per
// analysis (the level-set index refers to the other three, so it is held by pointer).
struct CombinatorialAnalysis {
  CombinatorialSurface surface;
  SurfaceEdges edges;
  SurfaceTopology topology;
  std::unique_ptr<LevelSetIndex> levels;
  // Heights (mm, along f) of the flat faces across f by the triangles, ascending:
  // kFlatFaceTriangles or more triangles of counted components lying flat at one height,
  // to within kFlatFaceTolerance h. The corners' value is the distance to the samples'
  // plane, linear across a flat face, so the vertices interpolated on it lie on it to
  // rounding (combinatorial_surface.hpp). The loops keep their fragments within h of these
  // (core/slicer.cpp, level_loops).
  std::vector<double> flat_heights;
  // The flat faces by the samples (kFaceSamples or more facing along ±f at one height, to
  // kFaceSampleTolerance h), and those of flat_heights with none of them within kFaceMatch
  // h; ascending. The recovery's flat-face rungs look for these (core/slicer.cpp,
  // past_flat_face). A face only a few cells across, such as a boss's top or a pocket's
  // floor, has too few flat triangles, and next to a face's edge their height can be off
  // it (measured on the corpus, clean, 100k points: the plate with bosses has 2 of its 10
  // faces by the triangles, the stairs 10 of its 11 treads and its bottom, one 0.015 mm
  // off, and the sign's bottom by the triangles lies 0.16 mm under its samples).
  std::vector<double> face_heights;
};

// A face: this many flat triangles at one height (a face of a few grid cells).
constexpr std::size_t kFlatFaceTriangles = 16;
// Flat: within this (in h). The vertices on a face lie on it to rounding (about 1e-15 of
// the coordinates); a curved or sloped patch differs by far more across a triangle.
constexpr double kFlatFaceTolerance = 1e-9;
// A face by its samples: this many (about 3 h² of face at the usual spacing of h/3) whose
// normals lie within 2.6° of ±f (|n·f| ≥ kFaceSampleNormal) and whose heights agree within
// kFaceSampleTolerance h. A sampled CAD face has its samples on it to rounding; noise
// spreads them (0.2 % of the diagonal: 0.3 mm), and then only the triangles say where a
// face is (none at that noise on the corpus). A face by the triangles within kFaceMatch h
// of one by the samples is that face.
constexpr std::size_t kFaceSamples = 30;
constexpr double kFaceSampleNormal = 0.999;
constexpr double kFaceSampleTolerance = 1e-6;
constexpr double kFaceMatch = 0.25;

std::shared_ptr<const CombinatorialAnalysis> analyse_combinatorial(const MlsSurface& surface, const HeightFunction& f,
                                                                   const CombinatorialOptions& options);

}  // namespace mlslice
