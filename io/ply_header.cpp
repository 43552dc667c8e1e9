#include "io/ply_header.hpp"

#include <sstream>

#include "core/input_error.hpp"

namespace mlslice {

namespace {

int scalar_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// An element with records but no properties occupies no bytes, so nothing bounds its
// count; CGAL's reader loops over every record (a fuzzed header with 1.6e14 of them ran
// past the fuzzer's 10 s limit). Called where the element's declaration ends: at the
// next element line or at end_header.
template <class Fail>
void refuse_empty_records(const PlyHeader& header, const Fail& fail) {
  if (header.elements.empty()) return;
  const PlyElement& e = header.elements.back();
  if (e.count > 0 && e.properties.empty())
    fail("element '" + e.name + "' has " + std::to_string(e.count) +
         " records but no properties, expected a property line after its element line");
}

}  // namespace

bool PlyElement::fixed_size() const {
  for (const auto& p : properties)
    if (p.is_list) return false;
  return true;
}

std::uint64_t PlyElement::record_size() const {
  std::uint64_t s = 0;
  for (const auto& p : properties) s += static_cast<std::uint64_t>(p.size);
  return s;
}

int PlyElement::index_of(const std::string& property) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property) return static_cast<int>(i);
  return -1;
}

const PlyElement* PlyHeader::vertex() const {
  for (const auto& e : elements)
    if (e.name == "vertex") return &e;
  return nullptr;
}

PlyHeader parse_ply_header(const std::string& bytes, const std::string& source) {
  PlyHeader header;
  std::size_t pos = 0;
  int line_no = 0;
  bool saw_format = false;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(source + ":" + std::to_string(line_no) + ": " + what);
  };
  while (true) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) {
      line_no++;
      fail("the PLY header has no end_header line, expected one before the data");
    }
    std::string line = bytes.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = eol + 1;
    ++line_no;
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (line_no == 1) {
      if (word != "ply") fail("expected 'ply' as the first line of a PLY file, got '" + line.substr(0, 40) + "'");
      continue;
    }
    if (word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string enc, version;
      in >> enc >> version;
      if (saw_format) fail("a second format line");
      if (enc == "ascii")
        header.encoding = PlyEncoding::Ascii;
      else if (enc == "binary_little_endian")
        header.encoding = PlyEncoding::BinaryLittleEndian;
      else if (enc == "binary_big_endian")
        header.encoding = PlyEncoding::BinaryBigEndian;
      else
        fail("unknown PLY format '" + enc + "', expected ascii, binary_little_endian or binary_big_endian");
      saw_format = true;
    } else if (word == "element") {
      refuse_empty_records(header, fail);
      PlyElement e;
      std::string count;
      in >> e.name >> count;
      if (e.name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 19)
        fail("bad element line '" + line + "', expected 'element <name> <count>'");
      e.count = std::stoull(count);
      std::string extra;
      if (in >> extra) fail("bad element line '" + line + "', expected 'element <name> <count>'");
      // Two elements of one name (two vertex lists) are ambiguous; CGAL's reader took the
      // other one than ours (found by tests/fuzz).
      for (const PlyElement& other : header.elements)
        if (other.name == e.name) fail("element '" + e.name + "' declared twice");
      header.elements.push_back(e);
    } else if (word == "property") {
      if (header.elements.empty()) fail("property before any element");
      PlyProperty p;
      std::string type;
      in >> type;
      if (type == "list") {
        std::string count_type, item_type;
        in >> count_type >> item_type >> p.name;
        p.is_list = true;
        p.type = item_type;
        p.count_size = scalar_size(count_type);
        p.size = scalar_size(item_type);
        if (p.count_size == 0 || p.size == 0) fail("unknown list type in '" + line + "'");
      } else {
        in >> p.name;
        p.type = type;
        p.size = scalar_size(type);
        if (p.size == 0) fail("unknown property type '" + type + "'");
      }
      if (p.name.empty()) fail("property without a name");
      // A name twice is ambiguous (which one is x?); CGAL's reader then used another one
      // than ours and called through a null pointer (found by tests/fuzz).
      for (const PlyProperty& q : header.elements.back().properties)
        if (q.name == p.name)
          fail("property '" + p.name + "' declared twice in element '" + header.elements.back().name + "'");
      header.elements.back().properties.push_back(p);
    } else if (word == "end_header") {
      refuse_empty_records(header, fail);
      break;
    } else {
      fail("unexpected '" + word + "' in the PLY header");
    }
  }
  header.data_offset = pos;
  header.header_lines = line_no;
  if (!saw_format) throw InputError(source + ": the PLY header has no format line");
  const PlyElement* v = header.vertex();
  if (!v) throw InputError(source + ": the PLY header declares no vertex element, expected 'element vertex <count>'");
  for (const char* c : {"x", "y", "z"})
    if (v->index_of(c) < 0)
      throw InputError(source + ": the vertex element has no property '" + c + "', expected x, y and z");
  // Coordinates and normals as floating point (CGAL's reader assumes it: an integer x made
  // it call through a null pointer, found by tests/fuzz).
  for (const char* c : {"x", "y", "z", "nx", "ny", "nz"}) {
    const int i = v->index_of(c);
    if (i < 0) continue;
    const PlyProperty& p = v->properties[static_cast<std::size_t>(i)];
    if (p.is_list || (p.type != "float" && p.type != "float32" && p.type != "double" && p.type != "float64"))
      throw InputError(source + ": the vertex property '" + c + "' is " + (p.is_list ? "a list" : p.type) +
                       ", expected float or double");
  }
  return header;
}

}  // namespace mlslice
