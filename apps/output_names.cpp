#include "apps/output_names.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/input_error.hpp"

namespace mlslice {

std::string expand_output_name(const std::string& pattern, const std::string& input, const std::string& format) {
  std::string name = pattern;
  const std::pair<std::string, std::string> values[] = {{"{stem}", std::filesystem::path(input).stem().string()},
                                                        {"{ext}", format}};
  for (const auto& [key, value] : values)
    for (std::size_t at; (at = name.find(key)) != std::string::npos;) name.replace(at, key.size(), value);
  return name;
}

namespace {

constexpr const char* kOption = "--output-filename-format";

bool is_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

std::string lookup(const std::string& key, const std::string& text, const Settings& values) {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  if (!is_name(key))
    throw InputError(std::string(kOption) + ": '" + text + "' is an expression; only placeholders of one key are " +
                     "replaced here ({layer_height}, [input_filename_base] ...)");
  throw InputError(std::string(kOption) + ": unknown placeholder '" + text +
                   "'; known: input_filename_base, input_filename and the run's settings (--save lists them)");
}

// The name with its extension, if it is one of the output formats', replaced by the
// format's; appended otherwise ("part_7.5s" keeps its ".5s").
std::string with_extension(const std::string& name, const std::string& format) {
  const std::string ext = std::filesystem::path(name).extension().string();
  for (const char* known : {".cli", ".slc", ".svg", ".gcode", ".sl1", ".sl1s"})
    if (ext == known) return name.substr(0, name.size() - ext.size()) + "." + format;
  return name + "." + format;
}

}  // namespace

std::string expand_output_filename_format(const std::string& text, const std::string& input, const std::string& format,
                                          const Settings& settings) {
  Settings values = {{"input_filename_base", std::filesystem::path(input).stem().string()},
                     {"input_filename", std::filesystem::path(input).stem().string() + "." + format}};
  for (const auto& [k, v] : settings) {
    std::string key = k;
    std::replace(key.begin(), key.end(), '-', '_');
    values.emplace_back(key, v);
  }
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const char open = text[i];
    if (open != '[' && open != '{') {
      out += text[i++];
      continue;
    }
    const char close = open == '[' ? ']' : '}';
    const std::size_t end = text.find(close, i + 1);
    if (end == std::string::npos)
      throw InputError(std::string(kOption) + ": '" + text.substr(i) + "' has no closing '" + close + "'");
    out += lookup(text.substr(i + 1, end - i - 1), text.substr(i, end - i + 1), values);
    i = end + 1;
  }
  if (out.find('/') != std::string::npos || out.empty() || out == "." || out == "..")
    throw InputError(std::string(kOption) + ": '" + text + "' makes '" + out + "', not a file name");
  return with_extension(out, format);
}

}  // namespace mlslice
