// Grid maps: the transitions of a per-tet-corner parameterization. A grid map
// sends (u,v,w) to R (u,v,w) + t, R one of the 24 rotations of the cube (a
// signed permutation of determinant +1) and t an integer vector. Integer
// points map to integer points exactly; the maps form a group.
#pragma once
#include <array>
#include <vector>

#include "kernel/parameterization.h"

namespace hexgap {

struct GridMap {
  // Row r of the result is sign[r] * x[perm[r]] + shift[r].
  std::array<int, 3> perm{0, 1, 2};
  std::array<int, 3> sign{1, 1, 1};
  std::array<long, 3> shift{0, 0, 0};

  std::array<long, 3> apply(const std::array<long, 3>& x) const;
  // A floating construction (exact while |x| + |shift| < 2^52 and x has few fractional bits).
  UVW apply(const UVW& x) const;
  bool is_rotation_identity() const {
    return perm == std::array<int, 3>{0, 1, 2} && sign == std::array<int, 3>{1, 1, 1};
  }
  bool is_identity() const { return is_rotation_identity() && shift == std::array<long, 3>{0, 0, 0}; }
  // The output row that input axis a lands on.
  int image_of_axis(int a) const;
  bool operator==(const GridMap& o) const { return perm == o.perm && sign == o.sign && shift == o.shift; }
};

// (a o b)(x) = a(b(x)).
GridMap compose(const GridMap& a, const GridMap& b);
GridMap inverse(const GridMap& m);

// The 24 rotations of the cube group (no translation), the identity first.
const std::vector<GridMap>& cube_rotations();

// Values of magnitude above this make a grid map undecidable here (and a
// tet unusable for extraction): the exact test below relies on it.
constexpr double kMaxGridValue = 1 << 26;

// Exact: m sends x onto y, i.e. sign[r] x[perm[r]] + shift[r] == y[r] for
// every r in exact arithmetic. Finite inputs of magnitude <= kMaxGridValue.
bool maps_exactly(const GridMap& m, const UVW& x, const UVW& y);

}  // namespace hexgap
