#include "io/render_thumbnail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rasterize.hpp"

namespace mlslice {

namespace {

constexpr double kMargin = 0.04;  // of the image's width and height, each side
constexpr double kPi = 3.14159265358979323846;

// The colour of a layer at relative height t in [0, 1]: PrusaSlicer's part orange, darker
// at the bottom.
void layer_colour(double t, float rgb[3]) {
  const double shade = 0.45 + 0.55 * t;
  rgb[0] = static_cast<float>(shade * 1.00);
  rgb[1] = static_cast<float>(shade * 0.55);
  rgb[2] = static_cast<float>(shade * 0.10);
}

using Polygons = std::vector<std::vector<Eigen::Vector2d>>;

// A layer's contours on the screen plane: x across, up = z cos(tilt) + y sin(tilt).
Polygons project_layer(const Layer& layer, double cos_t, double sin_t) {
  Polygons out;
  for (const SliceContour& c : layer.contours) {
    std::vector<Eigen::Vector2d> p;
    p.reserve(c.points.size());
    for (const Eigen::Vector2d& q : c.points) p.emplace_back(q.x(), layer.z * cos_t + q.y() * sin_t);
    out.push_back(std::move(p));
  }
  return out;
}

// The grid that fits every projected layer into the image with the margin, centred.
PixelGrid fit_grid(const std::vector<Polygons>& projected, int width, int height) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Polygons& layer : projected)
    for (const auto& poly : layer)
      for (const Eigen::Vector2d& p : poly)
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  PixelGrid g;
  g.width = width;
  g.height = height;
  if (!(x1 > x0) || !(y1 > y0)) return g;
  g.pixel = std::max((x1 - x0) / ((1 - 2 * kMargin) * width), (y1 - y0) / ((1 - 2 * kMargin) * height));
  g.x0 = 0.5 * (x0 + x1) - 0.5 * width * g.pixel;
  g.y0 = 0.5 * (y0 + y1) - 0.5 * height * g.pixel;
  return g;
}

}  // namespace

std::vector<std::uint8_t> render_thumbnail(const std::vector<Layer>& layers, int width, int height) {
  const std::size_t n = static_cast<std::size_t>(std::max(0, width)) * static_cast<std::size_t>(std::max(0, height));
  std::vector<float> rgba(4 * n, 0.0f);  // premultiplied while painting
  const double tilt = kThumbnailTiltDeg * kPi / 180.0;
  std::vector<Polygons> projected;
  std::vector<double> z;
  for (const Layer& l : layers)
    if (!l.contours.empty()) projected.push_back(project_layer(l, std::cos(tilt), std::sin(tilt))), z.push_back(l.z);
  const PixelGrid grid = fit_grid(projected, width, height);
  const double z_lo = z.empty() ? 0.0 : z.front(), z_span = z.empty() ? 0.0 : z.back() - z.front();
  for (std::size_t k = 0; k < projected.size(); ++k) {  // bottom first: the painter's order
    float colour[3];
    layer_colour(z_span > 0 ? (z[k] - z_lo) / z_span : 1.0, colour);
    const std::vector<float> cover = rasterize_coverage(projected[k], grid);
    for (std::size_t i = 0; i < n; ++i) {
      const float a = cover[i];
      if (a <= 0.0f) continue;
      for (int ch = 0; ch < 3; ++ch) rgba[4 * i + ch] = a * colour[ch] + (1 - a) * rgba[4 * i + ch];
      rgba[4 * i + 3] = a + (1 - a) * rgba[4 * i + 3];
    }
  }
  std::vector<std::uint8_t> out(4 * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = rgba[4 * i + 3];
    if (a <= 0.0f) continue;
    for (int ch = 0; ch < 3; ++ch)  // straight alpha, as PNG stores it
      out[4 * i + ch] = static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, rgba[4 * i + ch] / a)));
    out[4 * i + 3] = static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, a)));
  }
  return out;
}

}  // namespace mlslice
