#include "io/write_layers.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "io/atomic_file.hpp"

namespace mlslice {

namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "binary layer formats are written by copying");

template <class T>
void put(std::ostream& out, T v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

// Fixed notation with enough decimals for 1e-6 mm in the file's units (at least 5 decimals
// of a millimetre, as the issue asks).
std::string fixed(double v, double units) {
  const int decimals = std::max(0, 6 + static_cast<int>(std::lround(std::log10(units))));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v / units);
  return buf;
}

std::string mm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

}  // namespace

BoundingBox layers_bounds(const std::vector<Layer>& layers) {
  BoundingBox b;
  bool have_xy = false, have_z = false;
  for (const Layer& l : layers) {
    for (const SliceContour& c : l.contours)
      for (const auto& p : c.points) {
        if (!have_xy) b.min.head<2>() = b.max.head<2>() = p;
        b.min.head<2>() = b.min.head<2>().cwiseMin(p);
        b.max.head<2>() = b.max.head<2>().cwiseMax(p);
        have_xy = true;
      }
    if (!have_z) b.min.z() = b.max.z() = l.z;
    b.min.z() = std::min(b.min.z(), l.z);
    b.max.z() = std::max(b.max.z(), l.z);
    have_z = true;
  }
  return b;
}

std::vector<ScanLayer> scan_layers(const std::vector<Layer>& layers) {
  std::vector<ScanLayer> out;
  for (const Layer& l : layers) {
    ScanLayer s;
    s.z = l.z;
    for (const SliceContour& c : l.contours) s.polylines.push_back({c.outer ? 1 : 0, c.points});
    out.push_back(std::move(s));
  }
  return out;
}

void write_cli(const std::string& path, const std::vector<Layer>& layers, const CliOptions& o) {
  write_cli(path, scan_layers(layers), o);
}

void write_cli(const std::string& path, const std::vector<ScanLayer>& layers, const CliOptions& o) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  BoundingBox b;
  bool have_xy = false;
  auto grow = [&](const Eigen::Vector2d& p) {
    if (!have_xy) b.min.head<2>() = b.max.head<2>() = p;
    b.min.head<2>() = b.min.head<2>().cwiseMin(p);
    b.max.head<2>() = b.max.head<2>().cwiseMax(p);
    have_xy = true;
  };
  for (std::size_t k = 0; k < layers.size(); ++k) {
    for (const ScanPolyline& c : layers[k].polylines)
      for (const auto& p : c.points) grow(p);
    for (const HatchSegment& h : layers[k].hatches) grow(h[0]), grow(h[1]);
    if (k == 0) b.min.z() = b.max.z() = layers[k].z;
    b.min.z() = std::min(b.min.z(), layers[k].z);
    b.max.z() = std::max(b.max.z(), layers[k].z);
  }
  out << "$$HEADERSTART\n" << (o.binary ? "$$BINARY\n" : "$$ASCII\n");
  char units[32];
  std::snprintf(units, sizeof units, "%.6f", o.units);
  out << "$$UNITS/" << units << "\n$$VERSION/200\n$$LABEL/1," << o.label << "\n";
  if (o.stamp) {
    const std::time_t now = std::time(nullptr);
    char date[16];
    std::strftime(date, sizeof date, "%d%m%y", std::gmtime(&now));
    out << "$$DATE/" << date << "\n";
  }
  out << "$$DIMENSION/" << mm(b.min.x()) << "," << mm(b.min.y()) << "," << mm(b.min.z()) << "," << mm(b.max.x()) << ","
      << mm(b.max.y()) << "," << mm(b.max.z()) << "\n";
  char count[16];
  std::snprintf(count, sizeof count, "%06zu", layers.size());
  out << "$$LAYERS/" << count << "\n$$HEADEREND";
  // Closed polylines repeat their first point; dir 1 outer (CCW), 0 hole (CW), 2 open.
  auto ascii_polylines = [&](const ScanLayer& l) {
    for (const ScanPolyline& c : l.polylines) {
      if (c.points.empty()) continue;
      const bool closed = c.dir != 2;
      const std::size_t n = c.points.size() + (closed ? 1 : 0);
      out << "$$POLYLINE/1," << c.dir << "," << n;
      for (std::size_t i = 0; i < n; ++i) {
        const auto& p = c.points[i % c.points.size()];
        out << "," << fixed(p.x(), o.units) << "," << fixed(p.y(), o.units);
      }
      out << "\n";
    }
  };
  auto ascii_hatches = [&](const ScanLayer& l) {
    if (l.hatches.empty()) return;
    out << "$$HATCHES/1," << l.hatches.size();
    for (const HatchSegment& h : l.hatches)
      out << "," << fixed(h[0].x(), o.units) << "," << fixed(h[0].y(), o.units) << "," << fixed(h[1].x(), o.units)
          << "," << fixed(h[1].y(), o.units);
    out << "\n";
  };
  // Long forms only: 127 layer (float32 z), 130 polyline (int32 id, dir, n; float32 x, y),
  // 132 hatches (int32 id, n; n x 4 float32).
  auto binary_polylines = [&](const ScanLayer& l) {
    for (const ScanPolyline& c : l.polylines) {
      if (c.points.empty()) continue;
      const bool closed = c.dir != 2;
      const std::size_t n = c.points.size() + (closed ? 1 : 0);
      put<std::uint16_t>(out, 130);
      put<std::int32_t>(out, 1);
      put<std::int32_t>(out, c.dir);
      put<std::int32_t>(out, static_cast<std::int32_t>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const auto& p = c.points[i % c.points.size()];
        put<float>(out, static_cast<float>(p.x() / o.units));
        put<float>(out, static_cast<float>(p.y() / o.units));
      }
    }
  };
  auto binary_hatches = [&](const ScanLayer& l) {
    if (l.hatches.empty()) return;
    put<std::uint16_t>(out, 132);
    put<std::int32_t>(out, 1);
    put<std::int32_t>(out, static_cast<std::int32_t>(l.hatches.size()));
    for (const HatchSegment& h : l.hatches)
      for (const Eigen::Vector2d* p : {&h[0], &h[1]}) {
        put<float>(out, static_cast<float>(p->x() / o.units));
        put<float>(out, static_cast<float>(p->y() / o.units));
      }
  };
  if (!o.binary) {
    out << "\n$$GEOMETRYSTART\n";
    for (const ScanLayer& l : layers) {
      out << "$$LAYER/" << fixed(l.z, o.units) << "\n";
      if (l.hatches_first) ascii_hatches(l);
      ascii_polylines(l);
      if (!l.hatches_first) ascii_hatches(l);
    }
    out << "$$GEOMETRYEND\n";
  } else {
    for (const ScanLayer& l : layers) {
      put<std::uint16_t>(out, 127);
      put<float>(out, static_cast<float>(l.z / o.units));
      if (l.hatches_first) binary_hatches(l);
      binary_polylines(l);
      if (!l.hatches_first) binary_hatches(l);
    }
  }
  file.commit();
}

void write_slc(const std::string& path, const std::vector<Layer>& layers, double layer_thickness) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  const BoundingBox b = layers_bounds(layers);
  std::string header = "-SLCVER 2.0 -UNIT MM -TYPE PART -PACKAGE mlslice -EXTENTS " + mm(b.min.x()) + "," +
                       mm(b.max.x()) + " " + mm(b.min.y()) + "," + mm(b.max.y()) + " " + mm(b.min.z()) + "," +
                       mm(b.max.z());
  out << header << "\r\n\x1a";
  const std::string reserved(256, '\0');
  out.write(reserved.data(), 256);
  put<std::uint8_t>(out, 1);  // sampling table: one entry
  put<float>(out, static_cast<float>(layers.empty() ? 0.0 : layers.front().z));
  put<float>(out, static_cast<float>(layer_thickness));
  put<float>(out, 0.0f);  // line-width compensation
  put<float>(out, 0.0f);  // reserved
  for (const Layer& l : layers) {
    put<float>(out, static_cast<float>(l.z));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(l.contours.size()));
    for (const SliceContour& c : l.contours) {
      put<std::uint32_t>(out, static_cast<std::uint32_t>(c.points.size() + 1));
      put<std::uint32_t>(out, 0);  // gaps
      for (std::size_t i = 0; i <= c.points.size(); ++i) {
        const auto& p = c.points[i % c.points.size()];
        put<float>(out, static_cast<float>(p.x()));
        put<float>(out, static_cast<float>(p.y()));
      }
    }
  }
  put<float>(out, static_cast<float>(layers.empty() ? 0.0 : layers.back().z + layer_thickness));
  put<std::uint32_t>(out, 0xFFFFFFFFu);
  file.commit();
}

void write_svg(const std::string& path, const std::vector<Layer>& layers) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  const BoundingBox b = layers_bounds(layers);
  const double w = std::max(b.extent().x(), 1e-6), hgt = std::max(b.extent().y(), 1e-6);
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(layers.size())))));
  const int rows = std::max(1, static_cast<int>((layers.size() + columns - 1) / columns));
  const double cell = 160.0, pad = 8.0, label = 14.0;
  const double scale = (cell - 2 * pad) / std::max(w, hgt);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << columns * cell << "\" height=\""
      << rows * (cell + label) << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const double ox = static_cast<double>(k % columns) * cell, oy = static_cast<double>(k / columns) * (cell + label);
    const Layer& l = layers[k];
    out << "<text x=\"" << ox + pad << "\" y=\"" << oy + label - 2 << "\">z " << mm(l.z).substr(0, 8)
        << (l.status == LayerStatus::Mismatch ? " (mismatch)" : "") << "</text>\n";
    for (const SliceContour& c : l.contours) {
      out << "<polygon fill=\"none\" stroke=\"" << (c.outer ? "#1f5fbf" : "#d0302f")
          << "\" stroke-width=\"0.8\" points=\"";
      for (const auto& p : c.points) {
        const double x = ox + pad + (p.x() - b.min.x()) * scale;
        const double y = oy + label + pad + (b.max.y() - p.y()) * scale;  // y up
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f,%.2f ", x, y);
        out << buf;
      }
      out << "\"/>\n";
    }
  }
  out << "</svg>\n";
  file.commit();
}

}  // namespace mlslice
