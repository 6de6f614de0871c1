// §4's last step: the hexes whose faces would make the void's boundary no
// solid's boundary are dropped, a few at a time, until it is one. The void's
// boundary is the input boundary minus the hexes (void_surface.h). Problems:
// facets crossing each other (exact, self_intersection.h), non-manifold
// edges and vertices and the other defects of surface_topology.h
// (combinatorial), and a boundary triangle on three corners of a hex quad
// left in the void (no thickness between them). Every round drops at least
// one hex, so there are at most hexes + 1 rounds: a checked bound. A round
// checks for crossings only the facets that are new since the last one
// (robust/versioned_intersections.h: the same pairs as a full check).
#pragma once
#include <array>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

struct ConflictStats {
  std::size_t dropped = 0, rounds = 0, round_bound = 0;
};

// Drops hexes from `hexes` (in place, the others in their order). `points`
// are the hexes' corners; `boundary_vertex[i]` the boundary vertex point i
// is anchored on, or kNone; `later_sheet[i]` 1 for a point of a later sheet
// of its chart (those hexes are blamed first).
ConflictStats drop_conflicting_hexes(const PolySurface& boundary, const std::vector<Vec3>& points,
                                     const std::vector<Index>& boundary_vertex, const std::vector<char>& later_sheet,
                                     std::vector<std::array<Index, 8>>& hexes);

}  // namespace hexgap
