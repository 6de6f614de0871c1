// §6.1, second half: hexes recombined from the tets of the void (in the
// manner of Meshkat-Talmor and Carrier-Baudouin et al.: eight vertices whose
// tets fill exactly the hex they span).
//
// Candidates are guessed in floating point from the local frame (a vertex,
// its three edges nearest the frame's axes in one octant, and the common
// neighbours that close the cube). Each is then decided combinatorially and
// exactly:
//  - its tets are the void tets with all four vertices among its corners, and
//    the faces they use once are exactly 12 triangles, two on each of its six
//    quads, oriented like them (so they tile the hex: the tets do not overlap
//    and their union is bounded by its faces);
//  - it passes the filters of every extracted hex (hex_shape.h: exact
//    positivity, the metric condition bound);
//  - a face on the void's boundary must be a quad of that boundary (a hex
//    face of §4, then conforming, or a quad of the quad-dominant boundary);
//  - a face against another recombined hex is that hex's face too.
// The best-shaped candidates are taken first; a tet joins at most one hex.
// A hex face against tets that stay is a hybrid interface, as in §6.
#pragma once
#include <array>
#include <unordered_map>
#include <vector>

#include "algorithms/fill/lattice_points.h"
#include "kernel/face_key.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct RecombineOptions {
  double hex_edge = 1;        // the target edge (candidate edges between 0.5 and 1.6 of it)
  double max_condition = 10;  // as HexExtractionOptions::max_condition
};

struct Recombination {
  std::vector<std::array<Index, 8>> hexes;  // into the tet mesh's points, cells.h order
  std::vector<Index> hex_of_tet;            // per tet: its hex, or kNone
  std::vector<Index> covered_facets;        // boundary facets (quads) that are faces of a hex
  std::size_t candidates = 0, refused_tiling = 0, refused_shape = 0, refused_boundary = 0, refused_conflict = 0;
};

// `boundary_facet_of`: for every boundary triangle of `tets`, the boundary
// facet it belongs to; `facet_is_quad`: per boundary facet.
Recombination recombine_hexes(const TetMesh& tets,
                              const std::unordered_map<FaceKey, Index, FaceKeyHash>& boundary_facet_of,
                              const std::vector<char>& facet_is_quad, const FrameSampler& frames,
                              const RecombineOptions& options);

}  // namespace hexgap
