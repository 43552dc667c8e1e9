#include "toolpath/infill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "toolpath/infill_cubic.hpp"
#include "toolpath/infill_gyroid.hpp"
#include "toolpath/polygon_ops.hpp"

namespace mlslice {

FillPattern parse_fill_pattern(const std::string& name) {
  if (name == "rectilinear") return FillPattern::Rectilinear;
  if (name == "grid") return FillPattern::Grid;
  if (name == "concentric") return FillPattern::Concentric;
  if (name == "gyroid") return FillPattern::Gyroid;
  if (name == "cubic") return FillPattern::Cubic;
  throw std::invalid_argument("unknown fill pattern '" + name +
                              "', expected rectilinear, grid, concentric, gyroid or cubic");
}

const char* to_string(FillPattern p) {
  switch (p) {
    case FillPattern::Rectilinear:
      return "rectilinear";
    case FillPattern::Grid:
      return "grid";
    case FillPattern::Concentric:
      return "concentric";
    case FillPattern::Gyroid:
      return "gyroid";
    case FillPattern::Cubic:
      return "cubic";
  }
  return "?";
}

std::vector<Polyline> parallel_lines(const ExPolygons& area, double spacing, double angle_deg, double offset) {
  if (area.empty() || !(spacing > 0)) return {};
  const double a = angle_deg * 3.14159265358979323846 / 180.0;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), nrm(-std::sin(a), std::cos(a));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, alo = lo, ahi = -lo;
  for (const ExPolygon& e : area)
    for (const auto& p : e.outer) {
      lo = std::min(lo, p.dot(nrm));
      hi = std::max(hi, p.dot(nrm));
      alo = std::min(alo, p.dot(dir));
      ahi = std::max(ahi, p.dot(dir));
    }
  // The index of the line at distance s along the normal: s = (k + 1/2) spacing + offset.
  auto line_index = [&](double s) { return static_cast<long>(std::floor((s - offset) / spacing)); };
  std::vector<Polyline> lines;
  // Lines on a grid fixed to the bed, so that layers line up.
  for (long k = line_index(lo) - 1; (static_cast<double>(k) + 0.5) * spacing + offset <= hi; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * spacing + offset;
    if (s < lo) continue;
    const Eigen::Vector2d p0 = s * nrm + (alo - 1.0) * dir, p1 = s * nrm + (ahi + 1.0) * dir;
    lines.push_back({(k % 2 == 0) ? p0 : p1, (k % 2 == 0) ? p1 : p0});
  }
  std::vector<Polyline> clipped = clip_polylines(lines, area);
  // Clipper returns pieces in no particular order: sort by line, then along it.
  std::sort(clipped.begin(), clipped.end(), [&](const Polyline& u, const Polyline& v) {
    const long ku = line_index(u.front().dot(nrm)), kv = line_index(v.front().dot(nrm));
    if (ku != kv) return ku < kv;
    return std::min(u.front().dot(dir), u.back().dot(dir)) < std::min(v.front().dot(dir), v.back().dot(dir));
  });
  return clipped;
}

namespace {

double orient(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}

}  // namespace

bool segment_inside(const ExPolygons& area, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d mid = 0.5 * (a + b);
  if (!contains(area, mid)) {
    // On the boundary (a connector along the clip region's edge) counts as inside.
    double nearest = INFINITY;
    for (const Polygon& poly : boundaries(area))
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Eigen::Vector2d c = poly[i], e = poly[(i + 1) % poly.size()] - c;
        const double t = e.squaredNorm() > 0 ? std::clamp((mid - c).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (c + t * e - mid).norm());
      }
    if (nearest > 1e-6) return false;
  }
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (const Polygon& poly : boundaries(area))
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& c = poly[i];
      const Eigen::Vector2d& d = poly[(i + 1) % poly.size()];
      if (std::max(c.x(), d.x()) < lo.x() || std::min(c.x(), d.x()) > hi.x() || std::max(c.y(), d.y()) < lo.y() ||
          std::min(c.y(), d.y()) > hi.y())
        continue;
      if (segments_cross(a, b, c, d)) return false;
    }
  return true;
}

std::vector<Polyline> connect_lines(std::vector<Polyline> lines, const ExPolygons& area, double max_gap, double slack) {
  const ExPolygons reach = slack > 0 ? offset(area, slack) : area;
  std::vector<Polyline> out;
  std::vector<bool> used(lines.size(), false);
  for (std::size_t start = 0; start < lines.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    Polyline chain = lines[start];
    for (;;) {
      // The nearest free line end within max_gap whose connector stays inside.
      std::size_t best = lines.size();
      bool reverse = false;
      double best_d = max_gap;
      for (std::size_t j = start + 1; j < lines.size(); ++j) {
        if (used[j]) continue;
        const double d0 = (lines[j].front() - chain.back()).norm(), d1 = (lines[j].back() - chain.back()).norm();
        if (d0 < best_d) best_d = d0, best = j, reverse = false;
        if (d1 < best_d) best_d = d1, best = j, reverse = true;
      }
      if (best == lines.size()) break;
      Polyline next = lines[best];
      if (reverse) std::reverse(next.begin(), next.end());
      if (!segment_inside(reach, chain.back(), next.front())) break;
      used[best] = true;
      chain.insert(chain.end(), next.begin(), next.end());
    }
    out.push_back(std::move(chain));
  }
  return out;
}

namespace {

// Lines one direction per layer, turning 90° every layer.
std::vector<Polyline> rectilinear_fill(const ExPolygons& area, const InfillParams& p, double density) {
  const double spacing = p.spacing / density;
  const double angle = p.angle_deg + (p.layer % 2 ? 90.0 : 0.0);
  auto lines = parallel_lines(area, spacing, angle);
  return p.connect ? connect_lines(std::move(lines), area, kConnectorGap * spacing, kConnectorSlack * p.spacing)
                   : lines;
}

// Both directions on every layer at twice the spacing: the same material per area.
std::vector<Polyline> grid_fill(const ExPolygons& area, const InfillParams& p, double density) {
  const double spacing = 2.0 * p.spacing / density;
  std::vector<Polyline> out;
  for (double angle : {p.angle_deg, p.angle_deg + 90.0}) {
    auto lines = parallel_lines(area, spacing, angle);
    auto joined =
        p.connect ? connect_lines(std::move(lines), area, kConnectorGap * spacing, kConnectorSlack * p.spacing) : lines;
    out.insert(out.end(), joined.begin(), joined.end());
  }
  return out;
}

// Closed loops inward from the boundary, `spacing / density` apart.
std::vector<Polyline> concentric_fill(const ExPolygons& area, const InfillParams& p, double density) {
  const double spacing = p.spacing / density;
  std::vector<Polyline> out;
  ExPolygons ring = offset(area, 0.0);
  for (int guard = 0; !ring.empty() && guard < 100000; ++guard) {
    for (const Polygon& b : boundaries(ring)) {
      Polyline loop = b;
      loop.push_back(b.front());
      out.push_back(std::move(loop));
    }
    ring = offset(ring, -spacing, JoinType::Miter);
  }
  return out;
}

}  // namespace

std::vector<Polyline> fill_region(const ExPolygons& area, const InfillParams& p) {
  if (area.empty() || !(p.density > 0)) return {};
  const double density = std::min(p.density, 1.0);
  switch (p.pattern) {
    case FillPattern::Rectilinear:
      return rectilinear_fill(area, p, density);
    case FillPattern::Grid:
      return grid_fill(area, p, density);
    case FillPattern::Concentric:
      return concentric_fill(area, p, density);
    case FillPattern::Gyroid:
      return gyroid_fill(area, p);
    case FillPattern::Cubic:
      return cubic_fill(area, p);
  }
  return {};
}

}  // namespace mlslice
