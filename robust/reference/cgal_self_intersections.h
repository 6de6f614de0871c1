// Reference implementation kept as the oracle of tests and benchmarks:
// CGAL::Polygon_mesh_processing::self_intersections on a triangle surface (Epick), mapped back to facet pairs.
// Precondition: a closed, manifold, oriented triangle surface. Quads: every quad split along 0-2 (diagonal 0) or 1-3
// (diagonal 1).
#pragma once
#include <utility>
#include <vector>

#include "kernel/surface.h"

namespace hexgap::reference {

std::vector<std::pair<Index, Index>> cgal_intersecting_facet_pairs(const PolySurface& s, int diagonal = 0);
// CGAL::Polygon_mesh_processing::does_self_intersect on the same surface.
bool cgal_does_self_intersect(const PolySurface& s);

}  // namespace hexgap::reference
