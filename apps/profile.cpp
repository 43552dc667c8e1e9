#include "apps/profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/input_error.hpp"

namespace mlslice {

namespace {

constexpr const char* kPrusaSlicerKeys[] = {
#include "apps/prusaslicer_keys.inc"
};

// Keys whose PrusaSlicer value is the G-code text, where the command line's option takes a
// file: kept as text for the templates.
constexpr const char* kTextKeys[] = {"start_gcode", "end_gcode", "before_layer_gcode", "layer_gcode"};
// PrusaSlicer keys whose percentage mlslice takes as a fraction of the same thing.
constexpr const char* kFractionKeys[] = {"infill_overlap"};
// PrusaSlicer's speeds that may be a percentage of another (apps/fdm_options.cpp resolves
// them): checked here as a number or a number with '%', so that a bad one names the line.
constexpr const char* kSpeedOrPercentKeys[] = {"external_perimeter_speed", "solid_infill_speed",
                                               "top_solid_infill_speed", "first_layer_speed"};
// Suggestions no farther than this many edits (a typo, not another word).
constexpr std::size_t kMaxSuggestionEdits = 2;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// PrusaSlicer's escapes in one-line values: \n, \r, \t, \\, \" .
std::string unescape(const std::string& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != '\\' || i + 1 == v.size()) {
      out += v[i];
      continue;
    }
    const char c = v[++i];
    out += c == 'n' ? '\n' : c == 'r' ? '\r' : c == 't' ? '\t' : c;
  }
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The known key (PrusaSlicer's or an option's, '_' spelling) nearest to `key`, or "".
std::string closest_key(const std::string& key, const boost::program_options::options_description& options) {
  std::string best;
  std::size_t best_d = kMaxSuggestionEdits + 1;
  auto consider = [&](std::string k) {
    std::replace(k.begin(), k.end(), '-', '_');
    if (const std::size_t d = edit_distance(key, k); d < best_d) best_d = d, best = k;
  };
  for (const char* k : kPrusaSlicerKeys) consider(k);
  for (const auto& o : options.options()) consider(o->long_name());
  return best;
}

bool listed(const char* const* begin, const char* const* end, const std::string& key) {
  return std::any_of(begin, end, [&](const char* k) { return key == k; });
}

// The value as the option takes it: the first of a PrusaSlicer list ("0.8,0.8": per
// extruder, or normal and silent mode) for a numeric option, a percentage as a fraction
// for the keys that mean one.
std::string option_value(const std::string& key, const std::string& value, bool numeric, const std::string& where) {
  if (listed(std::begin(kSpeedOrPercentKeys), std::end(kSpeedOrPercentKeys), key)) {
    std::string v = value;
    if (!v.empty() && v.back() == '%') v.pop_back();
    char* end = nullptr;
    const double number = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(number) || !(number > 0))
      throw InputError(where + ": " + key + " = " + value + ": expected a positive speed in mm/s or a percentage");
    return value;
  }
  if (!numeric) return value;
  std::string v = value.substr(0, value.find(','));
  const bool percent = !v.empty() && v.back() == '%';
  if (percent && !listed(std::begin(kFractionKeys), std::end(kFractionKeys), key))
    throw InputError(where + ": " + key + " = " + value + ": a percentage is not taken here, expected a number");
  if (percent) v.pop_back();
  char* end = nullptr;
  const double number = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(number))
    throw InputError(where + ": " + key + " = " + value + ": expected a number");
  return percent ? std::to_string(number / 100.0) : v;
}

bool is_numeric(const boost::program_options::option_description& o) {
  const auto* typed = dynamic_cast<const boost::program_options::typed_value_base*>(o.semantic().get());
  if (!typed) return false;
  const std::type_info& t = typed->value_type();
  return t == typeid(double) || t == typeid(int) || t == typeid(unsigned);
}

}  // namespace

bool is_prusaslicer_key(const std::string& key) {
  return std::binary_search(std::begin(kPrusaSlicerKeys), std::end(kPrusaSlicerKeys), key,
                            [](const std::string& a, const std::string& b) { return a < b; });
}

std::vector<std::string> profile_tokens(const std::string& path,
                                        const boost::program_options::options_description& options,
                                        LoadedProfile& loaded) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the profile");
  std::vector<std::string> tokens;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';' || t[0] == '[') continue;
    const auto eq = t.find('=');
    const std::string where = path + ":" + std::to_string(number);
    if (eq == std::string::npos) throw InputError(where + ": expected key = value, got '" + t + "'");
    std::string key = trim(t.substr(0, eq));
    const std::string value = trim(t.substr(eq + 1));
    std::replace(key.begin(), key.end(), '-', '_');
    const bool seen = std::any_of(loaded.values.begin(), loaded.values.end(), [&](const auto& kv) { return kv.first == key; });
    if (!seen) loaded.values.emplace_back(key, unescape(value));
    if (listed(std::begin(kTextKeys), std::end(kTextKeys), key)) {
      const std::pair<std::string*, std::string*> text =
          key == "start_gcode"          ? std::pair{&loaded.start_gcode, &loaded.start_gcode_from}
          : key == "end_gcode"          ? std::pair{&loaded.end_gcode, &loaded.end_gcode_from}
          : key == "before_layer_gcode" ? std::pair{&loaded.before_layer_gcode, &loaded.before_layer_gcode_from}
                                        : std::pair{&loaded.layer_gcode, &loaded.layer_gcode_from};
      if (text.second->empty()) *text.first = unescape(value), *text.second = path;
      continue;
    }
    std::string dashed = key;
    std::replace(dashed.begin(), dashed.end(), '_', '-');
    const auto* option = options.find_nothrow(dashed, false);
    if (dashed == "load" || dashed == "input" || dashed == "help" || option == nullptr) {
      if (is_prusaslicer_key(key)) {
        if (std::find(loaded.ignored.begin(), loaded.ignored.end(), key) == loaded.ignored.end())
          loaded.ignored.push_back(key);
        continue;
      }
      const std::string near = closest_key(key, options);
      throw InputError(where + ": unknown key '" + key + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    if (option->semantic()->max_tokens() == 0) {  // a switch
      if (value == "1" || value == "true")
        tokens.push_back("--" + dashed);
      else if (value != "0" && value != "false")
        throw InputError(where + ": " + key + " expects 0 or 1, got '" + value + "'");
      continue;
    }
    tokens.push_back("--" + dashed + "=" + option_value(key, value, is_numeric(*option), where));
  }
  if (in.bad()) throw InputError(path + ": read error");
  return tokens;
}

}  // namespace mlslice
