// A mixed cell mesh (tets, pyramids, prisms, hexes) with optional boundary
// triangles and quads, each element with an integer reference. Vertex order
// per cell type: kernel/cells.h.
#pragma once
#include <array>
#include <vector>

#include "kernel/cells.h"
#include "kernel/tet_mesh.h"
#include "kernel/vec3.h"

namespace hexgap {

struct CellBlock {
  std::vector<Index> vertices;  // vertex_count(type) per cell, concatenated
  std::vector<int> refs;        // one per cell
  std::size_t size() const { return refs.size(); }
};

struct CellMesh {
  std::vector<Vec3> points;
  std::array<CellBlock, kCellTypeCount> cells;  // indexed by CellType
  std::vector<std::array<Index, 3>> triangles;  // boundary / tagged faces
  std::vector<int> triangle_refs;
  std::vector<std::array<Index, 4>> quads;
  std::vector<int> quad_refs;
  std::vector<std::array<Index, 2>> edges;  // tagged curves
  std::vector<int> edge_refs;
  std::vector<Index> corners;  // tagged vertices
  std::vector<int> corner_refs;

  CellBlock& block(CellType t) { return cells[static_cast<int>(t)]; }
  const CellBlock& block(CellType t) const { return cells[static_cast<int>(t)]; }
  void add_cell(CellType t, const Index* v, int ref = 0);
  const Index* cell(CellType t, std::size_t i) const { return block(t).vertices.data() + i * vertex_count(t); }
  std::size_t cell_count() const;
};

// Conversions between the containers (no checks beyond types).
CellMesh cell_mesh_from_tets(const TetMesh& tets, bool with_boundary);
// Moves tets, points and tags across; other cell types must be absent (caller checks).
TetMesh tet_mesh_from_cells(const CellMesh& mesh);

// Drops the points no cell uses and renumbers (faces, edges and corners on
// dropped points are dropped too; combinatorial).
void remove_unused_points(CellMesh& mesh);

// Floating-point volume of a cell bounded by its faces, a quad face taken as
// its bilinear surface (exact for trilinear hexes; for a pyramid the mean of
// its base's two splits), so cells sharing a quad add up (reported only).
double cell_volume(const CellMesh& mesh, CellType t, std::size_t i);

}  // namespace hexgap
