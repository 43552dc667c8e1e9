#include "toolpath/hatching.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/random.hpp"
#include "toolpath/infill.hpp"
#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d direction(double angle_deg) {
  const double a = angle_deg * kPi / 180.0;
  return {std::cos(a), std::sin(a)};
}

// Lines at `angle` clipped to `area`, meander-ordered: scanlines in turn, every other one
// run backwards, so that each vector starts next to where the last one ended.
std::vector<HatchSegment> meander(const ExPolygons& area, double spacing, double angle) {
  const Eigen::Vector2d d = direction(angle), nrm(-d.y(), d.x());
  std::map<long, std::vector<HatchSegment>> rows;
  for (const Polyline& p : parallel_lines(area, spacing, angle)) {
    if (p.size() < 2) continue;
    HatchSegment s{p.front(), p.back()};
    if ((s[1] - s[0]).dot(d) < 0) std::swap(s[0], s[1]);
    rows[std::lround(s[0].dot(nrm) / spacing - 0.5)].push_back(s);
  }
  std::vector<HatchSegment> out;
  bool forward = true;
  for (auto& [row, segs] : rows) {
    std::sort(segs.begin(), segs.end(),
              [&](const HatchSegment& a, const HatchSegment& b) { return a[0].dot(d) < b[0].dot(d); });
    if (!forward) {
      std::reverse(segs.begin(), segs.end());
      for (HatchSegment& s : segs) std::swap(s[0], s[1]);
    }
    out.insert(out.end(), segs.begin(), segs.end());
    forward = !forward;
  }
  return out;
}

Polygon rectangle(const Eigen::Vector2d& o, const Eigen::Vector2d& u, const Eigen::Vector2d& v, double a0, double a1,
                  double b0, double b1) {
  return {o + a0 * u + b0 * v, o + a1 * u + b0 * v, o + a1 * u + b1 * v, o + a0 * u + b1 * v};
}

}  // namespace

HatchPattern parse_hatch_pattern(const std::string& name) {
  if (name == "lines") return HatchPattern::Lines;
  if (name == "stripes") return HatchPattern::Stripes;
  if (name == "checkerboard") return HatchPattern::Checkerboard;
  throw std::invalid_argument("unknown hatch pattern '" + name + "', expected lines, stripes or checkerboard");
}

double hatch_angle_of_layer(const HatchSettings& s, int layer) {
  const double a = std::fmod(s.hatch_angle + layer * s.hatch_rotation, 180.0);
  return a < 0 ? a + 180.0 : a;
}

ExPolygons hatch_area(const ExPolygons& region, const HatchSettings& s) {
  const double inset = s.contour_offset + s.contours * s.contour_spacing + s.hatch_offset;
  return inset != 0.0 ? offset(region, -inset, JoinType::Miter) : region;
}

std::vector<HatchCell> hatch_cells(const ExPolygons& area, double angle, const HatchSettings& s) {
  std::vector<HatchCell> cells;
  if (area.empty()) return cells;
  const Eigen::Vector2d u = direction(angle), v(-u.y(), u.x());
  double ulo = INFINITY, uhi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
  for (const ExPolygon& e : area)
    for (const auto& p : e.outer) {
      ulo = std::min(ulo, p.dot(u)), uhi = std::max(uhi, p.dot(u));
      vlo = std::min(vlo, p.dot(v)), vhi = std::max(vhi, p.dot(v));
    }
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // cells fixed to the bed
  if (s.pattern == HatchPattern::Stripes) {
    const double w = s.stripe_width, g = 0.5 * s.stripe_overlap;
    for (long j = static_cast<long>(std::floor(ulo / w)); j * w < uhi; ++j) {
      const double a0 = j * w - g, a1 = (j + 1) * w + g;
      ExPolygons c = intersection(area, {{rectangle(origin, u, v, a0, a1, vlo - 1, vhi + 1), {}}});
      if (!c.empty()) cells.push_back({std::move(c), angle});
    }
  } else if (s.pattern == HatchPattern::Checkerboard) {
    const double w = s.island_size, g = 0.5 * s.island_overlap;
    for (long i = static_cast<long>(std::floor(ulo / w)); i * w < uhi; ++i)
      for (long j = static_cast<long>(std::floor(vlo / w)); j * w < vhi; ++j) {
        ExPolygons c =
            intersection(area, {{rectangle(origin, u, v, i * w - g, (i + 1) * w + g, j * w - g, (j + 1) * w + g), {}}});
        if (c.empty()) continue;
        // Each island turned 90° from its four neighbours.
        cells.push_back({std::move(c), std::fmod(angle + ((i + j) % 2 != 0 ? 90.0 : 0.0), 180.0)});
      }
  } else {
    cells.push_back({area, angle});
  }
  return cells;
}

ScanLayer hatch_layer(const ExPolygons& region, double z, int layer, const HatchSettings& s, HatchStats* stats) {
  ScanLayer out;
  out.z = z;
  out.hatches_first = s.hatches_first;
  // Contours: the compensated one, then the extra passes inward.
  for (int i = 0; i <= s.contours; ++i) {
    const double inset = s.contour_offset + i * s.contour_spacing;
    const ExPolygons pass = inset != 0.0 ? offset(region, -inset, JoinType::Miter) : region;
    for (const ExPolygon& e : pass) {
      out.polylines.push_back({1, e.outer});
      for (const Polygon& h : e.holes) out.polylines.push_back({0, h});
    }
  }
  if (s.hatch_spacing > 0) {
    const double angle = hatch_angle_of_layer(s, layer);
    std::vector<HatchCell> cells = hatch_cells(hatch_area(region, s), angle, s);
    if (s.pattern == HatchPattern::Checkerboard) {
      // A shuffled but seeded order (Fisher-Yates), different on every layer.
      Random rng(s.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(layer + 1));
      for (std::size_t i = cells.size(); i > 1; --i)
        std::swap(cells[i - 1], cells[static_cast<std::size_t>(rng.uniform() * static_cast<double>(i)) % i]);
    }
    for (const HatchCell& c : cells) {
      const auto segs = meander(c.area, s.hatch_spacing, c.angle_deg);
      out.hatches.insert(out.hatches.end(), segs.begin(), segs.end());
    }
  }
  if (stats) {
    *stats = {};
    for (std::size_t i = 0; i < out.hatches.size(); ++i) {
      stats->scan_length += (out.hatches[i][1] - out.hatches[i][0]).norm();
      if (i > 0) stats->jump_length += (out.hatches[i][0] - out.hatches[i - 1][1]).norm();
    }
  }
  return out;
}

}  // namespace mlslice
