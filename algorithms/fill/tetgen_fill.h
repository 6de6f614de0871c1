// §6: fill the void with TetGen (contained, -pY: the void boundary is kept,
// each interface quad comes back as two triangles on its four vertices), then
// assemble hexes and void tets into one mesh. The interface quads against two
// triangles are hexgap's documented hybrid interface (DESIGN.md guarantee 2).
#pragma once
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "algorithms/void/void_boundary.h"
#include "kernel/cell_mesh.h"
#include "kernel/result.h"

namespace hexgap {

// Reference of the quads that record the hybrid interface in output files.
constexpr int kHybridInterfaceRef = 2;

struct FilledMesh {
  CellMesh mesh;                 // tets of the void + hexes; boundary facets of the quad-dominant boundary
  std::size_t void_tets = 0, pyramids = 0;
  bool plain_retry = false;      // TetGen with refinement failed; the void was filled without (-pY)
  std::size_t hybrid_interfaces = 0;
  double void_volume = 0;        // floating sums, for the volume invariant:
  double hex_volume = 0;         // hexes (and pyramids) as polyhedra, their faces split as the void's
  double boundary_volume = 0;    // enclosed by the output's boundary (quads split as everywhere: split_quad)
  // Sum over interface quads (hybrid ones and pyramid bases) of the volume of
  // the tet on their 4 corners: it bounds the volume between any two of their
  // surfaces (two diagonal splits, the hex's bilinear face), so the cells'
  // volumes add up to the input volume within it.
  double interface_warp_volume = 0;
};

// Errors (an invalid void surface, a TetGen failure) are returned, never
// swallowed: the caller falls back to the tet baseline.
// `pyramids` (optional, from add_pyramids, indices into void_surface's points)
// become cells of the result.
// An empty void (hexes fill the whole domain) needs no TetGen run.
// `boundary_steiner` (optional) receives the Steiner points TetGen put on the
// void's boundary when that is why it failed (tetgen_contained.h).
Result<FilledMesh> fill_void(const VoidBoundary& void_surface, const HexExtraction& hexes,
                             const PolySurface& quad_boundary, const TetgenOptions& options,
                             const std::vector<std::array<Index, 5>>* pyramids = nullptr,
                             std::vector<Vec3>* boundary_steiner = nullptr);

}  // namespace hexgap
