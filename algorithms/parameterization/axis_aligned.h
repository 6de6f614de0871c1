// An analytic parameterization for parts whose faces follow the axes: u, v, w
// are the coordinates from the bounding box's corner divided by a per-axis
// edge (the one closest to the target that fits a whole number of cells
// across the box, so the box's faces are integer isovalues), the same in every tet
// (identity transitions), every facet valid. It stands in for the frame field
// and global parameterization (issue 5) on axis-aligned CAD-like parts and in
// tests; it is never chosen silently for a user's model (`--param axis`).
#pragma once
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

// Precondition: hex_edge > 0 and finite.
Parameterization axis_aligned_parameterization(const TetMesh& mesh, double hex_edge);

}  // namespace hexgap
