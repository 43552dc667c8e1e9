#pragma once
// The header of a PLY file, parsed before any data is read so that a header promising
// more data than the file holds is refused without allocating from its counts.
#include <cstdint>
#include <string>
#include <vector>

namespace mlslice {

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  std::string type;  // as written (float, float32, double, int, uchar, ...); of the items for lists
  int size = 0;  // bytes of a scalar property, or of each list item
  bool is_list = false;
  int count_size = 0;  // bytes of a list's count
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  bool fixed_size() const;
  std::uint64_t record_size() const;                // bytes per record when fixed_size()
  int index_of(const std::string& property) const;  // -1 if absent
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::uint64_t data_offset = 0;  // bytes from the start of the file
  int header_lines = 0;
  const PlyElement* vertex() const;
};

// Parses the header of `bytes` (the start of the file; at least the header). Throws
// InputError with "<source>:<line>: ..." on a malformed header.
PlyHeader parse_ply_header(const std::string& bytes, const std::string& source);

}  // namespace mlslice
