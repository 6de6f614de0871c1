// Input checks of a surface that must bound a solid (the preconditions of
// tetrahedralization and of DESIGN.md's guarantee).
#pragma once
#include <string>
#include <vector>

#include "kernel/result.h"
#include "kernel/surface.h"

namespace hexgap {

struct SurfaceCheckReport {
  std::size_t facets = 0, triangles = 0, quads = 0;
  std::size_t unreferenced_vertices_removed = 0;
  std::size_t components = 0;
  long euler_characteristic = 0;
  bool reoriented = false;  // the surface enclosed a negative volume: every facet was flipped
  std::vector<std::string> warnings;
};

// Checks (and normalises) `s` in place, or returns the first reason it cannot
// bound a solid, worded for `source`:
//  - closed, 2-manifold (edges and vertices), consistently oriented;
//  - no facet with a repeated vertex, no degenerate facet (exact collinearity),
//    no duplicated facet, no two used vertices at identical coordinates;
//  - no self-intersection (exact, CGAL);
//  - the enclosed volume's sign decided exactly: negative -> re-oriented
//    (reported), zero -> error.
// Unreferenced vertices are removed with a warning.
Result<SurfaceCheckReport> check_and_normalise_surface(PolySurface& s, const std::string& source);

}  // namespace hexgap
