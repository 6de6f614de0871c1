// Helpers shared by the test suites.
#pragma once
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "kernel/cell_mesh.h"
#include "kernel/parameterization.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap::test {

// A fresh temporary directory for one test (removed by the OS's tmp cleaning).
std::string temp_dir();
void write_text(const std::string& path, const std::string& content);
bool file_exists(const std::string& path);

// Shared models directory; when it is missing the test is skipped, or fails
// when HEXGAP_REQUIRE_SHARED=1 (CI).
std::string shared_models_or_skip();
#define HEXGAP_SHARED_MODELS_OR_SKIP(var)                                                                           \
  std::string var = ::hexgap::test::shared_models_or_skip();                                                        \
  if (var.empty()) {                                                                                                \
    if (::hexgap::test::shared_required()) FAIL() << "../shared/data/models is required (HEXGAP_REQUIRE_SHARED=1)"; \
    GTEST_SKIP() << "../shared/data/models not found";                                                              \
  }
bool shared_required();

// Simple solids: unit cube [0,1]^3 as 12 triangles or 6 quads, outward.
PolySurface unit_cube_triangles();
PolySurface unit_cube_quads();
// The icosahedron subdivided `levels` times, projected onto the unit
// sphere (outward triangles, 20 x 4^levels of them).
PolySurface icosphere(int levels);
// A structured n x n x n hex grid of [0,1]^3, positively oriented.
CellMesh hex_grid(int n);
// The same cube split into 6 tets per hex (conforming, positive).
CellMesh tet_grid(int n);

// Expects b to be a: the points bit for bit, every cell block's vertices and
// refs, the boundary's triangles and quads with their refs.
void expect_same_mesh(const CellMesh& a, const CellMesh& b);

// The smallest dihedral angle of the mesh's tets, in degrees (180 with none).
double worst_tet_dihedral(const CellMesh& m);

// The box [0,n]^3 as 6 n^3 positive tets (tet_grid scaled by n).
TetMesh box_tets(int n);
// The boundary of a tet mesh as a triangle surface (all mesh points kept).
PolySurface boundary_surface(const TetMesh& m);
// The parameterization u,v,w = f(x) at every tet corner (the same in every
// tet: identity transitions), every facet valid.
Parameterization parameterization_of(const TetMesh& m, const std::function<UVW(Vec3)>& f);

// True when some cube rotation or reflection R (a signed axis permutation)
// and integer shift T give second = R first + T for every pair, within tol:
// a brute force over the 48 signed permutations.
bool is_grid_map(const std::vector<std::pair<UVW, UVW>>& pairs, double tol);
// The values on both sides of the face between tet t (its local face f) and
// its neighbour n: (n's value, t's value) at each shared corner. `g`, when
// given, receives n's local face.
std::vector<std::pair<UVW, UVW>> face_value_pairs(const TetMesh& m, const Parameterization& p, Index t, int f, Index n,
                                                  int* g = nullptr);

// Moves `moves` random vertices by Gaussian amounts (sigma = amount x the
// bounding-box diagonal): same topology, usually many self-intersections.
PolySurface perturbed(PolySurface s, unsigned seed, int moves, double amount);
// 3% of the bounding-box diagonal of `points`: hexgap's default hex edge
// before the volume rule (mesh_options.h, default_hex_size), kept by the
// end-to-end tests written for its cell counts, so that they stay fast.
double coarse_hex_size(const std::vector<Vec3>& points);
// Drops the (f, f) "unsound facet" entries of a pair list.
std::vector<std::pair<Index, Index>> pairs_only(std::vector<std::pair<Index, Index>> v);

}  // namespace hexgap::test
