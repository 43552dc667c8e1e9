#include "toolpath/polygon_ops.hpp"

#include "toolpath/detail/clipper_convert.hpp"

namespace mlslice {

using namespace ClipperLib;
using detail::kClipperScale;

namespace {

ExPolygons execute(ClipType op, const Paths& subject, const Paths& clip, PolyFillType fill) {
  Clipper c;
  c.AddPaths(subject, ptSubject, true);
  if (!clip.empty()) c.AddPaths(clip, ptClip, true);
  PolyTree tree;
  c.Execute(op, tree, fill, fill);
  return detail::to_expolygons(tree);
}

}  // namespace

ExPolygons union_polygons(const std::vector<Polygon>& polygons, FillRule rule) {
  Paths paths;
  for (const Polygon& p : polygons)
    if (p.size() >= 3) paths.push_back(detail::to_path(p));
  return execute(ctUnion, paths, {}, rule == FillRule::NonZero ? pftNonZero : pftEvenOdd);
}

// Regions from toolpath/ are oriented (outer CCW, holes CW), so nonzero fill is exact.
ExPolygons union_regions(const ExPolygons& a) { return execute(ctUnion, detail::to_paths(a), {}, pftNonZero); }

ExPolygons intersection(const ExPolygons& a, const ExPolygons& b) {
  if (a.empty() || b.empty()) return {};
  return execute(ctIntersection, detail::to_paths(a), detail::to_paths(b), pftNonZero);
}

ExPolygons difference(const ExPolygons& a, const ExPolygons& b) {
  if (a.empty()) return {};
  if (b.empty()) return a;
  return execute(ctDifference, detail::to_paths(a), detail::to_paths(b), pftNonZero);
}

namespace {

ExPolygons clipper_offset(const ExPolygons& regions, double delta, ClipperLib::JoinType jt, double miter_limit,
                          double arc_tolerance) {
  if (regions.empty()) return {};
  ClipperOffset co(miter_limit, arc_tolerance * kClipperScale);
  co.AddPaths(detail::to_paths(regions), jt, etClosedPolygon);
  PolyTree tree;
  co.Execute(tree, delta * kClipperScale);
  return detail::to_expolygons(tree);
}

}  // namespace

ExPolygons offset(const ExPolygons& regions, double delta, JoinType join, double arc_tolerance) {
  const ClipperLib::JoinType jt = join == JoinType::Round ? jtRound : join == JoinType::Miter ? jtMiter : jtSquare;
  return clipper_offset(regions, delta, jt, kDefaultMiterLimit, arc_tolerance);
}

ExPolygons offset_miter(const ExPolygons& regions, double delta, double miter_limit) {
  return clipper_offset(regions, delta, jtMiter, miter_limit, 0.0);  // (no arcs: no arc tolerance)
}

ExPolygons opening(const ExPolygons& regions, double d) {
  return offset(offset(regions, -d, JoinType::Miter), d, JoinType::Miter);
}

std::vector<Polyline> clip_polylines(const std::vector<Polyline>& lines, const ExPolygons& regions) {
  if (lines.empty() || regions.empty()) return {};
  Clipper c;
  for (const Polyline& l : lines)
    if (l.size() >= 2) c.AddPath(detail::to_path(l), ptSubject, false);
  c.AddPaths(detail::to_paths(regions), ptClip, true);
  PolyTree tree;
  c.Execute(ctIntersection, tree, pftNonZero, pftNonZero);
  Paths open;
  OpenPathsFromPolyTree(tree, open);
  std::vector<Polyline> out;
  for (const Path& p : open)
    if (p.size() >= 2) out.push_back(detail::to_polygon(p));
  return out;
}

ExPolygons simplify(const ExPolygons& regions, double distance) {
  Paths paths = detail::to_paths(regions);
  CleanPolygons(paths, distance * kClipperScale);
  return execute(ctUnion, paths, {}, pftNonZero);
}

}  // namespace mlslice
