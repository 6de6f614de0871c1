// §3.2: imprint the integer isolines of the boundary's 2D parameterization.
// Edges are split where a neighbouring valid facet's (u,v) crosses an integer
// (sorted along the edge; with `seams`, the facet across the edge takes the
// split points' values from that facet's, mapped through the seam, so both
// sides see the same isoline crossings); each valid facet's polygon is then cut along
// isolines between two vertices sharing an integer coordinate, with the
// paper's termination conditions (no cut between consecutive corners; every
// other corner strictly on either side of the cut, in (u,v)), inserting the
// isolines' crossings on each cut; polygons are finally triangulated by
// clipping strictly convex ears (decided exactly in (u,v)).
//
// Every mutation goes through the transactional store. After a pass the
// surface is checked for self-intersection (exact, kernel/contact.h); the
// input facets whose decomposition holds a crossing facet are flagged
// invalid, the pass is rolled back and run again (robust/restart_loop.h:
// at most one restart per input facet). Only finite coordinates are assumed;
// nothing is assumed about the splits being complete, sorted or integer.
#pragma once
#include <vector>

#include "algorithms/boundary/restrict.h"
#include "robust/mesh_store.h"
#include "robust/restart_loop.h"

namespace hexgap {

struct ImprintResult {
  RestartStats restarts;
  std::size_t flagged_invalid = 0;  // input facets flagged by the loop
  std::size_t vertices_added = 0;
  // Per store facet id: the (u,v) of its corners in its input facet's frame,
  // after the accepted pass (empty for facets without a usable parameterization).
  std::vector<std::vector<std::array<double, 2>>> facet_uv;
};

// `store` holds the boundary surface (one facet per entry of `param`, same
// order, as built from tet_boundary_triangles). On return the store's alive
// facets are triangles.
ImprintResult imprint_isolines(MeshStore& store, const std::vector<BoundaryParam>& param,
                               const BoundarySeams* seams = nullptr);

}  // namespace hexgap
