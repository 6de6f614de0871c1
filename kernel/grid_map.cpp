#include "kernel/grid_map.h"

#include <cmath>

namespace hexgap {

std::array<long, 3> GridMap::apply(const std::array<long, 3>& x) const {
  std::array<long, 3> y{};
  for (int r = 0; r < 3; ++r) y[r] = sign[r] * x[perm[r]] + shift[r];
  return y;
}

UVW GridMap::apply(const UVW& x) const {
  UVW y{};
  for (int r = 0; r < 3; ++r) y[r] = sign[r] * x[perm[r]] + static_cast<double>(shift[r]);
  return y;
}

int GridMap::image_of_axis(int a) const {
  for (int r = 0; r < 3; ++r)
    if (perm[r] == a) return r;
  return -1;
}

GridMap compose(const GridMap& a, const GridMap& b) {
  GridMap c;
  for (int r = 0; r < 3; ++r) {
    c.perm[r] = b.perm[a.perm[r]];
    c.sign[r] = a.sign[r] * b.sign[a.perm[r]];
    c.shift[r] = a.sign[r] * b.shift[a.perm[r]] + a.shift[r];
  }
  return c;
}

GridMap inverse(const GridMap& m) {
  // y[r] = s[r] x[p[r]] + t[r]  =>  x[p[r]] = s[r] (y[r] - t[r]).
  GridMap g;
  for (int r = 0; r < 3; ++r) {
    g.perm[m.perm[r]] = r;
    g.sign[m.perm[r]] = m.sign[r];
    g.shift[m.perm[r]] = -m.sign[r] * m.shift[r];
  }
  return g;
}

const std::vector<GridMap>& cube_rotations() {
  static const std::vector<GridMap> rotations = [] {
    std::vector<GridMap> out;
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (int p = 0; p < 6; ++p)
      for (int s = 0; s < 8; ++s) {
        // Determinant +1: an odd permutation needs an odd number of sign flips.
        const int minus = (s & 1) + ((s >> 1) & 1) + ((s >> 2) & 1);
        if ((minus % 2 == 1) != (p >= 3)) continue;
        GridMap g;
        for (int r = 0; r < 3; ++r) {
          g.perm[r] = perms[p][r];
          g.sign[r] = (s >> r) & 1 ? -1 : 1;
        }
        out.push_back(g);
      }
    return out;
  }();
  return rotations;
}

namespace {
// a - b == n exactly (Knuth's two-sum: the rounded difference and its error).
bool difference_is(double a, double b, double n) {
  const double d = a - b;
  const double bb = d - a;
  const double err = (a - (d - bb)) + (-b - bb);
  return err == 0 && d == n;
}
}  // namespace

bool maps_exactly(const GridMap& m, const UVW& x, const UVW& y) {
  for (int r = 0; r < 3; ++r) {
    const double sx = m.sign[r] * x[m.perm[r]];  // negation is exact
    if (!std::isfinite(sx) || !std::isfinite(y[r]) || std::fabs(sx) > kMaxGridValue || std::fabs(y[r]) > kMaxGridValue)
      return false;
    // |y - sx| < 2^27: the two-sum error is exact, and a non-zero error is
    // below one unit, so the exact difference is an integer only when the
    // error is zero and the rounded difference is that integer.
    if (!difference_is(y[r], sx, static_cast<double>(m.shift[r]))) return false;
  }
  return true;
}

}  // namespace hexgap
