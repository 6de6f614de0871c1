// How an output is judged: the share of its volume in hexes and of its
// boundary's area in quads, and the score that weighs them. Floating point:
// choices between validated meshes, never a decision of validity.
#pragma once
#include "kernel/cell_mesh.h"

namespace hexgap {

// The share of the volume in hexes (cell volumes, floating sums).
double hex_volume_share(const CellMesh& mesh);
// The share of the boundary's area in quads, as `hexgap validate` measures
// it (hybrid interfaces are inside, not on the boundary).
double boundary_quad_area_share(const CellMesh& mesh);

// How two valid outputs are compared (--param auto's candidates; the
// quad-dominant boundary against the input's): the share of the volume in
// hexes plus kBoundaryQuadWeight times the share of the boundary's area in
// quads (docs/decisions/015-hexes-and-boundary-quads.md).
constexpr double kBoundaryQuadWeight = 0.5;
inline double output_score(double hex_volume_share, double boundary_quad_area_share) {
  return hex_volume_share + kBoundaryQuadWeight * boundary_quad_area_share;
}

}  // namespace hexgap
