// Disjoint sets over 0..n-1 with path halving (combinatorial helper).
#pragma once
#include <numeric>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  Index find(Index x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(Index a, Index b) { parent_[find(a)] = find(b); }

 private:
  std::vector<Index> parent_;
};

}  // namespace hexgap
