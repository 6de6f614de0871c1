// How an output is judged: the share of its volume in hexes and of its
// boundary's area in quads, and the score that weighs them. Floating point:
// choices between validated meshes, never a decision of validity.
#pragma once
#include "robust/cell_mesh_checks.h"

namespace hexgap {

// The two shares, read from the validation of the output (the one every
// hex-dominant result passes before it is kept, so nothing is measured twice).
// A tet baseline has neither: both 0.
struct OutputShares {
  double hex_volume = 0;          // of the cells' volume (floating sums)
  double boundary_quad_area = 0;  // of the boundary's area, as `hexgap validate` measures it
};
OutputShares output_shares(const CellMeshValidation& validation);

// How two valid outputs are compared (--param auto's candidates; the
// quad-dominant boundary against the input's): the share of the volume in
// hexes plus kBoundaryQuadWeight times the share of the boundary's area in
// quads (docs/decisions/015-hexes-and-boundary-quads.md).
constexpr double kBoundaryQuadWeight = 0.5;
inline double output_score(double hex_volume_share, double boundary_quad_area_share) {
  return hex_volume_share + kBoundaryQuadWeight * boundary_quad_area_share;
}
inline double output_score(const OutputShares& s) { return output_score(s.hex_volume, s.boundary_quad_area); }

}  // namespace hexgap
