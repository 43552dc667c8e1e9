#include "io/text_records.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/input_error.hpp"

namespace mlslice {

namespace {

std::string where(const std::string& source, int line) { return source + ":" + std::to_string(line) + ": "; }

std::string show(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string trimmed(std::string_view line) {
  const auto b = line.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = line.find_last_not_of(" \t");
  return std::string(line.substr(b, e - b + 1));
}

void check_finite(const std::vector<double>& v, const std::string& source, int line, const char* const* names) {
  for (std::size_t i = 0; i < v.size() && i < 6; ++i)
    if (!std::isfinite(v[i]))
      throw InputError(where(source, line) + names[i] + " = " + show(v[i]) + ", expected a finite number");
}

const char* const kNames[] = {"x", "y", "z", "nx", "ny", "nz"};

}  // namespace

bool parse_numbers(std::string_view line, std::vector<double>& out, std::string& bad) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && line[j] != ' ' && line[j] != '\t' && line[j] != ',') ++j;
    const std::string token(line.substr(i, j - i));
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      bad = token.substr(0, 40);
      return false;
    }
    out.push_back(v);
    i = j;
  }
  return true;
}

LineReader::LineReader(const std::string& text, std::size_t offset, int first_line)
    : text_(text), pos_(offset), line_(first_line - 1) {}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t eol = text_.find('\n', pos_);
  if (eol == std::string::npos) eol = text_.size();
  line = std::string_view(text_).substr(pos_, eol - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = eol + 1;
  ++line_;
  return true;
}

TextScan scan_xyz(const std::string& text, const std::string& source, bool require_normals) {
  TextScan scan;
  LineReader lines(text, 0, 1);
  std::string_view raw;
  std::vector<double> v;
  std::string bad;
  int width = 0;  // numbers per line, fixed by the first point line
  int width_line = 0;
  while (lines.next(raw)) {
    const std::string line = trimmed(raw);
    const int at = lines.line_number();
    if (line.empty() || line[0] == '#') continue;
    if (!parse_numbers(line, v, bad))
      throw InputError(where(source, at) + "'" + bad + "' is not a number, expected " +
                       (require_normals ? "6 numbers" : "3 or 6 numbers"));
    if (at == 1 && v.size() == 1 && scan.points == 0) continue;  // optional point count
    const int got = static_cast<int>(v.size());
    if (require_normals && got != 6)
      throw InputError(where(source, at) + "expected 6 numbers (x y z nx ny nz), got " + std::to_string(got));
    if (got != 3 && got != 6)
      throw InputError(where(source, at) + "expected 3 or 6 numbers, got " + std::to_string(got));
    if (width == 0) {
      width = got;
      width_line = at;
    } else if (got != width) {
      throw InputError(where(source, at) + "expected " + std::to_string(width) + " numbers like line " +
                       std::to_string(width_line) + ", got " + std::to_string(got));
    }
    check_finite(v, source, at, kNames);
    ++scan.points;
  }
  scan.normals = width == 6;
  return scan;
}

TextScan scan_off(const std::string& text, const std::string& source) {
  TextScan scan;
  LineReader lines(text, 0, 1);
  std::string_view raw;
  std::vector<double> v;
  std::string bad;
  std::string keyword;
  std::uint64_t vertices = 0;
  bool have_counts = false;
  while (lines.next(raw)) {
    std::string line = trimmed(raw);
    const int at = lines.line_number();
    if (line.empty() || line[0] == '#') continue;
    if (keyword.empty()) {
      std::istringstream in(line);
      in >> keyword;
      if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
        throw InputError(where(source, at) + "expected an OFF keyword (OFF, NOFF, COFF), got '" +
                         keyword.substr(0, 40) + "'");
      if (keyword.find("ST") != std::string::npos || keyword.find('4') != std::string::npos)
        throw InputError(where(source, at) + "OFF variant '" + keyword + "' is not supported, expected OFF or NOFF");
      scan.normals = keyword.find('N') != std::string::npos;
      std::string rest;
      std::getline(in, rest);
      line = trimmed(rest);
      if (line.empty()) continue;
    }
    if (!have_counts) {
      if (!parse_numbers(line, v, bad) || v.size() < 1 || v[0] < 0 || v[0] != std::floor(v[0]) || v[0] > 1e15)
        throw InputError(where(source, at) + "expected the counts 'vertices faces edges', got '" + line.substr(0, 40) +
                         "'");
      vertices = static_cast<std::uint64_t>(v[0]);
      have_counts = true;
      break;
    }
  }
  if (!have_counts) throw InputError(source + ": the OFF header has no vertex count");
  const std::size_t need = scan.normals ? 6 : 3;
  while (scan.points < vertices) {
    if (!lines.next(raw))
      throw InputError(source + ": the header promises " + std::to_string(vertices) + " vertices, the file holds " +
                       std::to_string(scan.points));
    const std::string line = trimmed(raw);
    const int at = lines.line_number();
    if (line.empty() || line[0] == '#') continue;
    if (!parse_numbers(line, v, bad))
      throw InputError(where(source, at) + "'" + bad + "' is not a number, expected a vertex");
    if (v.size() < need)
      throw InputError(where(source, at) + "expected " + std::to_string(need) + " numbers for a vertex, got " +
                       std::to_string(v.size()));
    check_finite(v, source, at, kNames);
    ++scan.points;
  }
  return scan;
}

void scan_ascii_ply_vertices(const std::string& text, std::size_t offset, int first_line, std::uint64_t skip_records,
                             std::uint64_t count, std::size_t properties, const std::string& source) {
  LineReader lines(text, offset, first_line);
  std::string_view raw;
  std::vector<double> v;
  std::string bad;
  for (std::uint64_t i = 0; i < skip_records; ++i)
    if (!lines.next(raw)) throw InputError(source + ": the file ends before the vertex element");
  for (std::uint64_t i = 0; i < count; ++i) {
    if (!lines.next(raw))
      throw InputError(source + ": the header promises " + std::to_string(count) + " vertices, the file holds " +
                       std::to_string(i));
    const int at = lines.line_number();
    if (!parse_numbers(raw, v, bad))
      throw InputError(where(source, at) + "'" + bad + "' is not a number, expected a vertex");
    if (v.size() != properties)
      throw InputError(where(source, at) + "expected " + std::to_string(properties) + " numbers for a vertex, got " +
                       std::to_string(v.size()));
  }
}

}  // namespace mlslice
