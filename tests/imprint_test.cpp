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
    // No triangle flat to rounding (three points of one box edge, say): a
    // tet on it would be too.
    for (const Facet& f : s.facets) {
      if (f.size() != 3) continue;
      const Vec3 a = s.points[f.v[0]], b = s.points[f.v[1]], c = s.points[f.v[2]];
      const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
      EXPECT_GT(norm(cross(b - a, c - a)) / (longest * longest), 1e-12) << "at " << a.x << " " << a.y << " " << a.z;
    }
  }
}

// A triangle without a parameterization keeps the vertices its neighbours
// cut on its edges, and is triangulated from them: never into a triangle on
// three points of one of its edges (flat, whatever the rounding; the
// bunny's boundary had one, and a flat tet on it).
TEST(Imprint, AFacetWithoutParameterizationGetsNoFlatTriangle) {
  const TetMesh m = box_tets(2);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> scale(1.1, 3.9), shift(0.0, 1.0);
  std::size_t flat = 0, flagged = 0;
  for (int trial = 0; trial < 30; ++trial) {
    // Only the two x faces lie on integers; their isolines cut the edges
    // they share with the others at fractions that barycentric coordinates
    // round.
    const double sy = scale(rng), sz = scale(rng), oy = shift(rng), oz = shift(rng);
    const Parameterization p = test::parameterization_of(m, [&](Vec3 x) {
      return UVW{2 * x.x, sy * x.y + oy, sz * x.z + oz};
    });
    MeshStore store(boundary_surface(m));
    flagged += imprint_isolines(store, restrict_to_boundary(m, p)).flagged_invalid;
    const PolySurface s = store.triangle_quad_surface();
    for (const Facet& f : s.facets) {
      if (f.size() != 3) continue;
      const Vec3 a = s.points[f.v[0]], b = s.points[f.v[1]], c = s.points[f.v[2]];
      const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
      flat += !(norm(cross(b - a, c - a)) > 1e-12 * longest * longest);
    }
  }
  EXPECT_EQ(flat, 0u) << flagged << " facets flagged";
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
