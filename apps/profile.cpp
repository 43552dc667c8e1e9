#include "apps/profile.hpp"

#include <algorithm>
#include <fstream>

#include "core/input_error.hpp"

namespace mlslice {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::vector<std::string> profile_tokens(const std::string& path,
                                        const boost::program_options::options_description& options) {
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
    std::replace(key.begin(), key.end(), '_', '-');
    const auto* option = options.find_nothrow(key, false);
    if (key == "load" || key == "input" || key == "help" || option == nullptr)
      throw InputError(where + ": unknown key '" + trim(t.substr(0, eq)) + "'");
    if (option->semantic()->max_tokens() == 0) {  // a switch
      if (value == "1" || value == "true")
        tokens.push_back("--" + key);
      else if (value != "0" && value != "false")
        throw InputError(where + ": " + key + " expects 0 or 1, got '" + value + "'");
      continue;
    }
    tokens.push_back("--" + key + "=" + value);
  }
  if (in.bad()) throw InputError(path + ": read error");
  return tokens;
}

}  // namespace mlslice
