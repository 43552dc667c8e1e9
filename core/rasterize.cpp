#include "core/rasterize.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

std::vector<std::uint8_t> rasterize_even_odd(const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                                             const PixelGrid& g) {
  std::vector<std::uint8_t> image(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  std::vector<double> xs;
  for (int row = 0; row < g.height; ++row) {
    // Image row 0 is the top: its centre is the highest.
    const double y = g.y0 + (g.height - row - 0.5) * g.pixel;
    xs.clear();
    for (const auto& poly : polygons)
      for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[(i + 1) % n];
        if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
    std::sort(xs.begin(), xs.end());
    std::uint8_t* line = image.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Columns whose centre x0 + (c + 1/2) p lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - g.x0) / g.pixel - 0.5)));
      const int c1 = std::min(g.width, static_cast<int>(std::ceil((xs[k + 1] - g.x0) / g.pixel - 0.5)));
      for (int c = c0; c < c1; ++c) line[c] = 255;
    }
  }
  return image;
}

}  // namespace mlslice

namespace mlslice {

namespace {

// ∫₀ᵘ clamp(t, 0, 1) dt: the area right of a vertical edge at distance u from a pixel's
// right side, integrated over the edge's position.
double ramp_integral(double u) { return u <= 0.0 ? 0.0 : u < 1.0 ? 0.5 * u * u : u - 0.5; }

// Below this width (pixels) an edge's run through a row is taken as vertical.
constexpr double kVerticalRun = 1e-12;

// Adds to row `acc` (`width` columns; its prefix sum is the coverage) the signed area right
// of the edge piece running from x = xa to xb across a height fraction `d` of the row.
void add_row_piece(double* acc, int width, double xa, double xb, double d) {
  const double xl = std::min(xa, xb), xr = std::max(xa, xb);
  // Mean over the piece of clamp(c + 1 − x, 0, 1): the piece's share of column c's area
  // that lies right of it.
  auto share = [&](int c) {
    if (xr - xl < kVerticalRun) return std::clamp(c + 1.0 - xl, 0.0, 1.0);
    return (ramp_integral(c + 1.0 - xl) - ramp_integral(c + 1.0 - xr)) / (xr - xl);
  };
  if (xr < 0.0) {  // left of the grid: all of every column lies right of it
    if (width > 0) acc[0] += d;
    return;
  }
  const int first = std::max(0, static_cast<int>(std::floor(xl)));
  const int last = std::min(width - 1, static_cast<int>(std::floor(xr)) + 1);
  double before = 0.0;  // the cumulative share of the column left of `first` (none in view)
  for (int c = first; c <= last; ++c) {
    const double now = share(c);
    acc[c] += d * (now - before);
    before = now;
  }
}

}  // namespace

std::vector<float> rasterize_coverage(const std::vector<std::vector<Eigen::Vector2d>>& polygons, const PixelGrid& g) {
  const std::size_t w = static_cast<std::size_t>(std::max(0, g.width));
  std::vector<double> acc(w * static_cast<std::size_t>(std::max(0, g.height)), 0.0);
  const double top = g.y0 + g.height * g.pixel;
  for (const auto& poly : polygons)
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
      // Pixel coordinates: x to the right, y down from the top row.
      const Eigen::Vector2d a((poly[i].x() - g.x0) / g.pixel, (top - poly[i].y()) / g.pixel);
      const Eigen::Vector2d b((poly[(i + 1) % n].x() - g.x0) / g.pixel, (top - poly[(i + 1) % n].y()) / g.pixel);
      if (a.y() == b.y()) continue;  // a horizontal edge covers no height
      const double sign = b.y() > a.y() ? 1.0 : -1.0;
      const double y_lo = std::min(a.y(), b.y()), y_hi = std::max(a.y(), b.y());
      const double slope = (b.x() - a.x()) / (b.y() - a.y());
      const int r0 = std::max(0, static_cast<int>(std::floor(y_lo)));
      const int r1 = std::min(g.height - 1, static_cast<int>(std::ceil(y_hi)) - 1);
      for (int r = r0; r <= r1; ++r) {
        const double ya = std::max(y_lo, static_cast<double>(r)), yb = std::min(y_hi, r + 1.0);
        if (yb <= ya) continue;
        add_row_piece(acc.data() + static_cast<std::size_t>(r) * w, g.width, a.x() + (ya - a.y()) * slope,
                      a.x() + (yb - a.y()) * slope, sign * (yb - ya));
      }
    }
  std::vector<float> coverage(acc.size());
  for (std::size_t r = 0; r < static_cast<std::size_t>(std::max(0, g.height)); ++r) {
    double winding = 0.0;  // the winding number averaged over the pixel
    for (std::size_t c = 0; c < w; ++c) {
      winding += acc[r * w + c];
      const double t = std::fmod(std::abs(winding), 2.0);  // even-odd: a triangle wave
      coverage[r * w + c] = static_cast<float>(std::clamp(t <= 1.0 ? t : 2.0 - t, 0.0, 1.0));
    }
  }
  return coverage;
}

}  // namespace mlslice
