#include "core/combinatorial_surface.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/parallel_for.hpp"
#include "core/winding_number.hpp"

namespace mlslice {

namespace {

// Grid points are packed as i | j << 21 | k << 42 (2 million cells per axis).
using Key = std::uint64_t;
constexpr int kBits = 21;
constexpr Key kAxisMask = (Key{1} << kBits) - 1;
constexpr long kAxisCells = static_cast<long>(kAxisMask) - 2;

Key key_of(long i, long j, long k) {
  return static_cast<Key>(i) | static_cast<Key>(j) << kBits | static_cast<Key>(k) << (2 * kBits);
}
std::array<long, 3> unkey(Key key) {
  return {static_cast<long>(key & kAxisMask), static_cast<long>(key >> kBits & kAxisMask),
          static_cast<long>(key >> (2 * kBits) & kAxisMask)};
}
Key shifted(Key key, int axis, int by) {
  std::array<long, 3> ijk = unkey(key);
  ijk[static_cast<std::size_t>(axis)] += by;
  return key_of(ijk[0], ijk[1], ijk[2]);
}
// Corner c (bit 0: +x, bit 1: +y, bit 2: +z) of the cube whose lowest corner is `cube`.
Key corner_of(Key cube, int c) {
  return cube + (c & 1 ? Key{1} : 0) + (c & 2 ? Key{1} << kBits : 0) + (c & 4 ? Key{1} << (2 * kBits) : 0);
}

// Where g is trusted for the sign: within half an h of the weighted-centroid plane, g has
// the sign of the distance (f(d) = 2d(1 − d²/h²) keeps its sign for |d| < h).
constexpr double kSignBandFactor = 0.5;
// Both g and the centroid-plane distance only where the normals in reach agree,
// |Σ θ_i v_i| / Σ θ_i at least this: in a hole narrower than the kernel the wall's normals
// point every way and cancel, the centroid lies on the hole's axis and neither has a
// meaningful sign (measured on the corpus plate's 5 mm holes at h = 1.26 mm: 21 closed
// bubbles without this test). There the nearest samples' tangent planes tell the side.
constexpr double kAgreementFloor = 0.5;
// The least magnitude of a corner's value (relative to h) where g's sign overrides the
// centroid-plane distance: a smaller one puts vertices onto the corner itself and leaves
// zero-area triangles (measured: closed slivers of area 1e-4 mm² on the noisy double torus).
constexpr double kValueFloor = 0.01;
// The value (relative to h) of a corner whose side is the winding number's against the
// MLS rule's sign: as small as kValueFloor allows, so the vertices on its edges lie next to
// it and the surface leaves the MLS zero set only as far as the corner requires. With the
// MLS rule's own magnitude there (the distance to a centroid plane that no longer bounds
// the part: past a rounded sharp edge, 0.3 h and more) the vertices along sharp edges
// zigzagged and planes near them crossed spurious loops (docs/morse-analysis.md, step 2).
constexpr double kSideOnlyValue = kValueFloor;
// The grid origin is moved off the bounding box by these fractions of a cell, so that the
// axis-aligned flat faces CAD parts have at their bounding box never lie on a grid plane.
constexpr double kOriginShift[3] = {0.38196601, 0.29289322, 0.20710678};

// Corners farther than this many h outside the samples' bounding box are outside the
// part whatever the samples say. The MLS zero set lies within about h of the samples, but
// past a feature thinner than the spacing (a blade's edge with no sample on its end face)
// the tangent planes of both its sides call every point between their planes inside, and
// the band followed that "inside" off the grid, leaving the surface open (measured: 12
// boundary edges 2.8 mm beyond the corpus heat sink's blade tip). The box closes it.
constexpr double kOutsideBoxFactor = 1.5;

struct Grid {
  Eigen::Vector3d origin;
  double cell = 1.0;
  Eigen::Vector3d box_min, box_max;  // the samples' box grown by kOutsideBoxFactor h
  Eigen::Vector3d at(Key key) const {
    const std::array<long, 3> ijk = unkey(key);
    return origin + cell * Eigen::Vector3d(static_cast<double>(ijk[0]), static_cast<double>(ijk[1]),
                                           static_cast<double>(ijk[2]));
  }
  bool cube_index(const Eigen::Vector3d& p, std::array<long, 3>& ijk) const {
    for (int a = 0; a < 3; ++a) {
      ijk[static_cast<std::size_t>(a)] = static_cast<long>(std::floor((p(a) - origin(a)) / cell));
      if (ijk[static_cast<std::size_t>(a)] < 1 || ijk[static_cast<std::size_t>(a)] > kAxisCells) return false;
    }
    return true;
  }
};

// The mean signed distance to the tangent planes of the kNearestPlanes nearest samples.
// One nearest sample is not enough: under a part's bottom face, next to a convex edge,
// the nearest sample may be on the side face, whose plane the point lies behind
// (measured: a spurious sheet 1.6 mm under the corpus's 16-part file, reaching the grid's
// edge); the bottom face's samples, as near, outvote it by their distance.
constexpr std::size_t kNearestPlanes = 8;
double nearest_planes_side(const PointCloud& cloud, std::vector<std::uint32_t>& near, const Eigen::Vector3d& x) {
  const std::size_t k = std::min(kNearestPlanes, near.size());
  if (k == 0) return 0.0;
  auto closer = [&](std::uint32_t a, std::uint32_t b) {
    return (x - cloud.points[a]).squaredNorm() < (x - cloud.points[b]).squaredNorm();
  };
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end(), closer);
  double side = 0.0;
  for (std::size_t i = 0; i < k; ++i) side += cloud.normals[near[i]].dot(x - cloud.points[near[i]]);
  return side / static_cast<double>(k);
}

// The signed value at a corner (negative inside): the MLS rule's, on the winding number's
// side when one is given; see the header.
double corner_value(const MlsSurface& surface, const Eigen::Vector3d& x, const WindingNumber* winding) {
  thread_local std::vector<std::uint32_t> near;
  surface.neighbours(x, near);
  const PointCloud& cloud = surface.cloud();
  const double h = surface.h();
  // Far from every sample (deep inside a solid, or far outside): the nearest samples, found
  // with a wider search, tell the side.
  for (double reach = 2.0; near.empty() && reach <= 64.0; reach *= 2.0)
    surface.index().radius_search(x, reach * surface.kernel().cutoff(), near);
  const MlsSample e = evaluate_mls<double>(x, near, cloud.points, cloud.normals, surface.kernel(), MlsOrder::Value);
  double value = 0.0;
  if (e.status == MlsStatus::Ok && e.weight_sum > 0 && e.normal_sum >= kAgreementFloor * e.weight_sum) {
    const double d = (x - e.centroid).dot(e.n);
    value = d;
    // In the band the sign is g's; the magnitude stays the centroid-plane distance, which
    // is linear across a flat face, so the interpolated vertices lie on the face itself
    // (with g / Σ θ, cubic in d, they wandered by 0.01 h about it and a plane 0.03 h above
    // a face cut dozens of spurious loops: the corpus plate's first and last layers).
    // Where the two disagree in sign (the band between g's zero set and the centroid
    // plane's, on curved parts) the magnitude |d| is kept with g's sign, at least
    // kValueFloor h so that no vertex collapses onto a corner.
    if (std::abs(d) < kSignBandFactor * h && (e.g < 0) != (d < 0))
      value = std::copysign(std::max(std::abs(d), kValueFloor * h), e.g);
  } else {
    value = nearest_planes_side(cloud, near, x);
  }
  if (winding != nullptr && (winding->at(x) > 0.5) != (value < 0.0))
    value = std::copysign(kSideOnlyValue * h, value < 0.0 ? 1.0 : -1.0);  // the winding number's side
  return value == 0.0 ? h : value;  // exactly zero counts as outside
}

// Grid keys to dense indices: an open-addressing hash table with linear probing (in perf
// on the chamfered block, binary searches in sorted key tables had been the largest cost
// after the MLS evaluations).
class KeyIndex {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::uint32_t find(Key key) const {
    if (slots_.empty()) return kNone;
    for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i] == kEmpty) return kNone;
      if (slots_[i] == key) return index_[i];
    }
  }
  // The key's index, and whether it was new (then its index is size() - 1).
  std::pair<std::uint32_t, bool> insert(Key key) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i] == key) return {index_[i], false};
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        index_[i] = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        return {index_[i], true};
      }
    }
  }
  std::size_t size() const { return keys_.size(); }
  Key key(std::uint32_t i) const { return keys_[i]; }

 private:
  static constexpr Key kEmpty = ~Key{0};
  static std::size_t hash(Key k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void grow() {
    const std::size_t capacity = std::max<std::size_t>(1024, 2 * slots_.size());
    slots_.assign(capacity, kEmpty);
    index_.assign(capacity, 0);
    mask_ = capacity - 1;
    for (std::uint32_t i = 0; i < keys_.size(); ++i) {
      std::size_t j = hash(keys_[i]) & mask_;
      while (slots_[j] != kEmpty) j = (j + 1) & mask_;
      slots_[j] = keys_[i];
      index_[j] = i;
    }
  }
  std::vector<Key> slots_;
  std::vector<std::uint32_t> index_;
  std::vector<Key> keys_;
  std::size_t mask_ = 0;
};

struct Corners {
  KeyIndex index;
  std::vector<double> values;  // by index
  double value(Key key) const { return values[index.find(key)]; }
  bool inside(Key key) const { return value(key) < 0.0; }
};

// Every cube holding a sample (the zero set passes within about a cell of each sample;
// the closure below follows it from there).
std::vector<Key> seed_cubes(const PointCloud& cloud, const Grid& grid) {
  std::vector<Key> cubes;
  cubes.reserve(cloud.size());
  for (const Eigen::Vector3d& p : cloud.points) {
    std::array<long, 3> c{};
    if (grid.cube_index(p, c)) cubes.push_back(key_of(c[0], c[1], c[2]));
  }
  std::sort(cubes.begin(), cubes.end());
  cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
  return cubes;
}

// Evaluates the corners of `cubes` not yet in `corners`.
void evaluate_new_corners(const MlsSurface& surface, const Grid& grid, const std::vector<Key>& cubes, Corners& corners,
                          const WindingNumber* winding, unsigned threads) {
  const std::size_t first = corners.index.size();
  for (Key cube : cubes)
    for (int c = 0; c < 8; ++c) corners.index.insert(corner_of(cube, c));
  corners.values.resize(corners.index.size());
  parallel_for(corners.index.size() - first, threads, [&](std::size_t i) {
    const auto k = static_cast<std::uint32_t>(first + i);
    const Eigen::Vector3d x = grid.at(corners.index.key(k));
    const bool beyond = (x.array() < grid.box_min.array()).any() || (x.array() > grid.box_max.array()).any();
    corners.values[k] = beyond ? surface.h() : corner_value(surface, x, winding);
  });
}

// The four corners of face (axis, side) of a cube, as corner numbers.
std::array<int, 4> face_corners(int axis, int side) {
  std::array<int, 4> out{};
  int n = 0;
  for (int c = 0; c < 8; ++c)
    if (((c >> axis) & 1) == side) out[static_cast<std::size_t>(n++)] = c;
  return out;
}

// Runs body(i, out) for i in [0, n) on `threads` workers, each appending to its own
// vector, and joins them in index order (the same result for any thread count).
template <class T, class Body>
std::vector<T> gather(std::size_t n, unsigned threads, Body body) {
  const unsigned workers = std::max(1u, resolve_threads(threads));
  std::vector<std::vector<T>> found(workers);
  parallel_for(workers, workers, [&](std::size_t w) {
    for (std::size_t i = n * w / workers, end = n * (w + 1) / workers; i < end; ++i) body(i, found[w]);
  });
  std::vector<T> out;
  for (auto& f : found) out.insert(out.end(), f.begin(), f.end());
  return out;
}

// Cubes across every face the zero set crosses, missing from the band.
std::vector<Key> missing_neighbours(const std::vector<Key>& cubes, const KeyIndex& band, const Corners& corners,
                                    unsigned threads) {
  return gather<Key>(cubes.size(), threads, [&](std::size_t i, std::vector<Key>& found) {
    bool in[8];
    for (int c = 0; c < 8; ++c) in[c] = corners.inside(corner_of(cubes[i], c));
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const std::array<int, 4> f = face_corners(axis, side);
        if (in[f[0]] == in[f[1]] && in[f[0]] == in[f[2]] && in[f[0]] == in[f[3]]) continue;
        const long at = unkey(cubes[i])[static_cast<std::size_t>(axis)] + (side ? 1 : -1);
        if (at < 0 || at > kAxisCells) continue;  // off the grid (not reached: the grown box is outside)
        const Key next = shifted(cubes[i], axis, side ? 1 : -1);
        if (band.find(next) == KeyIndex::kNone) found.push_back(next);
      }
  });
}

using GridEdge = std::pair<Key, Key>;  // (lower key, higher key)
using EdgeTriangle = std::array<GridEdge, 3>;

GridEdge edge(Key a, Key b) { return a < b ? GridEdge{a, b} : GridEdge{b, a}; }

// Kuhn's triangulation of the unit cube: for each order (p0, p1, p2) of the axes the
// tetrahedron 0, e_p0, e_p0 + e_p1, (1, 1, 1). Neighbouring cubes cut their shared face
// along the same diagonal, so the tetrahedra fit across faces.
constexpr int kKuhn[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

// The zero set of the linear interpolant in one tetrahedron: one triangle (one corner on
// its own side) or two (two and two).
void march_tetrahedron(const Key (&v)[4], const bool (&in)[4], std::vector<EdgeTriangle>& out) {
  int inside[4], outside[4], ni = 0, no = 0;
  for (int i = 0; i < 4; ++i) (in[i] ? inside[ni++] : outside[no++]) = i;
  if (ni == 0 || no == 0) return;
  if (ni == 1 || no == 1) {
    const int lone = ni == 1 ? inside[0] : outside[0];
    const int* rest = ni == 1 ? outside : inside;
    out.push_back({edge(v[lone], v[rest[0]]), edge(v[lone], v[rest[1]]), edge(v[lone], v[rest[2]])});
    return;
  }
  const int a = inside[0], b = inside[1], c = outside[0], d = outside[1];
  // The quad ac, ad, bd, bc, cut along ac-bd.
  out.push_back({edge(v[a], v[c]), edge(v[a], v[d]), edge(v[b], v[d])});
  out.push_back({edge(v[a], v[c]), edge(v[b], v[d]), edge(v[b], v[c])});
}

std::vector<EdgeTriangle> march_cubes(const std::vector<Key>& cubes, const Corners& corners, unsigned threads) {
  return gather<EdgeTriangle>(cubes.size(), threads, [&](std::size_t i, std::vector<EdgeTriangle>& found) {
    Key key[8];
    bool in[8];
    for (int c = 0; c < 8; ++c) {
      key[c] = corner_of(cubes[i], c);
      in[c] = corners.inside(key[c]);
    }
    if (std::all_of(in, in + 8, [&](bool b) { return b == in[0]; })) return;
    for (const auto& t : kKuhn) {
      const Key v[4] = {key[t[0]], key[t[1]], key[t[2]], key[t[3]]};
      const bool s[4] = {in[t[0]], in[t[1]], in[t[2]], in[t[3]]};
      march_tetrahedron(v, s, found);
    }
  });
}

// One vertex per crossed grid edge, where the linear interpolant of the corner values
// vanishes; triangles renumbered onto them.
void index_vertices(const std::vector<EdgeTriangle>& tris, const Grid& grid, const Corners& corners,
                    CombinatorialSurface& out) {
  std::vector<GridEdge> edges;
  edges.reserve(tris.size() * 3);
  for (const EdgeTriangle& t : tris) edges.insert(edges.end(), t.begin(), t.end());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  out.vertices.resize(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const double va = corners.value(edges[i].first), vb = corners.value(edges[i].second);
    const double t = std::clamp(va / (va - vb), 0.0, 1.0);
    const Eigen::Vector3d a = grid.at(edges[i].first), b = grid.at(edges[i].second);
    out.vertices[i] = a + t * (b - a);
  }
  out.triangles.resize(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k)
      out.triangles[i][static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(
          std::lower_bound(edges.begin(), edges.end(), tris[i][static_cast<std::size_t>(k)]) - edges.begin());
}

}  // namespace

CombinatorialSurface build_combinatorial_surface(const MlsSurface& surface, const CombinatorialOptions& options) {
  CombinatorialSurface out;
  const PointCloud& cloud = surface.cloud();
  if (cloud.size() == 0) return out;
  Grid grid;
  grid.cell = options.cell_factor * surface.h();
  out.cell = grid.cell;
  out.h = surface.h();
  const BoundingBox box = bounding_box(cloud.points);
  grid.box_min = box.min - Eigen::Vector3d::Constant(kOutsideBoxFactor * surface.h());
  grid.box_max = box.max + Eigen::Vector3d::Constant(kOutsideBoxFactor * surface.h());
  // Two corners of margin below the grown box: the grid's lowest faces are all outside.
  for (int a = 0; a < 3; ++a) grid.origin(a) = grid.box_min(a) - (1.0 + kOriginShift[a]) * grid.cell;
  if (((box.max - grid.origin) / grid.cell).maxCoeff() > static_cast<double>(kAxisCells) - 4.0) {
    out.status = CombinatorialStatus::TooLarge;
    return out;
  }
  // The band: cubes about the samples, grown until every face the zero set crosses has
  // both its cubes (then the triangles close up into a surface without boundary). Each
  // round looks only at the cubes the last one added.
  std::unique_ptr<WindingNumber> winding;
  if (options.side == CornerSide::WindingNumber && cloud.has_normals()) {
    winding =
        std::make_unique<WindingNumber>(cloud, sample_areas(cloud, surface.index(), surface.h(), options.threads));
    out.side = CornerSide::WindingNumber;
  }
  std::vector<Key> cubes = seed_cubes(cloud, grid);
  KeyIndex band;
  for (Key c : cubes) band.insert(c);
  Corners corners;
  std::vector<Key> frontier = cubes;
  while (!frontier.empty()) {
    if (cubes.size() > options.max_cubes) {
      out.status = CombinatorialStatus::TooLarge;
      return out;
    }
    evaluate_new_corners(surface, grid, frontier, corners, winding.get(), options.threads);
    std::vector<Key> next;
    for (Key k : missing_neighbours(frontier, band, corners, options.threads))
      if (band.insert(k).second) next.push_back(k);
    cubes.insert(cubes.end(), next.begin(), next.end());
    frontier = std::move(next);
  }
  out.cubes = cubes.size();
  out.corners = corners.index.size();
  index_vertices(march_cubes(cubes, corners, options.threads), grid, corners, out);
  return out;
}

}  // namespace mlslice
