#include "toolpath/vertical_shells.hpp"

#include "toolpath/polygon_ops.hpp"
#include "toolpath/solid_layers.hpp"

namespace mlslice {

namespace {

// PrusaSlicer's reach of a neighbour's top or bottom surface, and the width below which a
// new solid part is dropped, in solid infill spacings (its min_perimeter_infill_spacing).
constexpr double kShellSpacings = 1.05;
// PrusaSlicer's opening of the new solid parts: shrunk by half the spacing above, grown back
// by 0.8 of it, so that the solid infill overlaps the sparse infill next to it.
constexpr double kShellShrink = 0.5, kShellGrow = 0.8;

ExPolygons united(ExPolygons a, const ExPolygons& b) {
  a.insert(a.end(), b.begin(), b.end());
  return union_regions(a);
}

// The exposed top (up) or bottom of layer k: everything at the ends of the part.
ExPolygons exposed(const std::vector<ShellLayer>& layers, int k, bool up, double width) {
  const int n = static_cast<int>(layers.size()), j = up ? k + 1 : k - 1;
  const ExPolygons& r = layers[static_cast<std::size_t>(k)].region;
  if (j < 0 || j >= n) return r;
  return exposed_surface(r, layers[static_cast<std::size_t>(j)].region, width);
}

// The new solid part of layer k's internal infill `internal` from its neighbours.
ExPolygons shell_of(const std::vector<ShellLayer>& layers, const ExPolygons& internal, int k, int top, int bottom,
                    double width) {
  const int n = static_cast<int>(layers.size());
  const double reach = kShellSpacings * layers[static_cast<std::size_t>(k)].spacing;
  ExPolygons holes = layers[static_cast<std::size_t>(k)].fill, surfaces;
  // A neighbour's surface reaches by its own spacing (PrusaSlicer grows it once, per layer).
  auto visit = [&](int j, bool up) {
    const ShellLayer& l = layers[static_cast<std::size_t>(j)];
    holes = intersection(holes, l.fill);
    surfaces = united(surfaces, offset(exposed(layers, j, up, width), kShellSpacings * l.spacing, JoinType::Miter));
  };
  for (int j = k + 1; j < n && j < k + top; ++j) visit(j, true);
  for (int j = k - 1; j >= 0 && j > k - bottom; --j) visit(j, false);
  const ExPolygons shell = united(intersection(surfaces, internal), difference(internal, holes));
  if (shell.empty()) return {};
  const ExPolygons opened =
      offset(offset(shell, -kShellShrink * reach, JoinType::Square), kShellGrow * reach, JoinType::Square);
  return intersection(opened, internal);
}

}  // namespace

std::vector<ExPolygons> vertical_shells(const std::vector<ShellLayer>& layers, int top, int bottom, double width) {
  const int n = static_cast<int>(layers.size());
  std::vector<ExPolygons> out(layers.size());
  for (int k = 0; k < n; ++k) {
    const ShellLayer& l = layers[static_cast<std::size_t>(k)];
    if (l.fill.empty()) continue;
    ExPolygons own;
    if (top > 0) own = exposed(layers, k, true, width);
    if (bottom > 0) own = united(own, exposed(layers, k, false, width));
    const ExPolygons mine = intersection(l.fill, own);
    const ExPolygons internal = difference(l.fill, mine);
    out[static_cast<std::size_t>(k)] = united(mine, shell_of(layers, internal, k, top, bottom, width));
  }
  return out;
}

}  // namespace mlslice
