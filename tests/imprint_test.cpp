// §3.2 imprint: analytic parameterizations of a box; random ones must keep a
// closed, intersection-free surface within the restart bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/boundary/imprint.h"
#include "algorithms/boundary/restrict.h"
#include "kernel/exact_volume.h"
#include "robust/self_intersection.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::boundary_surface;
using test::box_tets;

Parameterization scaled(const TetMesh& m, double k) {
  return test::parameterization_of(m, [k](Vec3 x) { return UVW{k * x.x, k * x.y, k * x.z}; });
}

TEST(Imprint, FinerGridOnABoxIsImprintedExactlyOnItsFaces) {
  const int n = 2;
  TetMesh m = box_tets(n);
  auto rp = restrict_to_boundary(m, scaled(m, 2.0));  // isolines every 0.5
  MeshStore store(boundary_surface(m));
  ImprintResult r = imprint_isolines(store, rp);
  EXPECT_EQ(r.restarts.restarts, 0u);
  EXPECT_EQ(store.manifold_problem(), "");
  PolySurface s = store.triangle_quad_surface();
  EXPECT_TRUE(intersecting_facet_pairs(s).empty());
  EXPECT_NEAR(enclosed_volume(s.points, triangulate(s)), 8.0, 1e-12);
  // The 5 x 5 grid points of each face: 6 * 25 - 12 * 5 + 8 = 98 vertices on the box.
  std::set<Index> used;
  for (const Facet& f : s.facets)
    for (int k = 0; k < 3; ++k) used.insert(f.v[k]);
  EXPECT_EQ(used.size(), 98u);
}

TEST(Imprint, RandomParameterizationsStayClosedAndIntersectionFree) {
  const int n = 2;
  TetMesh m = box_tets(n);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    Parameterization p = scaled(m, 1.0 + (trial % 10) * 0.7);
    std::normal_distribution<double> noise(0.0, 0.02 * (trial % 10) + (trial >= 20 ? 0.3 : 0.0));
    for (auto& c : p.corners)
      for (auto& q : c)
        for (double& x : q) x = std::round(x) == x && trial % 2 ? x : x + noise(rng);
    auto rp = restrict_to_boundary(m, p);
    MeshStore store(boundary_surface(m));
    ImprintResult r = imprint_isolines(store, rp);
    EXPECT_LE(r.restarts.restarts, r.restarts.bound);
    EXPECT_EQ(store.manifold_problem(), "");
    PolySurface s = store.triangle_quad_surface();
    EXPECT_TRUE(intersecting_facet_pairs(s).empty());
    EXPECT_NEAR(enclosed_volume(s.points, triangulate(s)), 8.0, 1e-9);
  }
}

TEST(Imprint, RotatedIsolinesCrossTrianglesAnywhere) {
  const int n = 3;
  TetMesh m = box_tets(n);
  const double a = 0.4, c = std::cos(a), sn = std::sin(a);
  Parameterization p = test::parameterization_of(m, [&](Vec3 x) {  // w integer on z faces
    return UVW{1.7 * (c * x.x - sn * x.y) + 0.1, 1.7 * (sn * x.x + c * x.y) + 0.3, x.z};
  });
  auto rp = restrict_to_boundary(m, p);
  std::size_t valid = 0;
  for (const auto& b : rp) valid += b.valid;
  EXPECT_EQ(valid, 2u * 9 * 2);  // the two z faces
  MeshStore store(boundary_surface(m));
  ImprintResult r = imprint_isolines(store, rp);
  EXPECT_GT(r.vertices_added, 20u) << "restarts " << r.restarts.restarts << " flagged " << r.flagged_invalid;
  EXPECT_EQ(store.manifold_problem(), "");
  PolySurface s = store.triangle_quad_surface();
  EXPECT_TRUE(intersecting_facet_pairs(s).empty());
  EXPECT_NEAR(enclosed_volume(s.points, triangulate(s)), 27.0, 1e-9);
}

}  // namespace
}  // namespace hexgap
