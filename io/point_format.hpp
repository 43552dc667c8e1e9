#pragma once
// The point-cloud file formats mlslice reads and writes.
#include <optional>
#include <string>

namespace mlslice {

enum class PointFormat { Ply, Xyz, Pwn, Off };

std::string format_name(PointFormat format);
// "ply", "xyz", "pwn", "off" (case-insensitive); nullopt otherwise.
std::optional<PointFormat> parse_point_format(const std::string& name);
// From the file's extension; throws InputError naming the file if it has none we know.
PointFormat format_from_path(const std::string& path);

}  // namespace mlslice
