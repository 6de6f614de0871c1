// robust/: input checks of tet meshes and surfaces, and the validator's basic
// checks. Oracles: meshes whose defects are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/exact_volume.h"
#include "robust/cell_mesh_checks.h"
#include "robust/surface_checks.h"
#include "robust/tet_mesh_checks.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

TetMesh cube_tets(int n) { return tet_mesh_from_cells(test::tet_grid(n)); }

TEST(TetMeshChecks, StructuredCubeIsAcceptedWithItsVolume) {
  TetMesh m = cube_tets(3);
  auto r = check_and_normalise_tet_mesh(m, "cube");
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(r.value().boundary_triangles, 6u * 9 * 2);
  EXPECT_NEAR(tet_mesh_volume(m), 1.0, 1e-14);
  EXPECT_FALSE(r.value().reoriented);
}

TEST(TetMeshChecks, AllNegativeIsFlippedMixedIsRejected) {
  TetMesh m = cube_tets(2);
  for (auto& t : m.tets) std::swap(t[0], t[1]);
  auto r = check_and_normalise_tet_mesh(m, "flipped");
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_TRUE(r.value().reoriented);
  TetMesh mixed = cube_tets(2);
  std::swap(mixed.tets[5][0], mixed.tets[5][1]);
  auto bad = check_and_normalise_tet_mesh(mixed, "mixed");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("tet 5 is inverted"), std::string::npos) << bad.error().message;
}

TEST(TetMeshChecks, FlatTetIsRejectedExactly) {
  TetMesh m = cube_tets(1);
  m.points.push_back({0.25, 0.25, 0});  // on the bottom face plane
  m.tets.push_back({0, 1, 3, static_cast<Index>(m.points.size() - 1)});
  auto r = check_and_normalise_tet_mesh(m, "flat");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is flat"), std::string::npos) << r.error().message;
}

// A library caller's mesh may hold anything: a non-finite coordinate or an
// index out of range is refused by name before any predicate runs.
TEST(TetMeshChecks, NonFiniteVertexAndOutOfRangeIndexAreRefusedByName) {
  TetMesh nan = cube_tets(1);
  nan.points[2].z = std::nan("");
  auto r = check_and_normalise_tet_mesh(nan, "nan");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "nan: vertex 2 has a coordinate that is not a finite number");
  TetMesh far = cube_tets(1);
  far.tets[1][3] = static_cast<Index>(far.points.size());
  r = check_and_normalise_tet_mesh(far, "far");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("far: tet 1 refers to vertex"), std::string::npos) << r.error().message;
}

TEST(TetMeshChecks, CrackOfDuplicatedVerticesIsRejected) {
  // Duplicate one interior vertex and attach half of its tets to the copy.
  TetMesh m = cube_tets(2);
  const Index centre = 13;  // (0.5, 0.5, 0.5) in the 3x3x3 point grid
  ASSERT_TRUE(same_coordinates(m.points[centre], Vec3{0.5, 0.5, 0.5}));
  m.points.push_back(m.points[centre]);
  int moved = 0;
  for (auto& t : m.tets)
    for (Index& v : t)
      if (v == centre && (moved++ % 2 == 0)) v = static_cast<Index>(m.points.size() - 1);
  auto r = check_and_normalise_tet_mesh(m, "crack.vtk");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("identical coordinates"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("crack.vtk"), std::string::npos);
}

TEST(TetMeshChecks, FaceInThreeTetsIsRejected) {
  TetMesh m = cube_tets(1);
  auto t = m.tets[0];
  m.points.push_back({0.9, 0.1, -0.5});
  m.tets.push_back({t[0], t[2], t[1], static_cast<Index>(m.points.size() - 1)});
  m.points.push_back({0.9, 0.2, -0.6});
  m.tets.push_back({t[0], t[2], t[1], static_cast<Index>(m.points.size() - 1)});
  auto r = check_and_normalise_tet_mesh(m, "three");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("more than two tets"), std::string::npos) << r.error().message;
}

TEST(TetMeshChecks, UnreferencedVerticesAreRemovedWithTags) {
  TetMesh m = cube_tets(1);
  m.points.insert(m.points.begin(), Vec3{5, 5, 5});
  for (auto& t : m.tets)
    for (Index& v : t) ++v;
  m.tags.corners = {0, 1};
  m.tags.corner_refs = {7, 8};
  auto r = check_and_normalise_tet_mesh(m, "unref");
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(r.value().unreferenced_vertices_removed, 1u);
  EXPECT_EQ(m.tags.corners, std::vector<Index>{0});
  EXPECT_EQ(m.tags.corner_refs, std::vector<int>{8});
}

TEST(SurfaceChecks, InwardCubeIsReorientedAndReported) {
  PolySurface s = test::unit_cube_triangles();
  flip_orientation(s);
  auto r = check_and_normalise_surface(s, "inward.obj");
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_TRUE(r.value().reoriented);
  EXPECT_EQ(enclosed_volume_sign(s.points, triangulate(s)), Sign::Positive);
}

TEST(SurfaceChecks, SelfIntersectionAndOpenSurfaceAreRejected) {
  PolySurface s = test::unit_cube_triangles();
  s.points[6] = {0.6, 0.6, -0.5};
  auto r = check_and_normalise_surface(s, "x.obj");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("intersects itself"), std::string::npos) << r.error().message;
  PolySurface open = test::unit_cube_triangles();
  open.facets.pop_back();
  auto o = check_and_normalise_surface(open, "open.obj");
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("not closed"), std::string::npos) << o.error().message;
}

TEST(Validator, HexGridAndTetGridAreValid) {
  for (const CellMesh& m : {test::hex_grid(3), test::tet_grid(3)}) {
    CellMeshValidation v = validate_cell_mesh(m);
    EXPECT_TRUE(v.valid());
    EXPECT_NEAR(v.total_volume, 1.0, 1e-14);
    EXPECT_EQ(v.components, 1u);
    EXPECT_EQ(v.boundary_euler_characteristic, 2);
  }
}

TEST(Validator, InvertedHexIsCaughtByItsCornerTets) {
  CellMesh m = test::hex_grid(2);
  // Push the centre vertex (shared by all 8 hexes) far out: some corner tets flip.
  m.points[13] = {0.5, 0.5, 1.7};
  CellMeshValidation v = validate_cell_mesh(m);
  EXPECT_FALSE(v.find("cells.positive")->passed);
  EXPECT_FALSE(v.valid());
}

TEST(Validator, DuplicatedCellBreaksFaceMatching) {
  CellMesh m = test::hex_grid(1);
  m.add_cell(CellType::Hex, m.cell(CellType::Hex, 0));
  CellMeshValidation v = validate_cell_mesh(m);
  EXPECT_FALSE(v.find("faces.matching")->passed);
}

TEST(Validator, MissingCellLeavesAnInteriorHoleThatIsStillManifold) {
  // Removing the middle hex of a 3x3x3 grid leaves a valid mesh with two
  // boundary components (a cavity): valid, and counted.
  CellMesh m = test::hex_grid(3), out;
  out.points = m.points;
  for (std::size_t i = 0; i < m.block(CellType::Hex).size(); ++i)
    if (i != 13) out.add_cell(CellType::Hex, m.cell(CellType::Hex, i));
  CellMeshValidation v = validate_cell_mesh(out);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.components, 2u);
  EXPECT_NEAR(v.total_volume, 26.0 / 27.0, 1e-14);
}

TEST(Validator, QuadAgainstTwoTrianglesIsAHybridInterface) {
  // Hex [0,1]^3 and, on top, the prism-shaped slab [0,1]^2 x [1,2] as 6 tets
  // whose bottom face is split along a diagonal.
  CellMesh m = test::hex_grid(1);
  CellMesh top = test::tet_grid(1);
  Index base = static_cast<Index>(m.points.size());
  for (Vec3 p : top.points) m.points.push_back(p + Vec3{0, 0, 1});
  for (std::size_t i = 0; i < top.block(CellType::Tet).size(); ++i) {
    const Index* v = top.cell(CellType::Tet, i);
    Index w[4];
    for (int k = 0; k < 4; ++k) {
      // glue the slab's bottom vertices to the hex's top vertices
      Index local = v[k];
      w[k] = top.points[local].z == 0 ? local + 4 : base + local;
    }
    m.add_cell(CellType::Tet, w);
  }
  CellMeshValidation strict = validate_cell_mesh(m);
  EXPECT_EQ(strict.hybrid_interfaces, 1u);
  EXPECT_FALSE(strict.find("faces.hybrid")->passed);
  EXPECT_TRUE(strict.find("boundary.manifold")->passed);
  ValidationOptions allow;
  allow.allow_hybrid = true;
  EXPECT_TRUE(validate_cell_mesh(m, allow).valid());
}

}  // namespace
}  // namespace hexgap
