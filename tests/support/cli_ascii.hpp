#pragma once
// An independent reader of the CLI 2.0 ASCII files mlslice writes ($$LAYER/z and
// $$POLYLINE/id,dir,n,x1,y1,...; coordinates times $$UNITS are mm), for command-line
// tests that check coordinates: it shares no code with io/read_layers.cpp.
#include <Eigen/Core>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace mlslice::test {

struct CliAsciiLayer {
  double z = 0;                                        // mm
  std::vector<std::vector<Eigen::Vector2d>> polylines;  // mm, closing point repeated
};

// Layers of `text` (a whole file); throws std::runtime_error on what it does not expect.
inline std::vector<CliAsciiLayer> parse_cli_ascii(const std::string& text) {
  std::vector<CliAsciiLayer> layers;
  double units = 1.0;
  std::istringstream in(text);
  auto numbers = [](const std::string& rest) {
    std::vector<double> v;
    std::istringstream s(rest);
    for (std::string item; std::getline(s, item, ',');) v.push_back(std::strtod(item.c_str(), nullptr));
    return v;
  };
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("$$UNITS/", 0) == 0) units = std::strtod(line.c_str() + 8, nullptr);
    if (line.rfind("$$LAYER/", 0) == 0) layers.push_back({units * std::strtod(line.c_str() + 8, nullptr), {}});
    if (line.rfind("$$POLYLINE/", 0) == 0) {
      if (layers.empty()) throw std::runtime_error("a polyline before the first layer");
      const std::vector<double> v = numbers(line.substr(11));
      if (v.size() < 3 || v.size() != 3 + 2 * static_cast<std::size_t>(v[2]))
        throw std::runtime_error("a polyline whose count does not match: " + line.substr(0, 60));
      std::vector<Eigen::Vector2d> poly;
      for (std::size_t i = 3; i + 1 < v.size(); i += 2) poly.emplace_back(units * v[i], units * v[i + 1]);
      layers.back().polylines.push_back(poly);
    }
  }
  return layers;
}

}  // namespace mlslice::test
