// Interior edges that bridge the boundary, split at their midpoints.
//
// A tet whose four vertices all lie on the boundary (TetGen makes one
// wherever a tet caps a convex bend: two faces on the boundary, or an edge
// across a thin part) has no vertex an integer-grid map can move: with its
// faces on one boundary patch it is flat in (u,v,w), and its boundary
// triangle is lost to §3 with the unit squares around it (bunny at the
// default size: 421 of the 611 invalid boundary triangles). Every such tet
// has an interior edge between two boundary vertices; splitting each one at
// its midpoint gives every tet a vertex off the boundary, and changes no
// boundary triangle, feature edge or corner.
#pragma once
#include <cstddef>

#include "kernel/tet_mesh.h"

namespace hexgap {

struct BridgeSplitStats {
  std::size_t edges_split = 0;
  std::size_t edges_kept = 0;  // a half would not be strictly positive (exact orient3d): left whole
  std::size_t tets_added = 0;
};

// Splits, in place, every interior edge whose two ends are boundary vertices.
// Each tet around the edge becomes two, both checked strictly positive with
// exact orient3d before anything changes (else the edge stays). New points
// follow the old ones; new tets follow the old ones and copy their refs; the
// boundary triangles and feature tags keep their indices. Precondition: a
// checked tet mesh (check_tet_mesh).
BridgeSplitStats split_boundary_bridges(TetMesh& mesh);

}  // namespace hexgap
