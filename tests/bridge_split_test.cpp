// algorithms/tetrahedralize/bridge_split: oracles are an analytic cube
// (its Kuhn split around the main diagonal), exact positivity, the volume,
// the boundary triangles as sets, and a brute-force count of the tets whose
// four vertices lie on the boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "algorithms/models/builtin_part.h"
#include "algorithms/tetrahedralize/bridge_split.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "kernel/face_key.h"
#include "kernel/predicates.h"
#include "robust/tet_mesh_checks.h"

namespace hexgap {
namespace {

std::set<FaceKey> boundary_keys(const TetMesh& m) {
  std::set<FaceKey> out;
  for (const auto& t : tet_boundary_triangles(m)) out.insert(make_key(t));
  return out;
}

// Tets with all four vertices on the boundary, by brute force.
std::size_t tets_on_the_boundary_only(const TetMesh& m) {
  std::vector<char> on(m.points.size(), 0);
  for (const auto& t : tet_boundary_triangles(m))
    for (Index v : t) on[v] = 1;
  return std::count_if(m.tets.begin(), m.tets.end(),
                       [&](const std::array<Index, 4>& t) { return on[t[0]] && on[t[1]] && on[t[2]] && on[t[3]]; });
}

void expect_valid(TetMesh m) {
  for (const auto& t : m.tets)
    ASSERT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
  auto check = check_and_normalise_tet_mesh(m, "split");
  ASSERT_TRUE(check.ok()) << check.error_message();
  EXPECT_FALSE(check.value().reoriented);
}

// The unit cube as six tets around the diagonal 0-7 (corner i at the bits of i).
TetMesh kuhn_cube() {
  TetMesh m;
  for (int i = 0; i < 8; ++i) m.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (const auto& p : paths) {
    std::array<Index, 4> t{0, p[0], p[1], 7};
    if (orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != Sign::Positive)
      std::swap(t[2], t[3]);
    m.tets.push_back(t);
  }
  m.tet_refs.assign(m.tets.size(), 5);
  return m;
}

TEST(BridgeSplit, KuhnCubeIsSplitAtItsCentre) {
  TetMesh m = kuhn_cube();
  const auto before = boundary_keys(m);
  EXPECT_EQ(tets_on_the_boundary_only(m), 6u);
  const BridgeSplitStats st = split_boundary_bridges(m);
  EXPECT_EQ(st.edges_split, 1u);  // only the diagonal is interior
  EXPECT_EQ(st.edges_kept, 0u);
  EXPECT_EQ(st.tets_added, 6u);
  ASSERT_EQ(m.points.size(), 9u);
  EXPECT_EQ(m.points[8].x, 0.5);
  EXPECT_EQ(m.points[8].y, 0.5);
  EXPECT_EQ(m.points[8].z, 0.5);
  EXPECT_EQ(m.tets.size(), 12u);
  EXPECT_EQ(m.tet_refs, std::vector<int>(12, 5));
  EXPECT_EQ(tets_on_the_boundary_only(m), 0u);
  EXPECT_EQ(boundary_keys(m), before);
  EXPECT_DOUBLE_EQ(tet_mesh_volume(m), 1.0);
  expect_valid(m);
}

TEST(BridgeSplit, OneTetHasNoInteriorEdgeAndStaysAsItIs) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  m.tet_refs = {0};
  const BridgeSplitStats st = split_boundary_bridges(m);
  EXPECT_EQ(st.edges_split, 0u);
  EXPECT_EQ(m.tets.size(), 1u);
}

TEST(BridgeSplit, TetgenMeshKeepsItsBoundaryAndVolumeAndLosesEveryTetOnTheBoundaryOnly) {
  BlockWithHole params;
  TetgenOptions o;
  o.max_edge = 0.3;
  auto r = tetrahedralize_surface(make_block_with_hole(params), o);
  ASSERT_TRUE(r.ok()) << r.error_message();
  TetMesh m = r.value().mesh;
  const std::size_t points = m.points.size(), tets = m.tets.size();
  const auto before = boundary_keys(m);
  const double volume = tet_mesh_volume(m);
  ASSERT_GT(tets_on_the_boundary_only(m), 0u);  // the part's edges make TetGen cap them
  const BridgeSplitStats st = split_boundary_bridges(m);
  EXPECT_GT(st.edges_split, 0u);
  EXPECT_EQ(m.points.size(), points + st.edges_split);
  EXPECT_EQ(m.tets.size(), tets + st.tets_added);
  EXPECT_EQ(boundary_keys(m), before);
  EXPECT_NEAR(tet_mesh_volume(m) / volume, 1.0, 1e-12);
  // A tet left on the boundary only has every edge on the boundary (no bridge
  // to split) or sits around a kept edge.
  if (st.edges_kept == 0) {
    std::set<std::array<Index, 2>> boundary_edges;
    for (const auto& t : tet_boundary_triangles(m))
      for (int i = 0; i < 3; ++i)
        boundary_edges.insert({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    std::vector<char> on(m.points.size(), 0);
    for (const auto& t : tet_boundary_triangles(m))
      for (Index v : t) on[v] = 1;
    for (const auto& e : tet_mesh_edges(m))
      EXPECT_FALSE(on[e[0]] && on[e[1]] && !boundary_edges.count(e)) << e[0] << "-" << e[1];
  }
  expect_valid(m);
  // Splitting again finds nothing.
  EXPECT_EQ(split_boundary_bridges(m).edges_split, 0u);
}

}  // namespace
}  // namespace hexgap
