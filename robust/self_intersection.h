// Exact self-intersection test of a closed, manifold, oriented polygon surface
// (precondition: analyse_surface_topology(s).is_solid_boundary()). Decided by
// CGAL::Polygon_mesh_processing::self_intersections with the Epick kernel
// (exact predicates): two facets intersect when they meet anywhere beyond the
// vertices and edges they share. Quads are tested with both of their
// triangulations.
#pragma once
#include <utility>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

// Pairs (f, g), f < g, of facets of `s` that intersect; sorted, unique.
std::vector<std::pair<Index, Index>> intersecting_facet_pairs(const PolySurface& s);

}  // namespace hexgap
