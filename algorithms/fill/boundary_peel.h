// After §6's fill: void tets flat to rounding that lie on the output
// boundary, peeled off it.
//
// TetGen sometimes leaves a tet whose faces on the output boundary are
// nearly coplanar with its other faces: it fills only the fold of a nearly
// flat piece of the boundary (two triangles whose shared edge is not the one
// TetGen wanted, a vertex of degree three lying in its neighbours' plane, or
// a pushed hex corner on a boundary triangle's plane). No move inside the
// void removes it (its boundary faces stay, fill/void_optimise.h), and
// solvers refuse it (CalculiX: "nonpositive Jacobian"). Peeling removes it
// and gives the boundary its other faces instead.
//
// Conditions, each checked:
//  - a scaled Jacobian below kFlatTetJacobian (floating point: it only picks
//    candidates);
//  - one, two or three faces among the output boundary's triangles, the
//    others shared with void tets;
//  - the boundary stays a closed 2-manifold: with one, the corner off it is
//    on no boundary facet yet; with two, their shared edge belongs to no
//    other cell and the new edge to no boundary facet yet; with three, their
//    common vertex belongs to no other cell or facet;
//  - the old faces and the new ones are certified within `slack` of each
//    other (robust/hausdorff.h), so the boundary moves by at most `slack`:
//    the caller certified it `slack` closer than its promise;
//  - peeled tets share no vertex.
#pragma once
#include <cstddef>

#include "kernel/cell_mesh.h"

namespace hexgap {

struct PeelStats {
  std::size_t peeled = 0;
  double volume = 0;  // floating sum of the peeled tets' volumes
};

// Works on mesh's tets and its boundary triangles (every one of `triangles`,
// as the fill writes them; the new faces take the tag of the tet's first
// boundary face); a vertex left unused stays until remove_unused_points.
PeelStats peel_flat_boundary_tets(CellMesh& mesh, double slack);

}  // namespace hexgap
