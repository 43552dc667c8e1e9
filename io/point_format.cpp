#include "io/point_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/input_error.hpp"

namespace mlslice {

std::string format_name(PointFormat format) {
  switch (format) {
    case PointFormat::Ply:
      return "ply";
    case PointFormat::Xyz:
      return "xyz";
    case PointFormat::Pwn:
      return "pwn";
    case PointFormat::Off:
      return "off";
  }
  return "unknown";
}

std::optional<PointFormat> parse_point_format(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (PointFormat f : {PointFormat::Ply, PointFormat::Xyz, PointFormat::Pwn, PointFormat::Off})
    if (format_name(f) == lower) return f;
  return std::nullopt;
}

PointFormat format_from_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  if (auto f = parse_point_format(ext)) return *f;
  throw InputError(path + ": unknown extension '" + ext + "', expected .ply, .xyz, .pwn or .off (or give --format)");
}

}  // namespace mlslice
