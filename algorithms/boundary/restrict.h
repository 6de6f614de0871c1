// §3.1: the 3D parameterization restricted to the boundary. A boundary
// triangle gets a 2D parameterization when its facet is flagged valid and
// exactly one of u, v, w is constant on it and an integer (after the paper's
// snapping of values within 1e-10 of an integer); the two other coordinates
// are its 2D parameterization. Everything else (flags, non-finite values, no
// or two constant integer coordinates, more than kMaxCellsAcross cells
// across) is invalid. Deterministic; the
// snapping is a construction, the later stages decide exactly.
#pragma once
#include <array>
#include <vector>

#include "algorithms/parameterization/transitions.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct BoundaryParam {
  std::array<Index, 3> triangle{};  // outward, as tet_boundary_triangles
  Index tet = kNone;                // the tet owning it
  bool valid = false;
  int axis = -1;                              // the constant coordinate (0 u, 1 v, 2 w)
  double level = 0;                           // its integer value
  std::array<std::array<double, 2>, 3> uv{};  // the other two, in increasing axis order
};

constexpr double kSnapToInteger = 1e-10;  // the paper's snapping distance
// A triangle whose (u,v) spans more cells than this in either coordinate is
// invalid: its quads would be thousands of times smaller than it (a hex size
// far below the mesh's, or a wild parameterization), and imprinting them
// would take time without bound in practice (a fuzzed field did: 44 s for a
// 384-tet cube).
constexpr double kMaxCellsAcross = 64;

// One entry per boundary triangle, in the order of tet_boundary_triangles(mesh).
std::vector<BoundaryParam> restrict_to_boundary(const TetMesh& mesh, const Parameterization& param);

// §3 across seams: how the frames of neighbouring boundary triangles relate.
// `edges[i][k]` is edge k (triangle[k] -> triangle[k+1]) of entry i of the
// restriction: the triangle across it and, when the tets between them all
// glue (transitions.h), the grid map from that triangle's tet frame to i's.
// `singular_vertex` flags the mesh vertices on a singular edge (no quad
// corner may sit there).
struct BoundarySeams {
  std::vector<std::array<BoundaryEdgeTransition, 3>> edges;
  std::vector<char> singular_vertex;
  // The map from the frame of entry `from` to that of its neighbour `to`
  // (identity when from == to); false when they are not related.
  bool map(Index from, Index to, GridMap& out) const;
};
BoundarySeams boundary_seams(const TetMesh& mesh, const Transitions& transitions,
                             const std::vector<BoundaryParam>& param);

// The (u,v,w) of a point with 2D parameterization `uv` on a facet of `p`,
// and back: the two coordinates other than `axis`, in increasing axis order.
UVW lift(const BoundaryParam& p, const std::array<double, 2>& uv);
std::array<double, 2> drop_axis(const UVW& x, int axis);

}  // namespace hexgap
