#pragma once
// A zip archive written in one piece (libzip, in memory, then through AtomicFile): it
// appears complete or not at all. Every entry carries the timestamp 1980-01-01 00:00 (the
// zip format's first day), so that the same entries give the same bytes on any machine.
#include <string>
#include <vector>

namespace mlslice {

struct ZipEntry {
  std::string name;
  std::string bytes;
  bool deflate = true;  // false: stored as is (data that is compressed already, as PNG)
};

// Throws InputError naming `path` if the archive cannot be built or written.
void write_zip(const std::string& path, const std::vector<ZipEntry>& entries);

}  // namespace mlslice
