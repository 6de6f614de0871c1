// An analytic parameterization for parts whose faces follow the axes: u, v, w
// are the coordinates divided by the target hex edge, the same in every tet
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
