// §3.4: simplify the painted surface into the quad-dominant boundary.
//
// Every vertex that is not a quad corner and touches one chart is removed and
// its hole re-triangulated by a minimum-weight triangulation (total edge
// length; triangles with collinear corners, decided exactly, are excluded);
// one touching two charts is removed with the two halves triangulated apart,
// so that one new edge follows the chart boundary; others stay. Each new
// facet remembers the removed vertex (store provenance). Then edges between
// two facets that stay triangles, and not along a sharp edge of the input,
// are flipped where that raises the two triangles' smallest angle
// (MeshStore::flip_edge), screened and checked at once like a removal.
// Quad charts left as two triangles on their four corners become quad
// facets.
//
// Then the result is checked: self-intersection with every quad tested with
// both diagonals, and the certified Hausdorff distance to the input boundary
// (robust/hausdorff.h) at most `hausdorff`. On failure the pass is rolled
// back and the blamed items are locked (robust/restart_loop.h): the removed
// vertex of each offending facet (or a flipped facet's corners; and the quad
// chart, which is then kept as triangles), and for an input triangle not
// proven close, its three vertices and the removed vertices of the facets
// overlapping it. Termination: every restart locks a new vertex or quad
// chart, so restarts <= vertices + quads.
// A conflict that no lock can mend (the imprinted surface itself farther than
// eps, e.g. eps = 0 on a curved input) is reported as `unresolved`; the caller
// then uses the input boundary instead.
#pragma once
#include <string>
#include <vector>

#include "algorithms/boundary/boundary_anchor.h"
#include "algorithms/boundary/paint_charts.h"
#include "robust/restart_loop.h"

namespace hexgap {

struct QuadDominantBoundary {
  PolySurface surface;                  // closed, manifold, intersection-free; triangles and quads
  std::vector<BoundaryAnchor> anchors;  // the quads' corners
  RestartStats restarts;
  std::size_t removed_vertices = 0, quads = 0, demoted_quads = 0;
  std::size_t screened_removals =
      0;  // removals not tried: a removed vertex would end farther than eps from the new triangles (all rounds)
  std::size_t rejected_removals = 0;  // removals (and flips) rolled back at once: a new triangle crossed the surface
  std::size_t flipped_edges = 0;      // edge flips between facets that stay triangles (the accepted round)
  bool unresolved = false;            // a conflict no lock could mend (see above)
  std::string unresolved_reason;
  double hausdorff = 0;  // the certified bound
};

// `store` holds the imprinted surface (imprint_isolines); `input` is the
// boundary it came from (the Hausdorff reference). The store is left in the
// simplified state.
QuadDominantBoundary simplify_charts(MeshStore& store, const ChartPainting& charts, const PolySurface& input,
                                     double hausdorff);

// A minimum-weight triangulation of the closed polygon `loop` (total length of
// the triangles' edges; no triangle with exactly collinear corners), oriented
// like the loop. Empty when none exists. O(n^3); n is a vertex's degree.
std::vector<std::array<VertexId, 3>> min_weight_triangulation(const std::vector<Vec3>& points,
                                                              const std::vector<VertexId>& loop);

}  // namespace hexgap
