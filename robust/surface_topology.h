// Combinatorial analysis of a polygon surface: is it the boundary of a solid?
// Purely combinatorial except for `degenerate` (exact collinearity test).
#pragma once
#include <string>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

struct SurfaceTopology {
  std::size_t vertices_used = 0, edges = 0, facets = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t border_edges = 0;          // edges in one facet (not closed)
  std::size_t nonmanifold_edges = 0;     // edges in more than two facets
  std::size_t misoriented_edges = 0;     // two facets using the edge in the same direction
  std::size_t nonmanifold_vertices = 0;  // vertex star not a single fan
  std::size_t repeated_vertex_facets = 0;
  std::size_t degenerate_facets = 0;  // a triangle (of either quad triangulation) with collinear corners
  std::size_t duplicated_facets = 0;  // same vertex set as an earlier facet
  std::size_t components = 0;
  long euler_characteristic = 0;      // V - E + F over used vertices
  std::vector<std::string> problems;  // first few, each naming an element
  // Every facet on a border, non-manifold or misoriented edge, around a
  // non-manifold vertex, or itself repeated/degenerate/duplicated (sorted).
  std::vector<Index> problem_facets;

  bool closed() const { return border_edges == 0; }
  bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
  bool oriented() const { return misoriented_edges == 0; }
  bool clean() const { return repeated_vertex_facets == 0 && degenerate_facets == 0 && duplicated_facets == 0; }
  bool is_solid_boundary() const { return closed() && manifold() && oriented() && clean(); }
};

// Analyses `s`; `max_problems` bounds the list of messages kept.
SurfaceTopology analyse_surface_topology(const PolySurface& s, std::size_t max_problems = 10);

// Removes vertices no facet uses (renumbering facets); returns how many went.
std::size_t remove_unreferenced_vertices(PolySurface& s);

}  // namespace hexgap
