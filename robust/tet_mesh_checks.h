// Input checks of a tet mesh: the preconditions of DESIGN.md's guarantee.
#pragma once
#include <string>
#include <vector>

#include "kernel/result.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct TetMeshCheckReport {
  std::size_t tets = 0, boundary_triangles = 0;
  std::size_t unreferenced_vertices_removed = 0;
  bool reoriented = false;  // every tet was negative: all were flipped
  std::vector<std::string> warnings;
};

// Checks (and normalises) `mesh` in place, returning the first error that
// makes it unusable, worded for `source` (the file name):
//  - no tet with a repeated vertex, every tet strictly positive (exact orient3d);
//    a mesh whose tets are *all* negative is flipped and the report says so;
//  - no two used vertices with identical coordinates (a crack of duplicated
//    vertices);
//  - every face in at most two tets; the boundary closed, 2-manifold,
//    consistently oriented and free of self-intersection (exact).
// Unreferenced vertices are removed (tags remapped) with a warning.
Result<TetMeshCheckReport> check_and_normalise_tet_mesh(TetMesh& mesh, const std::string& source);

// Removes vertices no tet uses, remapping tets and tags; returns the count.
std::size_t remove_unreferenced_vertices(TetMesh& mesh);

// First pair of used vertices with bit-identical coordinates, or (kNone, kNone).
std::pair<Index, Index> find_duplicated_point(const std::vector<Vec3>& points, const std::vector<char>& used);

}  // namespace hexgap
