// Cells of a uniform grid, for the hashed spatial indexes (self-intersection,
// the Hausdorff screen): a coordinate's cell and one key per cell.
#pragma once
#include <cmath>
#include <cstdint>

namespace hexgap {

constexpr double kGridCellClamp = 1 << 20;  // cell coordinates live in [-2^20, 2^20]

// Monotone (non-decreasing) map from a coordinate to a cell coordinate: two
// overlapping intervals always share a cell, whatever the rounding.
inline long grid_cell(double x, double origin, double cell) {
  double c = std::floor((x - origin) / cell);
  if (!(c >= -kGridCellClamp)) c = -kGridCellClamp;  // also catches NaN from inf - inf
  if (c > kGridCellClamp) c = kGridCellClamp;
  return static_cast<long>(c);
}

// One key per cell (21 bits per clamped coordinate).
inline std::uint64_t grid_cell_key(long i, long j, long k) {
  auto u = [](long v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFFu; };
  return (u(i) << 42) | (u(j) << 21) | u(k);
}

// A uniform grid: an origin, a cell size, each point's cell.
struct GridCell {
  long i, j, k;
  std::uint64_t key() const { return grid_cell_key(i, j, k); }
};

class UniformGrid {
 public:
  UniformGrid() = default;
  UniformGrid(const double origin[3], double cell) : cell_(cell) {
    for (int c = 0; c < 3; ++c) origin_[c] = origin[c];
  }
  template <class P>  // any point with operator[] for its 3 coordinates
  GridCell cell_of(const P& p) const {
    return {grid_cell(p[0], origin_[0], cell_), grid_cell(p[1], origin_[1], cell_), grid_cell(p[2], origin_[2], cell_)};
  }
  double cell() const { return cell_; }

 private:
  double cell_ = 1, origin_[3] = {0, 0, 0};
};

}  // namespace hexgap
