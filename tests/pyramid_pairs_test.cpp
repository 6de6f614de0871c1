// Two void tets on a hybrid quad that share their fourth vertex become the
// pyramid they form (pyramids.h): the face then matches, the volume stays.
#include <gtest/gtest.h>

#include <optional>

#include "algorithms/fill/pyramids.h"
#include "algorithms/fill/tetgen_fill.h"
#include "kernel/exact_volume.h"
#include "kernel/predicates.h"
#include "robust/cell_mesh_checks.h"
#include "test_util.h"

namespace hexgap {
namespace {

// The unit hex and its top face (z = 1), oriented out of the hex.
struct HexWithTop {
  CellMesh mesh;
  std::array<Index, 4> top{};
};

HexWithTop hex_with_top() {
  HexWithTop out;
  out.mesh = test::hex_grid(1);
  const Index* h = out.mesh.cell(CellType::Hex, 0);
  const CellTopology& ht = topology(CellType::Hex);
  for (int f = 0; f < 6; ++f) {
    bool top = true;
    for (int k = 0; k < 4; ++k) top = top && out.mesh.points[h[ht.faces[f].v[k]]].z == 1;
    if (!top) continue;
    for (int k = 0; k < 4; ++k) out.top[k] = h[ht.faces[f].v[k]];
  }
  return out;
}

// Adds tet (a, b, c, d), positively oriented.
void add_positive_tet(CellMesh& m, Index a, Index b, Index c, Index d) {
  Index v[4] = {a, b, c, d};
  if (orient3d(m.points[a], m.points[b], m.points[c], m.points[d]) != Sign::Positive) std::swap(v[0], v[1]);
  m.add_cell(CellType::Tet, v, 0);
}

// The unit hex with two void tets on its top face, on the diagonal q0-q2:
// (q0, q1, q2, apex) and (q0, q2, q3, other_apex, or apex without it). The
// top face is listed as a quad with `quad_ref`.
HexWithTop hex_with_two_tets_on_top(Vec3 apex, int quad_ref, std::optional<Vec3> other_apex = std::nullopt) {
  HexWithTop h = hex_with_top();
  CellMesh& m = h.mesh;
  const auto& q = h.top;
  const Index a = static_cast<Index>(m.points.size());
  m.points.push_back(apex);
  const Index b = other_apex ? a + 1 : a;
  if (other_apex) m.points.push_back(*other_apex);
  add_positive_tet(m, q[0], q[1], q[2], a);
  add_positive_tet(m, q[0], q[2], q[3], b);
  m.quads.push_back(q);
  m.quad_refs.push_back(quad_ref);
  return h;
}

double total_volume(const CellMesh& m) {
  double v = 0;
  for (int t = 0; t < kCellTypeCount; ++t)
    for (std::size_t i = 0; i < m.cells[t].size(); ++i) v += cell_volume(m, static_cast<CellType>(t), i);
  return v;
}

TEST(TetPairPyramids, TwoTetsOnAHybridQuadWithOneApexBecomeItsPyramid) {
  HexWithTop h = hex_with_two_tets_on_top({0.5, 0.5, 1.5}, kHybridInterfaceRef);
  CellMesh& m = h.mesh;
  ValidationOptions allow;
  allow.allow_hybrid = true;
  ASSERT_TRUE(validate_cell_mesh(m, allow).valid());
  const double before = total_volume(m);
  const TetPairPyramids p = pyramids_from_tet_pairs(m, kHybridInterfaceRef);
  EXPECT_EQ(p.pyramids, 1u);
  EXPECT_NEAR(p.volume, 1.0 / 6, 1e-15);  // the pyramid of height 1/2 on the unit square
  EXPECT_EQ(m.block(CellType::Tet).size(), 0u);
  EXPECT_EQ(m.block(CellType::Pyramid).size(), 1u);
  EXPECT_TRUE(m.quads.empty());
  const CellMeshValidation strict = validate_cell_mesh(m);  // no hybrid face left
  for (const auto& c : strict.checks) EXPECT_TRUE(c.passed) << c.id;
  EXPECT_NEAR(total_volume(m), before, 1e-12);
}

TEST(TetPairPyramids, TetsWithTwoApexesOrNoHybridQuadStayTets) {
  HexWithTop h = hex_with_two_tets_on_top({0.4, 0.5, 1.5}, kHybridInterfaceRef, Vec3{0.6, 0.5, 1.5});
  EXPECT_EQ(pyramids_from_tet_pairs(h.mesh, kHybridInterfaceRef).pyramids, 0u);
  EXPECT_EQ(h.mesh.block(CellType::Tet).size(), 2u);
  // The same apex but the quad not recorded as hybrid (ref 0): nothing to do.
  HexWithTop g = hex_with_two_tets_on_top({0.5, 0.5, 1.5}, 0);
  EXPECT_EQ(pyramids_from_tet_pairs(g.mesh, kHybridInterfaceRef).pyramids, 0u);
}

TEST(TetPairPyramids, AnInvertedPyramidIsRefused) {
  // The apex below the quad (inside the hex's side): the tets exist but the
  // pyramid on the hex's outward face would be inverted, so nothing changes.
  HexWithTop h = hex_with_two_tets_on_top({0.5, 0.5, 0.5}, kHybridInterfaceRef);
  EXPECT_EQ(pyramids_from_tet_pairs(h.mesh, kHybridInterfaceRef).pyramids, 0u);
  EXPECT_EQ(h.mesh.block(CellType::Tet).size(), 2u);
}

}  // namespace
}  // namespace hexgap
