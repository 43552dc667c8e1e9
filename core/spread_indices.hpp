#pragma once
// Indices of `count` probes spread evenly over `n` items (all n when n <= count): probe k
// is item k·n / count. For tests that ask a loop, a contour or a component at a fixed
// number of points whatever its length.
#include <cstddef>
#include <vector>

namespace mlslice {

inline std::vector<std::size_t> spread_indices(std::size_t n, std::size_t count) {
  std::vector<std::size_t> out;
  const std::size_t m = n < count ? n : count;
  out.reserve(m);
  for (std::size_t k = 0; k < m; ++k) out.push_back(k * n / m);
  return out;
}

}  // namespace mlslice
