// robust/surface_topology: closedness, manifoldness, orientation, degeneracies.
// Oracle: hand-made surfaces whose defects are known by construction.
#include <gtest/gtest.h>

#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

TEST(SurfaceTopology, CubeIsASolidBoundary) {
  for (const PolySurface& s : {test::unit_cube_triangles(), test::unit_cube_quads()}) {
    SurfaceTopology t = analyse_surface_topology(s);
    EXPECT_TRUE(t.is_solid_boundary());
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
  }
}

TEST(SurfaceTopology, MissingFacetIsABorder) {
  PolySurface s = test::unit_cube_triangles();
  s.facets.pop_back();
  SurfaceTopology t = analyse_surface_topology(s);
  EXPECT_FALSE(t.closed());
  EXPECT_EQ(t.border_edges, 3u);
  EXPECT_EQ(t.problem_facets.size(), 3u);  // the three neighbours of the hole
  ASSERT_FALSE(t.problems.empty());
  EXPECT_NE(t.problems[0].find("border"), std::string::npos);
}

TEST(SurfaceTopology, FlippedFacetIsMisoriented) {
  PolySurface s = test::unit_cube_triangles();
  std::swap(s.facets[0].v[1], s.facets[0].v[2]);
  SurfaceTopology t = analyse_surface_topology(s);
  EXPECT_TRUE(t.closed());
  EXPECT_FALSE(t.oriented());
  EXPECT_EQ(t.misoriented_edges, 3u);
}

TEST(SurfaceTopology, ThreeFacetsOnAnEdgeAreNonManifold) {
  PolySurface s = test::unit_cube_triangles();
  s.points.push_back({0.5, 0.5, -1});
  s.facets.push_back(Facet::triangle(0, 1, 8));
  SurfaceTopology t = analyse_surface_topology(s);
  EXPECT_GT(t.nonmanifold_edges, 0u);
  EXPECT_FALSE(t.manifold());
}

TEST(SurfaceTopology, TwoCubesSharingOneVertexAreNonManifoldAtIt) {
  PolySurface a = test::unit_cube_triangles();
  PolySurface b = test::unit_cube_triangles();
  // second cube at [1,2]^3, sharing vertex (1,1,1) = index 6 of the first
  Index base = static_cast<Index>(a.points.size());
  std::vector<Index> map(8);
  for (int i = 0; i < 8; ++i) {
    if (i == 0) {
      map[i] = 6;
      continue;
    }
    map[i] = static_cast<Index>(a.points.size());
    a.points.push_back(b.points[i] + Vec3{1, 1, 1});
  }
  (void)base;
  for (const Facet& f : b.facets) a.facets.push_back(Facet::triangle(map[f.v[0]], map[f.v[1]], map[f.v[2]]));
  SurfaceTopology t = analyse_surface_topology(a);
  EXPECT_TRUE(t.closed());
  EXPECT_EQ(t.nonmanifold_edges, 0u);
  EXPECT_EQ(t.nonmanifold_vertices, 1u);
  // The problem facets: the triangles around the shared vertex, 5 in each cube
  // (a cube corner lies in 5 of the 12 triangles when every face is split 0-2).
  EXPECT_EQ(t.problem_facets.size(), 10u);
}

TEST(SurfaceTopology, RepeatedDuplicatedAndDegenerateFacets) {
  PolySurface s = test::unit_cube_triangles();
  s.facets.push_back(Facet::triangle(0, 0, 1));
  s.facets.push_back(s.facets[0]);
  s.points.push_back({0.5, 0, 0});  // on edge 0-1
  s.facets.push_back(Facet::triangle(0, 8, 1));
  SurfaceTopology t = analyse_surface_topology(s);
  EXPECT_EQ(t.repeated_vertex_facets, 1u);
  EXPECT_EQ(t.duplicated_facets, 1u);
  EXPECT_EQ(t.degenerate_facets, 1u);
  EXPECT_FALSE(t.clean());
}

TEST(SurfaceTopology, UnreferencedVerticesAreCountedAndRemoved) {
  PolySurface s = test::unit_cube_triangles();
  s.points.insert(s.points.begin(), Vec3{9, 9, 9});
  for (Facet& f : s.facets)
    for (int k = 0; k < 3; ++k) ++f.v[k];
  EXPECT_EQ(analyse_surface_topology(s).unreferenced_vertices, 1u);
  EXPECT_EQ(remove_unreferenced_vertices(s), 1u);
  EXPECT_TRUE(analyse_surface_topology(s).is_solid_boundary());
}

TEST(SelfIntersection, CubeIsClean) {
  EXPECT_TRUE(intersecting_facet_pairs(test::unit_cube_triangles()).empty());
  EXPECT_TRUE(intersecting_facet_pairs(test::unit_cube_quads()).empty());
}

TEST(SelfIntersection, PushedInVertexCrossesTheOppositeFace) {
  // Move a top vertex of the cube through the bottom face: the surface stays
  // closed and manifold but intersects itself.
  PolySurface s = test::unit_cube_triangles();
  s.points[6] = {0.6, 0.6, -0.5};
  EXPECT_FALSE(intersecting_facet_pairs(s).empty());
}

TEST(SelfIntersection, VertexExactlyOnAnotherFaceIsAnIntersection) {
  // Top vertex 6 lowered exactly onto the bottom face (z = 0): touching a face
  // that does not contain the vertex counts as an intersection.
  PolySurface s = test::unit_cube_triangles();
  s.points[6] = {0.75, 0.75, 0};
  SurfaceTopology t = analyse_surface_topology(s);
  ASSERT_TRUE(t.closed() && t.manifold() && t.oriented());
  EXPECT_FALSE(intersecting_facet_pairs(s).empty());
  // Inside the cube instead: the surface is a dented cube, still embedded.
  s.points[6] = {0.75, 0.75, 0.25};
  EXPECT_TRUE(intersecting_facet_pairs(s).empty());
}

}  // namespace
}  // namespace hexgap
