// After §6's fill: the void's tets made less flat by local moves that keep
// the void's boundary (every face between a tet and a hex, a pyramid, a prism
// or the outside) and every vertex on it where they are.
//
// Moves, each through the tet store (robust/tet_store.h), so each is checked
// exactly (strictly positive tets, the same cavity boundary) and undone when
// it does not pay:
//  - edge removal (3-2, 4-4 and rings of up to `max_ring` tets): the tets
//    around an inner edge replaced by the best triangulation of its ring
//    (Klincsek's dynamic programme on the smallest dihedral angle);
//  - 2-3 flips across an inner face;
//  - smoothing: a vertex strictly inside the void moved (a pattern search
//    from the best of its place, its neighbours' centroid and random places
//    in its link's box, seeded by the vertex) to raise its star's worst
//    angle; a star that has not changed since its last failure is skipped;
//  - vertex removal: a vertex strictly inside the void taken out, where no
//    place for it does well (a Steiner point in a thin part of the void):
//    its star, with the tets below the target across its link, re-tiled as
//    the cone from one of their other vertices, tidied by edge removals and
//    2-3 flips among the cone's own tets, that vertex smoothed when it is
//    inner, all as one move;
//  - relaxation, once the moves above have nothing left to do: an edge
//    removal or a 2-3 flip in the star of an inner vertex that need not pay
//    by itself, followed by smoothing that vertex, kept as one move; and an
//    inner vertex moved together with its inner neighbours (a pattern
//    search over all their coordinates on their stars' shortfall below the
//    target), kept as one move;
// A move is kept only when the smallest dihedral angle among the tets it
// changes strictly rises, it does not raise the pair (tets below the target
// with a vertex inside the void, all tets below the target) among them
// lexicographically (so the void never ends with more inner-vertex tets
// below the target than TetGen made; a vertex removal may instead keep that
// angle and strictly lower the pair, and so may a joint move), and it makes no tet on the four
// corners of a quad face of another cell. Passes are bounded (`max_passes`), each visits
// the tets below the target once, worst first: the work is a checked bound.
#pragma once
#include <cstddef>

#include "kernel/cell_mesh.h"

namespace hexgap {

struct VoidOptimiseOptions {
  double target_degrees = 10;  // tets whose smallest dihedral angle is below it are worked on
  int max_passes = 8;
  int max_ring = 7;  // edge removal around edges of at most this many tets
  bool smooth = true;
  bool relax = true;  // once the other moves are done: connectivity moves around inner vertices, then smoothing; inner
                      // vertices moved with their inner neighbours
};

struct VoidOptimiseStats {
  std::size_t tets_before = 0, tets_after = 0;
  std::size_t below_target_before = 0, below_target_after = 0;
  double min_dihedral_before = 180, min_dihedral_after = 180;
  std::size_t edge_removals = 0, flips_23 = 0, smoothing_moves = 0, vertex_removals = 0;
  std::size_t relaxations = 0;    // a connectivity move in an inner vertex's star, then smoothing it
  std::size_t joint_moves = 0;    // an inner vertex moved with its inner neighbours
  std::size_t refused_exact = 0;  // moves that floating point rated better and the store refused
  std::size_t passes = 0;
  // What keeps each tet still below the target, one reason per tet, first that applies:
  std::size_t below_with_inner_vertex = 0;  // a vertex strictly inside the void (no move found)
  std::size_t below_boundary_angle = 0;     // at an edge where the void's own angle is below the target
  std::size_t below_boundary_faces = 0;     // two or more faces on the void's boundary
  std::size_t below_no_move = 0;            // all four vertices on the boundary, no move improves it
};

// Works on the tets of `mesh`; the other cells, the faces and the points they
// use are left as they are (points of tets inside the void may move, and
// those no cell uses any more are dropped: remove_unused_points).
// Precondition: the tets are strictly positive and share faces in pairs.
VoidOptimiseStats optimise_void_tets(CellMesh& mesh, const VoidOptimiseOptions& options = {});

}  // namespace hexgap
