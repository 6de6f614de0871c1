// §4 of the paper: hexahedra from the integer grid of a parameterization.
//
// Charts: tets with a usable parameterization (finite, non-flat in (u,v,w),
// and every facet used for gluing flagged valid) glued across faces where the
// two tets' (u,v,w) agree bit for bit at the three shared vertices (an
// identity transition). A transition that is not the identity glues nothing:
// no hex crosses it (robust to parameterizations that are not
// grid-compatible). Inside a chart, integer points are found exactly
// (point_in_tet_closed in (u,v,w)), mapped to 3D by barycentric coordinates
// (a floating construction) and identified by their integer coordinates; a
// unit cell with its 8 corners present is a candidate hex.
//
// Filters (every decision exact): inverted or not-proven-positive hexes
// (corner tets + Bernstein certificate), badly shaped hexes (metric tensor
// condition number above max_condition at a corner; floating measure), hexes
// touching the input boundary, and then, iteratively until none is blamed:
// hexes owning faces of the hex union's boundary that cross each other, and
// hexes around non-manifold edges or vertices of that boundary. Each round
// removes at least one hex, so the loop ends within the number of candidates.
#pragma once
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/parameterization.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct HexExtractionOptions {
  double max_condition = 10;  // metric tensor condition number (the paper's default)
};

struct HexExtraction {
  std::vector<Vec3> points;                 // hex vertices (new points)
  std::vector<std::array<Index, 8>> hexes;  // cells.h order, all positive
  std::size_t candidates = 0, charts = 0, usable_tets = 0;
  std::size_t dropped_inverted = 0, dropped_shape = 0, dropped_boundary = 0, dropped_conflict = 0;
  std::size_t rounds = 0, round_bound = 0;
};

// `boundary` is the boundary surface of `mesh` (outward). Precondition: `mesh`
// passed check_and_normalise_tet_mesh; `param` has one entry per tet.
HexExtraction extract_hexes(const TetMesh& mesh, const PolySurface& boundary, const Parameterization& param,
                            const HexExtractionOptions& options = {});

// The boundary faces of a set of hexes (faces used once), outward, as quads.
PolySurface hex_union_boundary(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                               std::vector<Index>* owner = nullptr);

}  // namespace hexgap
