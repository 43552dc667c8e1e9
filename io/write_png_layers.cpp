#include "io/write_png_layers.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/encode_png.hpp"
#include "io/json_writer.hpp"
#include "io/write_zip.hpp"

namespace mlslice {

namespace {

bool is_zip(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".zip") == 0;
}

PixelGrid layer_grid(const std::string& where, const std::vector<Layer>& layers, double pixel) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Layer& l : layers)
    for (const SliceContour& c : l.contours)
      for (const auto& p : c.points) {
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
      }
  if (!(x1 >= x0)) x0 = y0 = 0, x1 = y1 = pixel;
  PixelGrid g;
  g.pixel = pixel;
  g.x0 = std::floor(x0 / pixel) * pixel - pixel;
  g.y0 = std::floor(y0 / pixel) * pixel - pixel;
  g.width = static_cast<int>(std::ceil((x1 - g.x0) / pixel)) + 1;
  g.height = static_cast<int>(std::ceil((y1 - g.y0) / pixel)) + 1;
  if (static_cast<double>(g.width) * g.height > 4e8)
    throw InputError(where + ": " + std::to_string(g.width) + " x " + std::to_string(g.height) +
                     " pixels a layer is too many; choose a larger --pixel-size");
  return g;
}

void write_manifest(std::ostream& out, const PixelGrid& g, const std::vector<Layer>& layers,
                    const std::vector<std::string>& names) {
  JsonWriter j(out);
  j.begin_object();
  j.field("pixel_size_mm", g.pixel).field("width", g.width).field("height", g.height);
  j.key("origin_mm").begin_array().value(g.x0).value(g.y0).end_array();
  j.field("fill", "even-odd, 255 solid");
  j.key("layers").begin_array();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    j.begin_object();
    j.field("z", layers[k].z).field("file", names[k]);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace

PixelGrid write_png_layers(const std::string& target, const std::vector<Layer>& layers, double pixel) {
  const bool zip = is_zip(target);
  if (!zip) {
    std::error_code ec;
    std::filesystem::create_directories(target, ec);
    if (ec || !std::filesystem::is_directory(target))
      throw InputError(target + ": cannot create the --png-layers folder (" + ec.message() + ")");
  }
  const PixelGrid g = layer_grid(target, layers, pixel);
  std::vector<std::string> names;
  std::vector<ZipEntry> entries;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    std::vector<std::vector<Eigen::Vector2d>> polys;
    for (const SliceContour& c : layers[k].contours) polys.push_back(c.points);
    char name[32];
    std::snprintf(name, sizeof name, "layer_%05zu.png", k + 1);
    names.emplace_back(name);
    const std::vector<std::uint8_t> pixels = rasterize_even_odd(polys, g);
    if (zip) {
      std::ostringstream png;
      encode_png(png, pixels, g.width, g.height, target + ":" + name);
      entries.push_back({name, png.str(), false});  // PNG data is deflated already
    } else {
      write_png((std::filesystem::path(target) / name).string(), pixels, g.width, g.height);
    }
  }
  if (zip) {
    std::ostringstream manifest;
    write_manifest(manifest, g, layers, names);
    entries.push_back({"manifest.json", manifest.str(), true});
    write_zip(target, entries);
  } else {
    AtomicFile manifest((std::filesystem::path(target) / "manifest.json").string());
    write_manifest(manifest.stream(), g, layers, names);
    manifest.commit();
  }
  return g;
}

}  // namespace mlslice
