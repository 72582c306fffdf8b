// Disjoint sets over the indices 0..n-1, shared by the stages that group things by a relation
// (segments, patches, corners, runs).
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace popcard::detail {

struct UnionFind {
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t(0)); }
  /// The representative of i's set (path halving).
  size_t find(size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  /// Merges the sets of a and b; the representative of b's set represents both.
  void join(size_t a, size_t b) { parent[find(a)] = find(b); }
  std::vector<size_t> parent;
};

}  // namespace popcard::detail
