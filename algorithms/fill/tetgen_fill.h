// §6: fill the void with TetGen (contained, -pY: the void boundary is kept,
// each interface quad comes back as two triangles on its four vertices), then
// assemble hexes and void tets into one mesh. The interface quads against two
// triangles are hexgap's documented hybrid interface (DESIGN.md guarantee 2).
#pragma once
#include "algorithms/fill/lattice_points.h"
#include "algorithms/fill/void_optimise.h"
#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "algorithms/void/void_boundary.h"
#include "kernel/cell_mesh.h"
#include "kernel/result.h"

namespace hexgap {

// Reference of the quads that record the hybrid interface in output files.
constexpr int kHybridInterfaceRef = 2;
// Reference of the hexes recombined from void tets (§6.1); extracted hexes have 1.
constexpr int kRecombinedHexRef = 3;

// §6.1 (--fill recombine): points on the local hex grid inside the void
// (lattice_points.h), then hexes recombined from its tets (recombine.h).
struct RecombineRequest {
  FrameSampler frames;
  double hex_edge = 0;
  double max_condition = 10;  // as the extracted hexes'
  // Wall-clock limit of the TetGen call with the lattice points (0: the
  // void's); past it the void is filled without them. An improvement gets a
  // smaller budget: TetGen's refinement measured looping on one such call.
  double tetgen_seconds = 0;
  // TetGen's quality bound in that call (at least this radius-edge ratio,
  // TetGen's own default): with the void's 1.5 the refinement looped on the
  // built-in part's void (stopped after 10 s), with 2.0 that run took 3.6 s; the
  // shared models' shares moved by -0.2 to +1.3 points (docs/architecture.md).
  double radius_edge = 2.0;
};

struct RecombineStats {
  std::size_t lattice_points = 0, seeds = 0, candidates = 0, hexes = 0;
  std::size_t lattice_points_used = 0;  // vertices of the void's tets (the others fell outside it)
  std::size_t points_near_surface = 0, points_near_point = 0, points_crossing = 0;  // front steps refused
  std::size_t refused_tiling = 0, refused_shape = 0, refused_boundary = 0, refused_conflict = 0;
  std::size_t given_back =
      0;  // --conforming: returned to the void so that it stays a valid boundary (absorb_recombined.h)
  bool capped = false;
  std::string fallback;  // why the void was filled without the lattice points, when it was
};

struct FilledMesh {
  CellMesh mesh;                            // tets of the void + hexes; boundary facets of the quad-dominant boundary
  std::size_t void_tets = 0, pyramids = 0;  // pyramids: --conforming's and paired_pyramids
  std::size_t paired_pyramids = 0;          // two void tets on a hybrid quad closing a pyramid on it (pyramids.h)
  std::size_t warp_tets_removed = 0;        // void tets on a hex quad's four corners, removed (tetgen_fill.cpp)
  std::size_t boundary_warp_tets_removed = 0;  // ... on an output-boundary quad's, its triangles re-split
  std::size_t boundary_peeled = 0;             // flat tets peeled off the boundary (boundary_peel.h)
  VoidOptimiseStats void_optimisation;         // filled by the caller that optimises (void_fill_rounds.cpp)
  bool plain_retry = false;                    // TetGen with refinement failed; the void was filled without (-pY)
  std::size_t hybrid_interfaces = 0;
  double void_volume = 0;      // floating sums, for the volume invariant:
  double hex_volume = 0;       // hexes (and pyramids) as polyhedra, their faces split as the void's
  double boundary_volume = 0;  // enclosed by the output's boundary (quads split as everywhere: split_quad)
  // Sum over interface quads (hybrid ones and pyramid bases) of the volume of
  // the tet on their 4 corners: it bounds the volume between any two of their
  // surfaces (two diagonal splits, the hex's bilinear face), so the cells'
  // volumes add up to the input volume within it.
  double interface_warp_volume = 0;
  RecombineStats recombination;
  // The recombined hexes in the void boundary's ids (for --conforming's
  // second fill, absorb_recombined.h): a corner c >= the void boundary's
  // point count n is the interior point recombined_points[c - n].
  std::vector<std::array<Index, 8>> recombined;
  std::vector<Vec3> recombined_points;
};

// Errors (an invalid void surface, a TetGen failure) are returned, never
// swallowed: the caller falls back to the tet baseline.
// `pyramids` (optional, from add_pyramids, indices into void_surface's points)
// become cells of the result.
// An empty void (hexes fill the whole domain) needs no TetGen run.
// `boundary_steiner` (optional) receives the Steiner points TetGen put on the
// void's boundary when that is why it failed (tetgen_contained.h).
// `recombine` (optional): §6.1; when TetGen fails with the lattice points,
// the void is filled without them (the reason in recombination.fallback).
Result<FilledMesh> fill_void(const VoidBoundary& void_surface, const HexExtraction& hexes,
                             const PolySurface& quad_boundary, const TetgenOptions& options,
                             const std::vector<std::array<Index, 5>>* pyramids = nullptr,
                             std::vector<Vec3>* boundary_steiner = nullptr,
                             const RecombineRequest* recombine = nullptr);

}  // namespace hexgap
