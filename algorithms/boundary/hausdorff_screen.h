// A cheap, floating-point screen of vertex removals against the Hausdorff
// bound of section 3.4. It is a heuristic gate only: refusing a removal
// never breaks the guarantee (the surface only stays nearer the input), and
// accepting one proves nothing, since the restart loop's certified check
// still decides. Its purpose is fewer restarts of the whole pass.
//
// Both directions are sampled:
//  - input to output: sample points of the input surface (the centroids of the
//    imprinted facets and every removed vertex) are owned by the facet nearest
//    them; a removal must keep the points its star owns within eps of one of
//    the new triangles, which then own them;
//  - output to input: the centroid and edge midpoints of each new triangle
//    must lie within eps of the input (a uniform grid over its facets).
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kernel/distance.h"  // point_triangle_distance
#include "kernel/surface.h"

namespace hexgap {

// "Is p within eps of the input surface?", in floating point, over a grid of
// the input's facets (cells of size eps or more).
class InputProximity {
 public:
  InputProximity(const PolySurface& input, double eps);
  bool near(Vec3 p) const;
  // The samples of a triangle the screen tries: its centroid and edge midpoints all near.
  bool triangle_near(Vec3 a, Vec3 b, Vec3 c) const;
  const PolySurface& surface() const { return input_; }

 private:
  using CellKey = std::uint64_t;  // grid_cell_key (kernel/grid_cells.h)
  const PolySurface& input_;
  double eps_, cell_ = 1;
  double origin_[3] = {0, 0, 0};
  std::unordered_map<CellKey, std::vector<Index>> grid_;
  std::vector<Index> oversized_;  // facets spanning too many cells: always tried
};

// The screen's state over one pass: the sample points each store facet owns.
class RemovalScreen {
 public:
  // `facets`: the store's facets at the start of the pass (dead ones empty),
  // each owning its centroid.
  RemovalScreen(const InputProximity& input, double eps, const std::vector<std::vector<Index>>& facets,
                const std::vector<Vec3>& points);
  // True when removing vertex v, replacing facets `star` by `tris`, passes
  // the screen; then the owners are prepared for commit().
  bool accepts(Index v, const std::vector<Index>& star, const std::vector<std::array<Index, 3>>& tris);
  // The same for facets `old` replaced by `tris` over the same corners (an
  // edge flip): no vertex goes, so only the points they own are kept near.
  bool accepts_replacement(const std::vector<Index>& old, const std::vector<std::array<Index, 3>>& tris);
  // After accepts(): when the removal leaves a quad chart as two triangles on
  // its four corners, the output holds the quad, whose other diagonal moves
  // the surface too. True when both triangulations of `corners` keep the
  // points the chart will own (those of the new triangles `in_chart`, indices
  // into the accepted `tris`, and of its untouched facets `others`) within
  // eps, and their samples lie within eps of the input.
  bool quad_stays_near(const std::array<Index, 4>& corners, const std::vector<int>& in_chart,
                       const std::vector<Index>& others) const;
  // Records the accepted removal: the new facets are first_new, first_new+1, ...
  void commit(const std::vector<Index>& star, Index first_new, std::size_t new_count);

 private:
  const InputProximity& input_;
  double eps_;
  const std::vector<Vec3>& P_;
  std::vector<std::vector<Vec3>> owned_by_;
  std::vector<Vec3> owned_;
  std::vector<int> owner_;
  // accepts() and accepts_replacement() after owned_ is seeded.
  bool owned_and_new_stay_near(const std::vector<Index>& star, const std::vector<std::array<Index, 3>>& tris);
};

}  // namespace hexgap
