// The validator's quality checks: what a solver would reject although the
// mesh is valid. Reported beside the validity checks; they fail a mesh only
// when asked (`hexgap validate --strict`). Combinatorial.
#pragma once
#include "kernel/cell_mesh.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap {

//  quality.quad_corner_tets  no tet whose four vertices are the four corners
//                            of one hex's quad face (the flat warp between a
//                            non-planar quad and its two triangles)
CheckResult quad_corner_tets(const CellMesh& mesh, std::size_t max_examples = 10);

// Every quality check above, in order.
std::vector<CheckResult> quality_checks(const CellMesh& mesh, std::size_t max_examples = 10);

}  // namespace hexgap
