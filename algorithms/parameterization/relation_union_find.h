// Disjoint sets of scalar unknowns tied by relations x_a = s * x_b + o, with
// s = +1 or -1 and o an integer (held in a double, exact below 2^53): the
// corner values of a grid map glued across faces, where a transition is a
// signed permutation of the coordinates plus an integer shift. Every scalar
// is expressed through its set's root; a relation between two scalars of one
// set is accepted only when it is the one already implied (exact equality,
// so a loop around a singular edge is refused instead of bending the grid).
#pragma once
#include <cstdint>
#include <numeric>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

class RelationUnionFind {
 public:
  // x = sign * x_root + offset.
  struct Expr {
    Index root;
    int sign;
    double offset;
  };

  explicit RelationUnionFind(std::size_t n) : parent_(n), sign_(n, 1), offset_(n, 0) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  Expr find(Index x) {
    // Collect the path, then compress it onto the root.
    path_.clear();
    while (parent_[x] != x) {
      path_.push_back(x);
      x = parent_[x];
    }
    const Index root = x;
    // Walk back from the node nearest the root: each node's relation to the
    // root is its relation to its parent composed with the parent's.
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      const Index y = *it, p = parent_[y];
      if (p != root) {
        offset_[y] = sign_[y] * offset_[p] + offset_[y];
        sign_[y] = static_cast<std::int8_t>(sign_[y] * sign_[p]);
      }
      parent_[y] = root;
    }
    return path_.empty() ? Expr{root, 1, 0.0} : Expr{root, sign_[path_.front()], offset_[path_.front()]};
  }

  // Imposes x_a = s * x_b + o; false (and no change) when a and b are in one
  // set with a different relation.
  bool relate(Index a, Index b, int s, double o) {
    const Expr ea = find(a), eb = find(b);
    // x_a = sa*ra + oa, x_b = sb*rb + ob, so sa*ra + oa = s*(sb*rb + ob) + o.
    const int k = ea.sign * s * eb.sign;  // ra = k * rb + c
    const double c = ea.sign * (s * eb.offset + o - ea.offset);
    if (ea.root == eb.root) return k == 1 && c == 0;
    parent_[ea.root] = eb.root;
    sign_[ea.root] = static_cast<std::int8_t>(k);
    offset_[ea.root] = c;
    return true;
  }

  bool same_set(Index a, Index b) { return find(a).root == find(b).root; }

  // Compresses every path onto its root, so that flat() reads any scalar's
  // relation in place (no copy of the sets: 16 bytes a scalar at 10M tets
  // is 1.9 GB) until the next relate().
  void flatten() {
    for (std::size_t x = 0; x < parent_.size(); ++x) find(static_cast<Index>(x));
  }
  // x's relation to its root; exact only after flatten(), with no relate() since.
  Expr flat(Index x) const { return parent_[x] == x ? Expr{x, 1, 0.0} : Expr{parent_[x], sign_[x], offset_[x]}; }

 private:
  std::vector<Index> parent_;
  std::vector<std::int8_t> sign_;  // +1 or -1
  std::vector<double> offset_;
  std::vector<Index> path_;
};

}  // namespace hexgap
