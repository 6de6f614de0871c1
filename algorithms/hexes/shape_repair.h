// Candidate hexes that fail the shape filter, mended by moving their free
// corners before the filter runs.
//
// Where a §3 quad anchors a hex's outer face on the boundary, the anchored
// corners sit where the surface is, while the corners below come from the
// map, which a patch completion or a rounding may have squeezed there: the
// hex fails well_shaped (bunny at the default size: 169 of the 1,931 boundary
// quads lost that way). Each unanchored corner of a failing candidate is
// tried at fractions (3, 2, 1, 1/2, 1/4) of the way to the mean of its
// neighbours along the candidates' edges (a Laplacian step over the cell
// complex; beyond 1, because the lateral neighbours hold the mean near the
// vertex). The best position is kept, and only when no candidate around the
// vertex that was positive and well shaped stops being so (one at a scaled
// Jacobian of 0.95 or more stays there, one below loses at most 0.05), and
// either more of them become so or the worst of them improves. The positions
// are floating constructions; positivity is decided exactly (positive_hex),
// and the filters after this step decide again.
#pragma once
#include <array>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

struct ShapeRepairStats {
  std::size_t failing = 0;  // candidates not well shaped before
  std::size_t mended = 0;   // of those, well shaped after
  std::size_t moves = 0;    // vertex moves kept
};

// `anchored[v]`: v stays. Candidates may be in either orientation (a
// parameterization that reverses it gives the mirrored order; both are
// tried, as the shape filter does). `passes` bounds the work: each pass
// visits every free corner of a failing candidate once.
ShapeRepairStats repair_hex_shapes(std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& candidates,
                                   const std::vector<char>& anchored, double max_condition, int passes = 3);

}  // namespace hexgap
