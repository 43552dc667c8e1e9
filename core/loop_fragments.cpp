#include "core/loop_fragments.hpp"

#include <Eigen/Geometry>
#include <cstddef>
#include <utility>

namespace mlslice {

namespace {

// The axis-aligned box of a loop's points.
Eigen::AlignedBox3d loop_box(const LevelLoop& l) {
  Eigen::AlignedBox3d b;
  for (const Eigen::Vector3d& p : l.points) b.extend(p);
  return b;
}

// Whether loops[i] has a point within `reach` (mm) of a longer loop; boxes first, so that a
// plane of many loops costs what the nearby pairs cost.
bool is_fragment(std::size_t i, const std::vector<LevelLoop>& loops, const std::vector<Eigen::AlignedBox3d>& boxes,
                 double reach) {
  const LevelLoop& small = loops[i];
  Eigen::AlignedBox3d near = boxes[i];
  near.min().array() -= reach;
  near.max().array() += reach;
  for (std::size_t j = 0; j < loops.size(); ++j) {
    if (j == i || loops[j].length <= small.length || !near.intersects(boxes[j])) continue;
    for (const Eigen::Vector3d& p : small.points)
      for (const Eigen::Vector3d& q : loops[j].points)
        if ((p - q).squaredNorm() < reach * reach) return true;
  }
  return false;
}

}  // namespace

void drop_fragments(std::vector<LevelLoop>& loops, double h, double cell) {
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(loops.size());
  for (const LevelLoop& l : loops) boxes.push_back(loop_box(l));
  std::vector<bool> fragment(loops.size(), false);
  for (std::size_t i = 0; i < loops.size(); ++i)
    fragment[i] = loops[i].length < kFragmentLength * h && is_fragment(i, loops, boxes, kFragmentReach * cell);
  std::vector<LevelLoop> kept;
  for (std::size_t i = 0; i < loops.size(); ++i)
    if (!fragment[i]) kept.push_back(std::move(loops[i]));
  loops = std::move(kept);
}

}  // namespace mlslice
