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

}  // namespace hexgap
