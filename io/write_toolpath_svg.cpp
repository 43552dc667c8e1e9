#include "io/write_toolpath_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/atomic_file.hpp"

namespace mlslice {

namespace {

const char* colour(PathRole r) {
  switch (r) {
    case PathRole::ExternalPerimeter:
      return "#ff7d38";
    case PathRole::Perimeter:
      return "#ffe64d";
    case PathRole::OverhangPerimeter:
      return "#0000ff";  // PrusaSlicer's "Overhang perimeter" (0, 0, 1)
    case PathRole::SolidInfill:
      return "#d732d7";
    case PathRole::TopSolidInfill:
      return "#f04040";
    case PathRole::InternalInfill:
      return "#b03029";
    case PathRole::BridgeInfill:
      return "#4d80ba";  // PrusaSlicer's "Bridge infill" (0.30, 0.50, 0.73)
    case PathRole::Skirt:
      return "#00876e";
  }
  return "#000000";
}

}  // namespace

void write_toolpath_svg(const std::string& path, const std::vector<PrintLayer>& layers,
                        const std::vector<std::size_t>& which) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t k : which)
    for (const ExtrusionPath& p : layers[k - 1].paths)
      for (const auto& q : p.points) {
        x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x());
        y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
      }
  if (!(x1 >= x0)) x0 = y0 = 0, x1 = y1 = 1;
  const double pad = 2.0, w = x1 - x0 + 2 * pad, h = y1 - y0 + 2 * pad, label = 6.0;
  const std::size_t cols = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(which.size()))));
  const std::size_t rows = (which.size() + cols - 1) / std::max<std::size_t>(cols, 1);
  AtomicFile file(path);
  auto& o = file.stream();
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << cols * w << " " << rows * (h + label)
    << "\" width=\"" << cols * w * 4 << "\" height=\"" << rows * (h + label) * 4 << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (std::size_t i = 0; i < which.size(); ++i) {
    const PrintLayer& l = layers[which[i] - 1];
    const double ox = static_cast<double>(i % cols) * w, oy = static_cast<double>(i / cols) * (h + label);
    o << "<g>\n<text x=\"" << ox + pad << "\" y=\"" << oy + label - 1.5
      << "\" font-size=\"4\" font-family=\"sans-serif\">"
      << "layer " << which[i] << ", z = " << l.z << " mm</text>\n";
    auto X = [&](double x) { return ox + pad + (x - x0); };
    auto Y = [&](double y) { return oy + label + pad + (y1 - y); };  // y up
    Eigen::Vector2d pos;
    bool have = false;
    for (const ExtrusionPath& p : l.paths) {
      if (p.points.empty()) continue;
      if (have)
        o << "<line x1=\"" << X(pos.x()) << "\" y1=\"" << Y(pos.y()) << "\" x2=\"" << X(p.points.front().x())
          << "\" y2=\"" << Y(p.points.front().y()) << "\" stroke=\"#999999\" stroke-width=\"0.05\"/>\n";
      o << "<" << (p.closed ? "polygon" : "polyline") << " fill=\"none\" stroke=\"" << colour(p.role)
        << "\" stroke-width=\"" << p.width << "\" stroke-linejoin=\"round\" stroke-opacity=\"0.85\" points=\"";
      for (const auto& q : p.points) o << X(q.x()) << "," << Y(q.y()) << " ";
      o << "\"><title>" << to_string(p.role) << "</title></" << (p.closed ? "polygon" : "polyline") << ">\n";
      pos = p.closed ? p.points.front() : p.points.back();
      have = true;
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  file.commit();
}

}  // namespace mlslice
