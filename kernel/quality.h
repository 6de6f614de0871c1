// Floating-point shape measures (constructions, reported only; no decision
// is taken on them in kernel/ or robust/).
#pragma once
#include "kernel/cell_mesh.h"

namespace hexgap {

// Verdict-style scaled Jacobian: the minimum over the corner tets of the cell
// (cells.h corner_tets) of det(e1,e2,e3)/(|e1||e2||e3|), with the tet value
// scaled by sqrt(2) so that a regular tet scores 1. In [-1, 1].
double scaled_jacobian(const CellMesh& mesh, CellType t, std::size_t i);

}  // namespace hexgap
