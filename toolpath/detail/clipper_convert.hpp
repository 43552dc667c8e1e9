#pragma once
// Private to toolpath/'s .cpp files: conversion between mm and Clipper's integer
// coordinates (1 unit = 1 nm, so a 200 mm bed uses 2e8 of Clipper's ±4.6e18 range).
#include <polyclipping/clipper.hpp>

#include "toolpath/polygon_set.hpp"

namespace mlslice::detail {

constexpr double kClipperScale = 1e6;  // units per mm

inline ClipperLib::IntPoint to_int(const Eigen::Vector2d& p) {
  return {static_cast<ClipperLib::cInt>(std::llround(p.x() * kClipperScale)),
          static_cast<ClipperLib::cInt>(std::llround(p.y() * kClipperScale))};
}

inline Eigen::Vector2d to_mm(const ClipperLib::IntPoint& p) {
  return {static_cast<double>(p.X) / kClipperScale, static_cast<double>(p.Y) / kClipperScale};
}

inline ClipperLib::Path to_path(const std::vector<Eigen::Vector2d>& poly) {
  ClipperLib::Path out;
  out.reserve(poly.size());
  for (const auto& p : poly) out.push_back(to_int(p));
  return out;
}

inline std::vector<Eigen::Vector2d> to_polygon(const ClipperLib::Path& path) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(path.size());
  for (const auto& p : path) out.push_back(to_mm(p));
  return out;
}

inline ClipperLib::Paths to_paths(const ExPolygons& ps) {
  ClipperLib::Paths out;
  for (const ExPolygon& p : ps) {
    out.push_back(to_path(p.outer));
    for (const Polygon& h : p.holes) out.push_back(to_path(h));
  }
  return out;
}

// Outer boundaries (counter-clockwise) with their holes (clockwise) from a PolyTree.
inline ExPolygons to_expolygons(const ClipperLib::PolyTree& tree) {
  ExPolygons out;
  // Outer nodes are the non-hole nodes at any depth (islands inside holes are outers too).
  std::vector<const ClipperLib::PolyNode*> stack(tree.Childs.begin(), tree.Childs.end());
  while (!stack.empty()) {
    const ClipperLib::PolyNode* n = stack.back();
    stack.pop_back();
    if (n->IsHole()) continue;
    ExPolygon e;
    ClipperLib::Path outer = n->Contour;
    if (!ClipperLib::Orientation(outer)) ClipperLib::ReversePath(outer);
    e.outer = to_polygon(outer);
    for (const ClipperLib::PolyNode* h : n->Childs) {
      ClipperLib::Path hole = h->Contour;
      if (ClipperLib::Orientation(hole)) ClipperLib::ReversePath(hole);
      e.holes.push_back(to_polygon(hole));
      for (const ClipperLib::PolyNode* island : h->Childs) stack.push_back(island);
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace mlslice::detail
