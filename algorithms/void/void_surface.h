// The combinatorial boundary of "domain minus hexes": the quad-dominant
// boundary Q (outward) and the boundary faces of the hexes (reversed: the
// void's outside faces into the hexes), where a hex face that is a quad of Q
// cancels with it. Hex points anchored on Q vertices use Q's ids, the others
// follow Q's points. No geometry: the callers check the result exactly.
#pragma once
#include <utility>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

struct VoidSurface {
  PolySurface surface;                // points: Q's, then the hex points
  Index hex_offset = 0;               // hex point i (not anchored) is surface point hex_offset + i
  std::vector<Index> hex_point_id;    // hex point -> surface point id
  std::vector<Index> hex_owner;       // per facet: the hex of an interface face, kNone for a facet of Q
  std::vector<char> covered_quad;     // per facet of Q: 1 when it is a hex face (so not in `surface`)
  std::vector<int> hex_shared_faces;  // per hex: how many of its faces another hex has too
  std::size_t interface_quads = 0;
};

// `boundary_vertex[i]`: the Q vertex hex point i is anchored on, or kNone.
// Where the void has no thickness: a triangle of the surface on three corners
// of a hex quad of it (the two are nearly one surface triangulated two ways;
// TetGen would fill the gap with a flat tet). Each as (quad facet, triangle
// facet). Combinatorial.
std::vector<std::pair<Index, Index>> flat_hex_quad_triangles(const VoidSurface& vs);

VoidSurface combine_boundary_and_hexes(const PolySurface& q, const std::vector<Vec3>& hex_points,
                                       const std::vector<Index>& boundary_vertex,
                                       const std::vector<std::array<Index, 8>>& hexes);

}  // namespace hexgap
