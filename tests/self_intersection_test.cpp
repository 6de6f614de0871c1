// robust/self_intersection: the box-accelerated test against CGAL's
// Polygon_mesh_processing::self_intersections (triangle meshes), against the
// all-pairs brute force, and the incremental index against a full recompute.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/models/builtin_part.h"
#include "robust/reference/cgal_self_intersections.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "tests/test_util.h"
#include "tools/io/mesh_io.h"

namespace hexgap {
namespace {

TEST(SelfIntersection, AgreesWithCgalOnThePerturbedBuiltinPart) {
  PolySurface base = make_block_with_hole();
  std::size_t total = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    PolySurface s = test::perturbed(base, seed, 40, 0.02);
    auto ours = test::pairs_only(intersecting_facet_pairs(s));
    auto cgal = reference::cgal_intersecting_facet_pairs(s);
    EXPECT_EQ(ours, cgal) << "seed " << seed;
    EXPECT_EQ(!cgal.empty(), reference::cgal_does_self_intersect(s));
    total += cgal.size();
  }
  EXPECT_GT(total, 50u);  // the perturbations really create intersections
}

TEST(SelfIntersection, BoxCandidatesMissNothingThatBruteForceFinds) {
  PolySurface base = make_block_with_hole(BlockWithHole{2.0, 1.25, 1.5, 0.6, 16});
  for (unsigned seed = 1; seed <= 4; ++seed) {
    PolySurface s = test::perturbed(base, seed, 30, 0.05);
    EXPECT_EQ(intersecting_facet_pairs(s), intersecting_facet_pairs_brute_force(s)) << seed;
  }
}

TEST(SelfIntersection, QuadSurfacesUseBothDiagonals) {
  // A cube whose top face is a saddle: quad 1 lifted at one corner, and a
  // small triangle fin poking just under one of the two diagonals only.
  PolySurface s = test::unit_cube_quads();
  EXPECT_TRUE(intersecting_facet_pairs(s).empty());
  s.points[6].z = 1.5;  // top quad (4,5,6,7) becomes non-planar
  EXPECT_TRUE(intersecting_facet_pairs(s).empty());
  // Push vertex 4 (opposite of 6 on the top quad) down below the 5-7 diagonal
  // plane: one diagonal folds through the other.
  s.points[4].z = -0.5;
  auto pairs = intersecting_facet_pairs(s);
  EXPECT_FALSE(pairs.empty());
}

TEST(SelfIntersection, IncrementalIndexMatchesAFullRecompute) {
  PolySurface s = make_block_with_hole();
  IncrementalIntersectionIndex index(s);
  EXPECT_EQ(index.indexed_facets(), s.facets.size());
  std::mt19937 rng(7);
  std::uniform_int_distribution<Index> pick(0, static_cast<Index>(s.points.size()) - 1);
  std::normal_distribution<double> g(0.0, 0.08);
  for (int step = 0; step < 40; ++step) {
    Index v = pick(rng);
    s.points[v] = s.points[v] + Vec3{g(rng), g(rng), g(rng)};
    std::vector<Index> touched;
    for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f)
      for (int k = 0; k < s.facets[f].size(); ++k)
        if (s.facets[f].v[k] == v) touched.push_back(f);
    index.update(s, touched, touched);
    // The local re-check must find exactly the full-recompute pairs involving a touched facet.
    auto local = index.intersections_of(s, touched);
    std::vector<std::pair<Index, Index>> expected;
    for (const auto& p : intersecting_facet_pairs(s))
      if (std::find(touched.begin(), touched.end(), p.first) != touched.end() ||
          std::find(touched.begin(), touched.end(), p.second) != touched.end())
        expected.push_back(p);
    EXPECT_EQ(local, expected) << "step " << step;
  }
}

}  // namespace
}  // namespace hexgap
