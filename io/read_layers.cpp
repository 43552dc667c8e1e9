#include "io/read_layers.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/signed_area.hpp"

namespace mlslice {

namespace {

std::string slurp(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a CLI or SLC file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::string bytes = s.str();
  if (bytes.empty()) throw InputError(path + ": file is empty, expected a CLI or SLC file");
  return bytes;
}

class Bytes {
 public:
  Bytes(const std::string& b, std::size_t pos, const std::string& path) : b_(b), pos_(pos), path_(path) {}
  template <class T>
  T get(const char* what) {
    if (pos_ + sizeof(T) > b_.size())
      throw InputError(path_ + ": truncated at byte " + std::to_string(pos_) + " reading " + what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::size_t left() const { return b_.size() - pos_; }
  std::size_t pos() const { return pos_; }
  bool done() const { return pos_ >= b_.size(); }

 private:
  const std::string& b_;
  std::size_t pos_;
  const std::string& path_;
};

void check_count(std::uint64_t n, std::size_t each, const Bytes& in, const std::string& path, const char* what) {
  if (each > 0 && n > in.left() / each)
    throw InputError(path + ": " + what + " count " + std::to_string(n) + " at byte " + std::to_string(in.pos()) +
                     " exceeds the " + std::to_string(in.left()) + " bytes left");
}

double number(const std::string& token, const std::string& path, const std::string& command) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
    throw InputError(path + ": '" + token.substr(0, 30) + "' in " + command + " is not a number");
  return v;
}

LayerFile read_cli(const std::string& bytes, const std::string& path) {
  LayerFile f;
  const std::size_t end = bytes.find("$$HEADEREND");
  if (end == std::string::npos) throw InputError(path + ": no $$HEADEREND, expected a CLI header");
  const std::string header = bytes.substr(0, end);
  const bool binary = header.find("$$BINARY") != std::string::npos;
  f.format = binary ? "cli-binary" : "cli-ascii";
  const std::size_t u = header.find("$$UNITS/");
  if (u != std::string::npos) {
    f.units = std::strtod(header.c_str() + u + 8, nullptr);
    if (!(f.units > 0) || !std::isfinite(f.units)) throw InputError(path + ": $$UNITS must be a positive number");
  }
  std::size_t pos = end + std::strlen("$$HEADEREND");
  if (binary) {
    Bytes in(bytes, pos, path);
    FileLayer* layer = nullptr;
    auto need_layer = [&]() -> FileLayer& {
      if (!layer) throw InputError(path + ": geometry before the first layer command");
      return *layer;
    };
    while (!in.done()) {
      const std::uint16_t cmd = in.get<std::uint16_t>("a command");
      switch (cmd) {
        case 127:
        case 128: {
          f.layers.emplace_back();
          layer = &f.layers.back();
          layer->z = (cmd == 127 ? in.get<float>("z") : in.get<std::uint16_t>("z")) * f.units;
          break;
        }
        case 129:
        case 130: {
          FilePolyline p;
          const bool lng = cmd == 130;
          p.id = lng ? in.get<std::int32_t>("id") : in.get<std::uint16_t>("id");
          p.dir = lng ? in.get<std::int32_t>("dir") : in.get<std::uint16_t>("dir");
          const std::int64_t n = lng ? in.get<std::int32_t>("count") : in.get<std::uint16_t>("count");
          if (n < 0) throw InputError(path + ": negative point count at byte " + std::to_string(in.pos()));
          check_count(static_cast<std::uint64_t>(n), lng ? 8 : 4, in, path, "point");
          p.points.reserve(static_cast<std::size_t>(n));
          for (std::int64_t i = 0; i < n; ++i) {
            const double x = lng ? in.get<float>("x") : in.get<std::uint16_t>("x");
            const double y = lng ? in.get<float>("y") : in.get<std::uint16_t>("y");
            p.points.emplace_back(x * f.units, y * f.units);
          }
          need_layer().polylines.push_back(std::move(p));
          break;
        }
        case 131:
        case 132: {
          const bool lng = cmd == 132;
          if (lng)
            in.get<std::int32_t>("id");
          else
            in.get<std::uint16_t>("id");
          const std::int64_t n = lng ? in.get<std::int32_t>("count") : in.get<std::uint16_t>("count");
          if (n < 0) throw InputError(path + ": negative hatch count at byte " + std::to_string(in.pos()));
          check_count(static_cast<std::uint64_t>(n), lng ? 16 : 8, in, path, "hatch");
          FileLayer& layer = need_layer();
          for (std::int64_t i = 0; i < n; ++i) {
            double v[4];
            for (double& x : v) x = (lng ? in.get<float>("hatch") : in.get<std::uint16_t>("hatch")) * f.units;
            layer.hatch_segments.push_back({Eigen::Vector2d(v[0], v[1]), Eigen::Vector2d(v[2], v[3])});
          }
          layer.hatches += static_cast<std::size_t>(n);
          break;
        }
        default:
          throw InputError(path + ": unknown binary command " + std::to_string(cmd) + " at byte " +
                           std::to_string(in.pos() - 2));
      }
    }
    return f;
  }
  // ASCII: commands start with $$; parameters may be split over lines.
  const std::string geo = bytes.substr(pos);
  std::size_t i = geo.find("$$");
  while (i != std::string::npos) {
    std::size_t next = geo.find("$$", i + 2);
    std::string cmd = geo.substr(i + 2, next == std::string::npos ? std::string::npos : next - i - 2);
    i = next;
    // Drop // comments and whitespace.
    std::string clean;
    for (std::size_t k = 0; k < cmd.size(); ++k) {
      if (cmd.compare(k, 2, "//") == 0) {
        const std::size_t close = cmd.find("//", k + 2);
        k = close == std::string::npos ? cmd.size() : close + 1;
        continue;
      }
      if (!std::isspace(static_cast<unsigned char>(cmd[k]))) clean += cmd[k];
    }
    const std::size_t slash = clean.find('/');
    const std::string name = clean.substr(0, slash);
    std::vector<std::string> args;
    if (slash != std::string::npos) {
      std::stringstream ss(clean.substr(slash + 1));
      std::string a;
      while (std::getline(ss, a, ',')) args.push_back(a);
    }
    if (name == "LAYER") {
      if (args.empty()) throw InputError(path + ": $$LAYER without a height");
      f.layers.emplace_back();
      f.layers.back().z = number(args[0], path, "$$LAYER") * f.units;
    } else if (name == "POLYLINE") {
      if (f.layers.empty()) throw InputError(path + ": $$POLYLINE before the first $$LAYER");
      if (args.size() < 3) throw InputError(path + ": $$POLYLINE needs id, dir and a point count");
      FilePolyline p;
      // id and dir as integers in range (a cast of 4.4e9 to int is undefined: tests/fuzz).
      const double id = number(args[0], path, "$$POLYLINE"), dir = number(args[1], path, "$$POLYLINE");
      if (!(std::abs(id) < 2147483647.0) || id != std::floor(id))
        throw InputError(path + ": $$POLYLINE id '" + args[0] + "' is not a 32-bit integer");
      if (dir != 0 && dir != 1 && dir != 2)
        throw InputError(path + ": $$POLYLINE dir '" + args[1] + "', expected 0, 1 or 2");
      p.id = static_cast<int>(id);
      p.dir = static_cast<int>(dir);
      const double n = number(args[2], path, "$$POLYLINE");
      if (n < 0 || n != std::floor(n) || n > static_cast<double>(args.size()) ||
          args.size() != 3 + 2 * static_cast<std::size_t>(n))
        throw InputError(path + ": $$POLYLINE promises " + args[2] + " points, has " +
                         std::to_string((args.size() - 3) / 2));
      for (std::size_t k = 3; k + 1 < args.size(); k += 2)
        p.points.emplace_back(number(args[k], path, "$$POLYLINE") * f.units,
                              number(args[k + 1], path, "$$POLYLINE") * f.units);
      f.layers.back().polylines.push_back(std::move(p));
    } else if (name == "HATCHES") {
      if (f.layers.empty()) throw InputError(path + ": $$HATCHES before the first $$LAYER");
      if (args.size() < 2) throw InputError(path + ": $$HATCHES needs id and a count");
      const double n = number(args[1], path, "$$HATCHES");
      if (n < 0 || n != std::floor(n) || n > static_cast<double>(args.size()) ||
          args.size() != 2 + 4 * static_cast<std::size_t>(n))
        throw InputError(path + ": $$HATCHES promises " + args[1] + " segments, has " +
                         std::to_string((args.size() - 2) / 4));
      FileLayer& layer = f.layers.back();
      for (std::size_t k = 2; k + 3 < args.size(); k += 4)
        layer.hatch_segments.push_back({Eigen::Vector2d(number(args[k], path, "$$HATCHES") * f.units,
                                                        number(args[k + 1], path, "$$HATCHES") * f.units),
                                        Eigen::Vector2d(number(args[k + 2], path, "$$HATCHES") * f.units,
                                                        number(args[k + 3], path, "$$HATCHES") * f.units)});
      layer.hatches += static_cast<std::size_t>(n);
    }
  }
  return f;
}

LayerFile read_slc(const std::string& bytes, const std::string& path) {
  LayerFile f;
  f.format = "slc";
  const std::size_t end = bytes.find("\r\n\x1a");
  if (end == std::string::npos || end > 2048)
    throw InputError(path + ": no SLC header end (0D 0A 1A) in the first 2048 bytes");
  const std::string header = bytes.substr(0, end);
  if (header.find("-UNIT INCH") != std::string::npos || header.find("-UNITS INCH") != std::string::npos) f.units = 25.4;
  Bytes in(bytes, end + 3, path);
  check_count(256, 1, in, path, "reserved byte");
  for (int k = 0; k < 64; ++k) in.get<std::uint32_t>("reserved");
  const std::uint8_t entries = in.get<std::uint8_t>("sampling table size");
  for (int k = 0; k < entries * 4; ++k) in.get<float>("sampling table");
  while (true) {
    const float z = in.get<float>("layer z");
    const std::uint32_t boundaries = in.get<std::uint32_t>("boundary count");
    if (boundaries == 0xFFFFFFFFu) break;  // termination
    check_count(boundaries, 8, in, path, "boundary");
    FileLayer layer;
    layer.z = z * f.units;
    for (std::uint32_t b = 0; b < boundaries; ++b) {
      const std::uint32_t n = in.get<std::uint32_t>("vertex count");
      in.get<std::uint32_t>("gap count");
      check_count(n, 8, in, path, "vertex");
      FilePolyline p;
      for (std::uint32_t k = 0; k < n; ++k) {
        const double x = in.get<float>("x"), y = in.get<float>("y");
        p.points.emplace_back(x * f.units, y * f.units);
      }
      p.dir = signed_area(p.points) > 0 ? 1 : 0;
      layer.polylines.push_back(std::move(p));
    }
    f.layers.push_back(std::move(layer));
  }
  return f;
}

}  // namespace

LayerFile read_layer_file(const std::string& path) {
  const std::string bytes = slurp(path);
  if (bytes.compare(0, 14, "$$HEADERSTART") == 0 || bytes.find("$$HEADEREND") != std::string::npos)
    return read_cli(bytes, path);
  if (bytes.find("-SLCVER") != std::string::npos && bytes.find("-SLCVER") < 2048) return read_slc(bytes, path);
  throw InputError(path + ": neither a CLI file ($$HEADERSTART) nor an SLC file (-SLCVER)");
}

}  // namespace mlslice
