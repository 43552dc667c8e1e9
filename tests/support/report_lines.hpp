#pragma once
// The "key word word ..." lines that the tests' Python checkers print (check_gcode.py,
// check_gcode_host.py, check_sl1.py): the words after `key`, one entry per line with it.
#include <sstream>
#include <string>
#include <vector>

namespace mlslice::test {

inline std::vector<std::vector<std::string>> report_lines(const std::string& report, const std::string& key) {
  std::vector<std::vector<std::string>> found;
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string k;
    l >> k;
    if (k != key) continue;
    found.emplace_back();
    for (std::string x; l >> x;) found.back().push_back(x);
  }
  return found;
}

// The words of the first line with `key` (none: empty).
inline std::vector<std::string> report_field(const std::string& report, const std::string& key) {
  const auto all = report_lines(report, key);
  return all.empty() ? std::vector<std::string>{} : all.front();
}

}  // namespace mlslice::test
