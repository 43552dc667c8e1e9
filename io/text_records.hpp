#pragma once
// Line-by-line checks of text point files (XYZ, PWN, OFF, ASCII PLY): CGAL's readers
// report only success or failure, so these scans find the line and the value that is
// wrong before CGAL reads the data.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mlslice {

// Splits a line into numbers. Returns false and sets `bad` to the first token that is
// not a number.
bool parse_numbers(std::string_view line, std::vector<double>& out, std::string& bad);

// Iterates the lines of a text buffer from `offset`, numbering them from `first_line`.
class LineReader {
 public:
  LineReader(const std::string& text, std::size_t offset, int first_line);
  // The next line without its end-of-line characters; false at the end of the text.
  bool next(std::string_view& line);
  int line_number() const { return line_; }

 private:
  const std::string& text_;
  std::size_t pos_;
  int line_;
};

// Result of a text scan: the number of points and whether each line carries a normal.
struct TextScan {
  std::uint64_t points = 0;
  bool normals = false;
};

// XYZ: 3 or 6 numbers a line (all lines alike); '#' comments and blank lines skipped;
// line 1 may hold a single point count. PWN: 6 numbers a line.
TextScan scan_xyz(const std::string& text, const std::string& source, bool require_normals);
// OFF / NOFF: header, counts, then the vertex lines (faces are ignored).
TextScan scan_off(const std::string& text, const std::string& source);
// The vertex lines of an ASCII PLY: `properties` numbers each, `count` of them, after
// `skip_records` lines of earlier elements.
void scan_ascii_ply_vertices(const std::string& text, std::size_t offset, int first_line, std::uint64_t skip_records,
                             std::uint64_t count, std::size_t properties, const std::string& source);

}  // namespace mlslice
