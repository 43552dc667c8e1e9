#include "toolpath/seam.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mlslice {

SeamPosition parse_seam_position(const std::string& name) {
  if (name == "aligned") return SeamPosition::Aligned;
  if (name == "nearest") return SeamPosition::Nearest;
  if (name == "rear") return SeamPosition::Rear;
  if (name == "random") return SeamPosition::Random;
  throw std::invalid_argument("unknown seam position '" + name + "', expected aligned, nearest, rear or random");
}

const char* to_string(SeamPosition p) {
  switch (p) {
    case SeamPosition::Aligned:
      return "aligned";
    case SeamPosition::Nearest:
      return "nearest";
    case SeamPosition::Rear:
      return "rear";
    case SeamPosition::Random:
      return "random";
  }
  return "aligned";
}

namespace {

std::size_t nearest_to(const std::vector<Eigen::Vector2d>& loop, const Eigen::Vector2d& q) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < loop.size(); ++i)
    if ((loop[i] - q).squaredNorm() < (loop[best] - q).squaredNorm()) best = i;
  return best;
}

// The point `distance` mm along the loop from vertex i, forward (+1) or backward (-1).
Eigen::Vector2d walk(const std::vector<Eigen::Vector2d>& loop, std::size_t i, int dir, double distance) {
  const std::size_t n = loop.size();
  std::size_t at = i;
  double left = distance;
  for (std::size_t steps = 0; steps < n; ++steps) {
    const std::size_t next = dir > 0 ? (at + 1) % n : (at + n - 1) % n;
    const double len = (loop[next] - loop[at]).norm();
    if (len >= left) return loop[at] + (loop[next] - loop[at]) * (left / len);
    left -= len;
    at = next;
  }
  return loop[at];
}

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

Eigen::Vector2d rear_reference(const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  const Eigen::Vector2d size = max - min;
  return {0.5 * (min.x() + max.x()), max.y() + std::max(size.x(), size.y())};
}

std::size_t seam_vertex(const std::vector<Eigen::Vector2d>& loop, SeamPosition rule, const Eigen::Vector2d& nozzle,
                        const Eigen::Vector2d& rear, std::uint64_t salt, double corner_window) {
  const std::size_t n = loop.size();
  if (n < 2) return 0;
  switch (rule) {
    case SeamPosition::Nearest:
      return nearest_to(loop, nozzle);
    case SeamPosition::Rear:
      return nearest_to(loop, rear);
    case SeamPosition::Random: {
      // The loop's own first vertex enters the hash, so that loops of one layer differ.
      std::uint64_t bits[2];
      std::memcpy(&bits[0], &loop[0].x(), 8);
      std::memcpy(&bits[1], &loop[0].y(), 8);
      return static_cast<std::size_t>(splitmix(splitmix(salt ^ bits[0]) ^ bits[1]) % n);
    }
    case SeamPosition::Aligned: {
      // Signed turn over the window: the angle from the chord (i - w -> i) to (i -> i + w),
      // negative to the right.
      std::size_t best = n;
      double sharpest = -30.0 * M_PI / 180.0;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = loop[i] - walk(loop, i, -1, corner_window);
        const Eigen::Vector2d b = walk(loop, i, +1, corner_window) - loop[i];
        const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
        if (turn < sharpest) sharpest = turn, best = i;
      }
      return best < n ? best : nearest_to(loop, rear);
    }
  }
  return 0;
}

}  // namespace mlslice
