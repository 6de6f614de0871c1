// §3.3 paint charts and §3.4 simplify: exact counts on analytic
// parameterizations, the minimum-weight triangulation against a brute force,
// and random parameterizations that must keep a closed, manifold,
// intersection-free boundary certified within the Hausdorff bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "algorithms/boundary/imprint.h"
#include "algorithms/boundary/paint_charts.h"
#include "algorithms/boundary/restrict.h"
#include "algorithms/boundary/simplify.h"
#include "kernel/predicates.h"
#include "robust/hausdorff.h"
#include "robust/self_intersection.h"
#include "robust/surface_topology.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::boundary_surface;
using test::box_tets;

struct Built {
  ChartPainting charts;
  QuadDominantBoundary q;
};

Built build(const TetMesh& m, const Parameterization& p, double eps, const QuadFilter& filter = {}) {
  const PolySurface input = boundary_surface(m);
  auto bp = restrict_to_boundary(m, p);
  MeshStore store(input);
  ImprintResult imp = imprint_isolines(store, bp);
  Built b;
  b.charts = paint_charts(store, bp, imp.facet_uv, filter);
  b.q = simplify_charts(store, b.charts, input, eps);
  return b;
}

Parameterization scaled(const TetMesh& m, double k, Vec3 shift = {}) {
  return test::parameterization_of(m, [=](Vec3 x) {
    return UVW{k * x.x + shift.x, k * x.y + shift.y, k * x.z + shift.z};
  });
}

// Closed, manifold, no self-intersection, certified within eps of the input.
void expect_sound(const QuadDominantBoundary& q, const PolySurface& input, double eps) {
  EXPECT_TRUE(analyse_surface_topology(q.surface).problem_facets.empty());
  EXPECT_TRUE(intersecting_facet_pairs(q.surface).empty());
  EXPECT_TRUE(certify_hausdorff(q.surface, input, eps).certified);
  EXPECT_LE(q.restarts.restarts, q.restarts.bound);
}

TEST(QuadFilter, ShapeOfAFoldedQuadIsTheAnalyticOne) {
  // d = (0,1,0) lifted at c = (1,1,1): the normals of the diagonal (a,c)'s
  // triangles are (0,-1,1) and (-1,0,1) (60 degrees apart), those of (b,d)'s
  // (0,0,1) and (-1,-1,1) (54.7); corners 90, 90, 60, 90.
  const QuadShape s = quad_shape({0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0});
  EXPECT_NEAR(s.fold, 60.0, 1e-9);
  EXPECT_NEAR(s.min_corner, 60.0, 1e-9);
  EXPECT_NEAR(s.max_corner, 90.0, 1e-9);
  EXPECT_FALSE(s.degenerate);
  EXPECT_TRUE(quad_shape({0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}).degenerate);
}

TEST(QuadFilter, DistortedQuadsArePaintedAsTriangles) {
  // u = x + y / 2 on a 4-box: the quads of the faces z = 0 and z = 4 are
  // parallelograms (corners 63.4 and 116.6 degrees), those of y = 0 and
  // y = 4 squares; x = const faces have no constant integer coordinate.
  const TetMesh m = box_tets(4);
  const Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x + 0.5 * x.y, x.y, x.z}; });
  // Isolines across the faces' diagonals are not exactly representable:
  // eps = 0 would be unresolved (simplify.h), a tiny eps is not.
  const double eps = 1e-6;
  const Built all = build(m, p, eps);
  EXPECT_FALSE(all.q.unresolved) << all.q.unresolved_reason;
  std::size_t squares = 0, sheared = 0;
  for (const QuadChart& q : all.charts.quads) {
    ASSERT_EQ(q.grid[0].size(), 3u);
    // z-face quads are the sheared ones: their corners' w is all 0 or all 4.
    const bool z_face = q.grid[0][2] == q.grid[1][2] && q.grid[1][2] == q.grid[2][2] && q.grid[2][2] == q.grid[3][2];
    (z_face ? sheared : squares) += 1;
  }
  EXPECT_GT(sheared, 0u);
  EXPECT_GT(squares, 0u);
  EXPECT_EQ(all.charts.filtered_quads, 0u);
  for (double min_angle : {60.0, 70.0}) {
    SCOPED_TRACE(min_angle);
    QuadFilter f;
    f.min_corner_degrees = min_angle;
    const Built filtered = build(m, p, eps, f);
    const std::size_t expected_filtered = min_angle > 63.5 ? sheared : 0;
    EXPECT_EQ(filtered.charts.filtered_quads, expected_filtered);
    EXPECT_EQ(filtered.charts.quads.size(), all.charts.quads.size() - expected_filtered);
    expect_sound(filtered.q, boundary_surface(m), eps);
  }
  QuadFilter flat;
  flat.max_fold_degrees = 1;  // every quad of a box is flat
  EXPECT_EQ(build(m, p, eps, flat).charts.filtered_quads, 0u);
}

TEST(QuadBoundary, BoxWithWholeCellsBecomesItsGridOfQuads) {
  for (double k : {1.0, 2.0}) {  // 3 and 6 cells per side of a 3-box
    SCOPED_TRACE(k);
    TetMesh m = box_tets(3);
    Built b = build(m, scaled(m, k), 0.0);  // eps = 0: nothing may move
    const std::size_t cells = static_cast<std::size_t>(3 * k);
    EXPECT_EQ(b.charts.quads.size(), 6 * cells * cells);
    EXPECT_EQ(b.q.quads, 6 * cells * cells);
    EXPECT_EQ(b.q.surface.triangle_count(), 0u);
    EXPECT_FALSE(b.q.unresolved);
    EXPECT_EQ(b.q.anchors.size(), 4 * b.q.quads);
    // Euler characteristic of a sphere: V - E + F = 2 with E = 2F for quads.
    const std::size_t f = b.q.surface.facets.size();
    EXPECT_EQ(b.q.surface.points.size() + f - 2 * f, 2u);
    expect_sound(b.q, boundary_surface(m), 0.0);
  }
}

TEST(QuadBoundary, OffGridBoundaryKeepsTrianglesAndTheInputShape) {
  // Faces at u = 0.25 + 3k: no constant integer coordinate anywhere, so no
  // quad; simplification may only merge the pieces of each input triangle.
  TetMesh m = box_tets(3);
  const PolySurface input = boundary_surface(m);
  Built b = build(m, scaled(m, 1.0, {0.25, 0.25, 0.25}), 0.0);
  EXPECT_EQ(b.q.quads, 0u);
  EXPECT_EQ(b.q.surface.facets.size(), input.facets.size());
  expect_sound(b.q, input, 0.0);
}

TEST(QuadBoundary, RotatedGridOnABoxGivesQuadsOnlyOnItsIsovalueFaces) {
  TetMesh m = box_tets(4);
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  Parameterization p = test::parameterization_of(m, [&](Vec3 x) {
    return UVW{c * x.x - s * x.y, s * x.x + c * x.y, x.z};
  });
  const double eps = 1e-3 * 4 * std::sqrt(3.0);
  Built b = build(m, p, eps);
  // The faces z = 0 and z = 4 are isovalues: their rotated grid gives quads
  // where whole unit squares fit inside the face.
  EXPECT_GT(b.q.quads, 0u);
  expect_sound(b.q, boundary_surface(m), eps);
}

// The angles at c and d of the triangles (a,b,c) and (b,a,d): their sum is
// at most pi exactly when the edge a-b is locally Delaunay in their plane
// (the empty-circle test, independent of the flips' max-min-angle rule).
double opposite_angle_sum(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  auto angle = [](Vec3 o, Vec3 p, Vec3 q) { return std::atan2(norm(cross(p - o, q - o)), dot(p - o, q - o)); };
  return angle(c, a, b) + angle(d, b, a);
}

TEST(QuadBoundary, TrianglesOnAPlaneFaceEndLocallyDelaunay) {
  // Rotated, scaled grids on boxes: the faces x = const and y = const are
  // no isovalue, so they stay triangles, each face a plane. Every edge
  // between two of its triangles whose quadrilateral is convex must pass
  // the empty circle test, up to the flips' gain threshold (a few degrees).
  struct Case {
    int cells;
    double angle, scale, eps;
  };
  for (const Case& k : {Case{4, 0.5, 0.7, 1e-3}, Case{6, 0.3, 2.1, 1e-2}, Case{8, 0.1, 2.1, 1e-2}}) {
    SCOPED_TRACE(k.cells);
    const TetMesh m = box_tets(k.cells);
    const double c = std::cos(k.angle), s = std::sin(k.angle);
    const Parameterization p = test::parameterization_of(m, [&](Vec3 x) {
      return UVW{k.scale * (c * x.x - s * x.y), k.scale * (s * x.x + c * x.y), 0.7 * x.z};
    });
    const double eps = k.eps * k.cells * std::sqrt(3.0);
    const Built b = build(m, p, eps);
    ASSERT_FALSE(b.q.unresolved);
    expect_sound(b.q, boundary_surface(m), eps);
    EXPECT_GT(b.q.flipped_edges, 0u);
    const auto& P = b.q.surface.points;
    std::map<std::pair<Index, Index>, Index> apex_of_edge;  // directed edge of a triangle -> its third corner
    for (const Facet& F : b.q.surface.facets)
      if (F.size() == 3)
        for (int j = 0; j < 3; ++j) apex_of_edge[{F.v[j], F.v[(j + 1) % 3]}] = F.v[(j + 2) % 3];
    int checked = 0;
    for (const auto& [e, apex] : apex_of_edge) {
      const auto twin = apex_of_edge.find({e.second, e.first});
      if (twin == apex_of_edge.end() || e.first > e.second) continue;
      const Vec3 pa = P[e.first], pb = P[e.second], pc = P[apex], pd = P[twin->second];
      const bool coplanar = std::abs(dot(cross(pb - pa, pc - pa), pd - pa)) < 1e-12;
      const bool convex = dot(cross(pc - pa, pd - pa), cross(pc - pb, pd - pb)) < 0 &&
                          dot(cross(pa - pc, pb - pc), cross(pa - pd, pb - pd)) < 0;
      if (!coplanar || !convex) continue;
      ++checked;
      EXPECT_LE(opposite_angle_sum(pa, pb, pc, pd), M_PI + 0.05) << "edge " << e.first << "-" << e.second;
    }
    EXPECT_GT(checked, 50);
  }
}

TEST(QuadBoundary, RandomParameterizationsStayClosedManifoldAndClose) {
  TetMesh m = box_tets(3);
  const PolySurface input = boundary_surface(m);
  std::mt19937 rng(11);
  int resolved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    Parameterization p = scaled(m, 1.0 + 0.25 * (trial % 4));
    std::normal_distribution<double> noise(0.0, 0.02 * (trial % 5));
    std::uniform_int_distribution<int> coin(0, 9);
    for (auto& corners : p.corners)
      for (auto& q : corners)
        for (double& x : q)
          if (coin(rng) == 0) x += noise(rng);
    const double eps = 0.01 * (1 + trial % 3);
    Built b = build(m, p, eps);
    if (!b.q.unresolved) {
      expect_sound(b.q, input, eps);
      ++resolved;
    }
  }
  EXPECT_GE(resolved, 8);  // an unresolved boundary is a fallback, not an error, but it must stay rare
}

// Every triangulation of a convex polygon (by recursion on the triangle on edge 0-(n-1)).
double brute_min_weight(const std::vector<Vec3>& P, int i, int j) {
  if (j - i < 2) return 0;
  double best = HUGE_VAL;
  for (int k = i + 1; k < j; ++k)
    best = std::min(best, brute_min_weight(P, i, k) + brute_min_weight(P, k, j) + norm(P[k] - P[i]) +
                              norm(P[j] - P[k]) + norm(P[j] - P[i]));
  return best;
}

TEST(QuadBoundary, MinWeightTriangulationEqualsTheBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(0.5, 1.5);
  for (int n = 3; n <= 9; ++n) {
    std::vector<Vec3> P;
    std::vector<VertexId> loop;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * (k + 0.3 * r(rng)) / n;
      P.push_back({r(rng) * std::cos(a), r(rng) * std::sin(a), 0.1 * r(rng)});
      loop.push_back(k);
    }
    auto tris = min_weight_triangulation(P, loop);
    ASSERT_EQ(tris.size(), static_cast<std::size_t>(n - 2));
    double w = 0;
    for (const auto& t : tris) w += norm(P[t[1]] - P[t[0]]) + norm(P[t[2]] - P[t[1]]) + norm(P[t[0]] - P[t[2]]);
    EXPECT_NEAR(w, brute_min_weight(P, 0, n - 1), 1e-12 * w);
  }
}

TEST(QuadBoundary, MinWeightTriangulationNeverMakesAFlatTriangle) {
  // A square with two collinear points on one side: the only non-degenerate
  // triangulations avoid triangles along that side.
  std::vector<Vec3> P{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}};
  std::vector<VertexId> loop{0, 1, 2, 3, 4, 5};
  auto tris = min_weight_triangulation(P, loop);
  ASSERT_EQ(tris.size(), 4u);
  for (const auto& t : tris) EXPECT_FALSE(collinear3d(P[t[0]], P[t[1]], P[t[2]]));
  // Collinear only: no triangulation.
  std::vector<Vec3> L{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_TRUE(min_weight_triangulation(L, {0, 1, 2}).empty());
  // Collinear but for rounding (points of one isoline): the caps along the
  // chain would weigh least (chords 2 + 3 against about 20 for the fan from
  // the far vertex) but are as flat as tets on them would be; the fan is
  // the answer, every triangle at least 1e-5 of its longest edge high.
  std::vector<Vec3> R{{0, 0, 0}, {1, -1e-13, 0}, {2, -1e-13, 0}, {3, 0, 0}, {1.5, 10, 0}};
  auto fan = min_weight_triangulation(R, {0, 1, 2, 3, 4});
  ASSERT_EQ(fan.size(), 3u);
  for (const auto& t : fan) {
    const Vec3 a = R[t[0]], b = R[t[1]], c = R[t[2]];
    const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
    EXPECT_GE(norm(cross(b - a, c - a)) / longest, 1e-5 * longest);
    EXPECT_TRUE(t[0] == 4 || t[1] == 4 || t[2] == 4);
  }
}

}  // namespace
}  // namespace hexgap
