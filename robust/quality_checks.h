// The validator's quality checks: what a solver would reject although the
// mesh is valid. Reported beside the validity checks; they fail a mesh only
// when asked (`hexgap validate --strict`). Combinatorial, but for
// flat_tets, a floating-point measure that decides no topology.
#pragma once
#include "kernel/cell_mesh.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap {

//  quality.quad_corner_tets  no tet whose four vertices are the four corners
//                            of one hex's quad face (the flat warp between a
//                            non-planar quad and its two triangles)
CheckResult quad_corner_tets(const CellMesh& mesh, std::size_t max_examples = 10);

//  quality.flat_tets         no tet with a scaled Jacobian below kFlatTetJacobian:
//                            positive, but so flat that a solver's
//                            floating-point Jacobian on it is mostly rounding
//                            (measured: CalculiX refuses tets near 1e-16)
constexpr double kFlatTetJacobian = 1e-6;
CheckResult flat_tets(const CellMesh& mesh, std::size_t max_examples = 10);

// Every quality check above, in order.
std::vector<CheckResult> quality_checks(const CellMesh& mesh, std::size_t max_examples = 10);

}  // namespace hexgap
