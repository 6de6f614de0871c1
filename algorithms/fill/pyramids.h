// --conforming: a pyramid on each hex quad of the void interface, so that
// every face of the final mesh matches (triangles against triangles). Apexes
// are floating constructions (the quad's centre moved into the void by a
// third of its mean edge); every decision is exact: a pyramid is kept only
// when it is strictly positive and the new void boundary stays free of
// crossings; conflicting pyramids are removed until none remain (each round
// removes at least one: rounds <= quads + 1). A quad without a pyramid stays
// a hybrid interface.
#pragma once
#include <vector>

#include "algorithms/void/void_boundary.h"
#include "kernel/cell_mesh.h"

namespace hexgap {

struct PyramidLayer {
  VoidBoundary void_surface;                   // interface quads replaced by pyramid sides
  std::vector<std::array<Index, 5>> pyramids;  // indices into void_surface.surface.points
  std::size_t kept_hybrid = 0, rounds = 0;
};

PyramidLayer add_pyramids(const VoidBoundary& v);

// Exact: every corner tet of the pyramid (cells.h order) strictly positive.
bool positive_pyramid(const std::vector<Vec3>& points, const std::array<Index, 5>& pyramid);

// Without new points: a hybrid quad (ref kHybridInterfaceRef, oriented out of
// its hex) whose two triangles are faces of two void tets with the same
// fourth vertex is the base of the pyramid those two tets form. When that
// pyramid is strictly positive (exact), the tets become it (ref 1) and the
// quad is no longer hybrid: its hex face now meets a quad. Combinatorial and
// exact; the cells keep the same volume (the tets' split of the quad is the
// pyramid's), so the volume invariant is unchanged.
struct TetPairPyramids {
  std::size_t pyramids = 0;
  double volume = 0;  // of the tets turned into pyramids (floating sum)
};
TetPairPyramids pyramids_from_tet_pairs(CellMesh& mesh, int hybrid_ref);

}  // namespace hexgap
