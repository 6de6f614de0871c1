// The transitions of a per-tet-corner parameterization, as data: for every
// face shared by two tets, the grid map (kernel/grid_map.h) that sends the
// neighbour's (u,v,w) at the three shared vertices onto this tet's, or none
// (the face is singular). Every stage that compares the values of two tets
// (§3's restriction, imprint and charts, §4's charts, the void's lattice)
// asks this module instead of comparing values itself.
//
// Decision: exact first (kernel maps_exactly: the values are related by the
// map in exact arithmetic); otherwise within kTransitionTolerance on every
// coordinate, the one tolerance of the project for transitions (a solver's
// values carry rounding; this decides gluing only, never validity). A face
// is singular when either tet is unusable (a non-finite value, a value
// beyond kMaxGridValue, or flat in (u,v,w)), when either side flags it
// invalid, or when no grid map fits.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "kernel/grid_map.h"
#include "kernel/parameterization.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

constexpr double kTransitionTolerance = 1e-6;

enum class TransitionKind : unsigned char { Identity, Translation, Rotation, Singular };

struct FaceTransition {
  TransitionKind kind = TransitionKind::Singular;
  bool exact = false;  // decided in exact arithmetic (else within the tolerance)
  GridMap map;         // neighbour's values -> this tet's (meaningful unless Singular)
};

struct TransitionCounts {
  std::size_t identity = 0, translation = 0, rotation = 0, singular = 0;  // interior faces, each once
  std::size_t exact = 0, within_tolerance = 0;                            // of the non-singular ones
  std::size_t unusable_tets = 0;
  std::size_t singular_edges = 0;  // interior edges whose faces all glue but compose to no identity
};

struct Transitions {
  std::vector<std::array<Index, 4>> neighbor;       // tet_face_neighbors
  std::vector<char> usable;                         // per tet
  std::vector<std::array<FaceTransition, 4>> face;  // per tet, per local face (opposite corner k)
  std::vector<char> on_singular_edge;               // per mesh vertex: an end of a singular edge
  TransitionCounts counts;

  // The map from the values of the tet across face f of t to t's values; false when singular.
  bool across(Index t, int f, GridMap& out) const;
};

// Usable for transitions and extraction: finite, |values| <= kMaxGridValue,
// not flat in (u,v,w) (exact orient3d).
bool usable_param_tet(const std::array<UVW, 4>& corners);

// The transitions of `param` on `mesh` (one entry per tet in `param`; tets
// beyond it are unusable). Precondition: `mesh` passed check_and_normalise_tet_mesh.
Transitions compute_transitions(const TetMesh& mesh, const Parameterization& param);

// Walks the tets around edge (a, b) from `from`, whose local face
// `from_face` is a boundary face on the edge, through the interior faces holding the edge, to the tet with
// the other boundary face on it; composes their transitions. Returns false
// when a face on the way is singular or the walk does not close. On success
// `to` is the last tet and `map` sends its values to `from`'s.
bool transition_around_boundary_edge(const TetMesh& mesh, const Transitions& tr, Index from, int from_face, Index a,
                                     Index b, Index& to, GridMap& map);

// For boundary triangle i (`tets[i]` its tet) and its edge k (triangle[k] ->
// triangle[k+1]): the boundary triangle across the edge and whether (and by
// which map, from that triangle's tet to i's) the two are related.
struct BoundaryEdgeTransition {
  Index neighbor = kNone;
  bool related = false;
  GridMap map;
};
std::vector<std::array<BoundaryEdgeTransition, 3>> boundary_edge_transitions(
    const TetMesh& mesh, const Transitions& tr, const std::vector<std::array<Index, 3>>& triangles,
    const std::vector<Index>& tets);

}  // namespace hexgap
