#pragma once
// Disjoint sets over 0..n-1 with path halving; join keeps the smaller index as the root,
// so roots (and anything numbered by them) do not depend on the order of the joins.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace mlslice {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::size_t sets() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < parent.size(); ++i) n += find(i) == i;
    return n;
  }
};

}  // namespace mlslice
