#include "io/cgal_kd_tree_index.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <numeric>

namespace mlslice {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<Point>::type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<Kernel>>;
using Tree = CGAL::Kd_tree<Traits>;
using Sphere = CGAL::Fuzzy_sphere<Traits>;

// Output iterator that appends keys to a vector of 32-bit indices (copy-assignable, as
// CGAL's search needs).
struct AppendIndex {
  std::vector<std::uint32_t>* out;
  AppendIndex& operator*() { return *this; }
  AppendIndex& operator++() { return *this; }
  AppendIndex operator++(int) { return *this; }
  AppendIndex& operator=(std::size_t i) {
    out->push_back(static_cast<std::uint32_t>(i));
    return *this;
  }
};
}  // namespace

struct CgalKdTreeIndex::Impl {
  std::vector<Point> points;
  std::vector<std::size_t> keys;
  std::unique_ptr<Tree> tree;
};

CgalKdTreeIndex::CgalKdTreeIndex(const std::vector<Eigen::Vector3d>& points) : impl_(std::make_unique<Impl>()) {
  impl_->points.reserve(points.size());
  for (const auto& p : points) impl_->points.emplace_back(p.x(), p.y(), p.z());
  impl_->keys.resize(points.size());
  std::iota(impl_->keys.begin(), impl_->keys.end(), std::size_t{0});
  const Traits traits(CGAL::make_property_map(impl_->points));
  impl_->tree = std::make_unique<Tree>(impl_->keys.begin(), impl_->keys.end(), Tree::Splitter(), traits);
  impl_->tree->build();  // built once here, so that concurrent queries only read
}

CgalKdTreeIndex::~CgalKdTreeIndex() = default;

void CgalKdTreeIndex::radius_search(const Eigen::Vector3d& centre, double radius,
                                    std::vector<std::uint32_t>& out) const {
  out.clear();
  const Sphere query(Point(centre.x(), centre.y(), centre.z()), radius, 0.0, impl_->tree->traits());
  impl_->tree->search(AppendIndex{&out}, query);
}

}  // namespace mlslice
