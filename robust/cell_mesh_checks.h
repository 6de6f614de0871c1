// The validator's basic checks of a mixed cell mesh (independent of the
// mesher: links kernel/ only). Every yes/no here is exact or combinatorial.
#pragma once
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/surface.h"

namespace hexgap {

struct CheckResult {
  CheckResult(std::string id_, std::string description_) : id(std::move(id_)), description(std::move(description_)) {}
  std::string id;  // stable identifier, e.g. "cells.positive"
  std::string description;
  bool passed = true;
  std::size_t count = 0;              // offending elements
  std::vector<std::string> examples;  // first offending elements, named
};

struct CellMeshValidation {
  std::vector<CheckResult> checks;
  std::size_t cells_by_type[kCellTypeCount] = {0, 0, 0, 0};
  double volume_by_type[kCellTypeCount] = {0, 0, 0, 0};
  double total_volume = 0;
  std::size_t boundary_triangles = 0, boundary_quads = 0;
  // The boundary's area and the part of it in quads; the hexes with a face on
  // it (floating-point measures, reported: DESIGN.md's second quality bar).
  double boundary_area = 0, boundary_quad_area = 0;
  std::size_t hexes_on_boundary = 0;
  double boundary_quad_area_share() const { return boundary_area > 0 ? boundary_quad_area / boundary_area : 0.0; }
  std::size_t hybrid_interfaces = 0;  // quad faces matched by two triangles
  std::size_t components = 0;
  long boundary_euler_characteristic = 0;
  std::size_t unreferenced_vertices = 0;
  PolySurface boundary;         // the boundary faces (hybrid interfaces excluded)
  bool finite_vertices = true;  // false: vertices.finite failed and no other check ran
  bool valid() const;
  const CheckResult* find(const std::string& id) const;
};

struct ValidationOptions {
  bool allow_hybrid = false;  // accept quad-vs-two-triangle interfaces
  bool check_self_intersection = true;
  std::size_t max_examples = 10;
};

// Checks, each reported with its id:
//  vertices.finite    every vertex coordinate finite (first: when it fails, no
//                     other check runs, since the exact predicates need finite input)
//  cells.indices      every vertex index in range (structural)
//  cells.degenerate   no cell with a repeated vertex
//  cells.duplicated   no two cells of a type on the same vertex set
//  cells.positive     every corner tet of every cell strictly positive (exact orient3d)
//  cells.hex_jacobian every hex's trilinear Jacobian proven positive everywhere
//                     (exact Bernstein coefficients, up to 5 subdivisions; a hex
//                     not proven either way fails too: the validator says VALID
//                     only on proof)
//  vertices.duplicated no two used vertices at identical coordinates (a crack)
//  faces.matching     each face in at most two cells, with opposite orientations
//  faces.hybrid       quad faces against two triangles (allowed with allow_hybrid)
//  faces.hanging      a vertex on a boundary face or edge that does not use it
//  boundary.manifold  the boundary faces form a closed, oriented 2-manifold
//  boundary.self_intersection  no two boundary faces intersect (exact; both quad diagonals)
CellMeshValidation validate_cell_mesh(const CellMesh& mesh, const ValidationOptions& options = {});

}  // namespace hexgap
