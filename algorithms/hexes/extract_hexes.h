// §4 of the paper: hexahedra from the integer grid of a parameterization.
//
// Charts: tets with a usable parameterization glued by a breadth-first walk
// across every face with a transition (parameterization/transitions.h: a
// grid map, decided exactly or within its one tolerance; computed here when
// `transitions` is null). A singular face glues nothing: no hex crosses it
// (robust to parameterizations that are not grid-compatible). Integer points are found exactly in each
// tet's own (u,v,w) (point_in_tet_closed), mapped to 3D by barycentric
// coordinates (a floating construction) and identified by exact integer keys
// in the chart's frame; a unit cell with its 8 corners present is a candidate
// hex (mirrored when the parameterization reverses orientation).
//
// Before the filters, the free corners of the candidates that are not well
// shaped are moved where more of them become so (shape_repair.h).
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

#include "algorithms/boundary/boundary_anchor.h"
#include "algorithms/hexes/push_to_boundary.h"
#include "algorithms/parameterization/transitions.h"
#include "kernel/cell_mesh.h"
#include "kernel/parameterization.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct HexExtractionOptions {
  double max_condition = 10;  // metric tensor condition number (the paper's default)
  // Optional (0: off): every dihedral angle between two faces of a hex at
  // one of its 12 edges within [min, 180 - min] degrees (faces' mean normals).
  double min_dihedral_degrees = 0;
  // Stretch the outer layer of hexes towards the boundary, after the
  // filters above and before the conflict rounds (push_to_boundary.h).
  bool push_to_boundary = false;
  PushOptions push;
};

// Smallest and largest dihedral angle (degrees) of a hex (cells.h order) at
// its 12 edges; floating point (a shape measure).
std::array<double, 2> hex_dihedral_range(const std::array<Vec3, 8>& corners);

struct HexExtraction {
  std::vector<Vec3> points;                 // hex vertices (new points)
  std::vector<std::array<Index, 8>> hexes;  // cells.h order, all positive
  std::vector<Index> boundary_vertex;       // per point: the boundary vertex it is anchored on, or kNone
  std::vector<int> hex_ref;                 // per hex: its cell reference in the output; empty: all 1 (extracted)
  std::size_t candidates = 0, charts = 0, usable_tets = 0;
  std::size_t dropped_inverted = 0, dropped_shape = 0, dropped_boundary = 0, dropped_conflict = 0;
  std::size_t dropped_dihedral = 0;                        // by min_dihedral_degrees
  std::size_t shape_repaired = 0, shape_repair_moves = 0;  // candidates made well shaped (shape_repair.h), moves kept
  std::size_t rounds = 0, round_bound = 0;
  std::size_t anchored_points = 0, anchors_refused = 0;
  std::size_t snapped_points =
      0;  // unanchored grid points within 1e-9 of the diagonal of a boundary vertex, given its id
  std::size_t merged_points = 0;  // grid points within 1e-9 of the diagonal of another (other charts), aliased to it
  std::size_t later_sheet_points = 0;  // grid points of a key its chart already covers elsewhere (a later sheet)
  std::size_t pushed_points = 0, push_undone = 0;  // push_to_boundary: vertices moved, moves undone
  std::size_t push_left_band = 0;                  // push_to_boundary: hexes that left the 0.95 band
  double push_volume = 0;                          // the hexes' volume it added (floating point)
};

// `boundary` is the surface the hexes must stay inside: the boundary of
// `mesh` or the quad-dominant boundary of §3 (outward, closed, manifold,
// intersection-free). `anchors` (optional) name boundary vertices that are
// grid points: the grid point with the same key in the chart of the anchor's
// tet takes that vertex's position and id, so a hex may share vertices, edges
// and quads with the boundary; any other contact still drops it. An anchor
// that disagrees with another (one key, two vertices; one vertex, two keys)
// is ignored. Precondition: `mesh` passed check_and_normalise_tet_mesh;
// `param` has one entry per tet.
HexExtraction extract_hexes(const TetMesh& mesh, const PolySurface& boundary, const Parameterization& param,
                            const HexExtractionOptions& options = {}, const std::vector<BoundaryAnchor>& anchors = {},
                            const Transitions* transitions = nullptr);

// The boundary faces of a set of hexes (faces used once), outward, as quads.
PolySurface hex_union_boundary(const std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                               std::vector<Index>* owner = nullptr);

}  // namespace hexgap
