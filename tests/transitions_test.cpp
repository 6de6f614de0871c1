// Transitions as data (parameterization/transitions.h, kernel/grid_map.h):
// the group laws against brute force, the exact fit against values off by
// one ulp, and §3-§4 through seams: a box whose every tet re-expresses the
// seamless map through its own random grid map must mesh exactly as the
// seamless map does; a map with a singular edge stays valid, with no quad
// corner on that edge.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "algorithms/boundary/restrict.h"
#include "algorithms/parameterization/transitions.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/grid_map.h"
#include "kernel/predicates.h"
#include "robust/cell_mesh_checks.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;

bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

UVW random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-5, 5);
  return {d(rng), d(rng), d(rng)};
}

GridMap random_map(std::mt19937& rng) {
  GridMap m = cube_rotations()[std::uniform_int_distribution<int>(0, 23)(rng)];
  std::uniform_int_distribution<long> shift(-7, 7);
  for (long& t : m.shift) t = shift(rng);
  return m;
}

TEST(GridMap, TwentyFourDistinctRotationsOfDeterminantOne) {
  const auto& rs = cube_rotations();
  ASSERT_EQ(rs.size(), 24u);
  EXPECT_TRUE(rs.front().is_identity());
  std::set<std::pair<std::array<int, 3>, std::array<int, 3>>> seen;
  for (const GridMap& r : rs) {
    seen.insert({r.perm, r.sign});
    // The determinant of the signed permutation matrix, by its images of the axes.
    const UVW e0 = r.apply(UVW{1, 0, 0}), e1 = r.apply(UVW{0, 1, 0}), e2 = r.apply(UVW{0, 0, 1});
    const double det = e0[0] * (e1[1] * e2[2] - e1[2] * e2[1]) - e1[0] * (e0[1] * e2[2] - e0[2] * e2[1]) +
                       e2[0] * (e0[1] * e1[2] - e0[2] * e1[1]);
    EXPECT_EQ(det, 1);
  }
  EXPECT_EQ(seen.size(), 24u);
}

TEST(GridMap, ComposeAndInverseAgreeWithApplyingInTurn) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const GridMap a = random_map(rng), b = random_map(rng);
    const std::array<long, 3> x{std::uniform_int_distribution<long>(-9, 9)(rng), 3, -4};
    EXPECT_EQ(compose(a, b).apply(x), a.apply(b.apply(x)));
    EXPECT_EQ(inverse(a).apply(a.apply(x)), x);
    EXPECT_TRUE(compose(a, inverse(a)).is_identity());
    const UVW p = random_point(rng);
    EXPECT_EQ(a.image_of_axis(1), [&] {
      const UVW d = a.apply(UVW{0, 1, 0});
      const UVW o = a.apply(UVW{0, 0, 0});
      for (int r = 0; r < 3; ++r)
        if (d[r] != o[r]) return r;
      return -1;
    }());
    (void)p;
  }
}

TEST(GridMap, ExactFitRefusesValuesOneUlpOff) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const GridMap m = random_map(rng);
    const UVW x = random_point(rng);
    UVW y = m.apply(x);
    // x + t rounds for most x: the exact image is only known for dyadic values.
    const UVW dyadic{std::ldexp(std::round(std::ldexp(x[0], 20)), -20),
                     std::ldexp(std::round(std::ldexp(x[1], 20)), -20),
                     std::ldexp(std::round(std::ldexp(x[2], 20)), -20)};
    y = m.apply(dyadic);
    EXPECT_TRUE(maps_exactly(m, dyadic, y));
    UVW off = y;
    off[trial % 3] = std::nextafter(off[trial % 3], 100.0);
    EXPECT_FALSE(maps_exactly(m, dyadic, off));
  }
  // 0.1 + 3 is not exactly 3.1 in doubles: the fit is by the tolerance, not exact.
  GridMap t;
  t.shift = {3, 0, 0};
  EXPECT_FALSE(maps_exactly(t, UVW{0.1, 0, 0}, UVW{3.1, 0, 0}));
  EXPECT_TRUE(maps_exactly(t, UVW{0.5, 0, 0}, UVW{3.5, 0, 0}));
}

// The box's identity map re-expressed in every tet through its own grid map
// (values_t = M_t(x)); the first tet keeps the identity.
Parameterization scrambled(const TetMesh& m, unsigned seed, std::vector<GridMap>* maps = nullptr) {
  std::mt19937 rng(seed);
  Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x, x.y, x.z}; });
  if (maps) maps->assign(m.tets.size(), GridMap{});
  for (std::size_t t = 1; t < m.tets.size(); ++t) {
    const GridMap g = random_map(rng);
    for (auto& c : p.corners[t]) c = g.apply(c);
    if (maps) (*maps)[t] = g;
  }
  return p;
}

TEST(Transitions, RecoverTheMapsThatMadeThem) {
  const TetMesh m = box_tets(3);
  std::vector<GridMap> maps;
  const Parameterization p = scrambled(m, 3, &maps);
  const Transitions tr = compute_transitions(m, p);
  std::size_t interior = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const Index n = tr.neighbor[t][f];
      if (n == kNone) continue;
      ++interior;
      GridMap got;
      ASSERT_TRUE(tr.across(static_cast<Index>(t), f, got));
      EXPECT_TRUE(got == compose(maps[t], inverse(maps[n])));  // n's values -> t's
      EXPECT_TRUE(tr.face[t][f].exact);                        // integer values: decided exactly
    }
  const TransitionCounts& c = tr.counts;
  EXPECT_EQ(c.identity + c.translation + c.rotation + c.singular, interior / 2);
  EXPECT_EQ(c.singular, 0u);
  EXPECT_GT(c.rotation, interior / 4);
  EXPECT_EQ(c.singular_edges, 0u);  // re-expressions compose to the identity around every edge
}

TEST(Transitions, FacesFlaggedInvalidOrNotGridCompatibleAreSingular) {
  const TetMesh m = box_tets(2);
  Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x, x.y, x.z}; });
  p.facet_valid[0] = {0, 0, 0, 0};
  for (auto& c : p.corners[1]) c[0] *= 1.5;  // stretched: no grid map reaches it
  const Transitions tr = compute_transitions(m, p);
  for (int f = 0; f < 4; ++f) {
    GridMap g;
    if (tr.neighbor[0][f] != kNone) {
      EXPECT_FALSE(tr.across(0, f, g));
    }
    if (tr.neighbor[1][f] != kNone && tr.neighbor[1][f] != 0) {
      EXPECT_FALSE(tr.across(1, f, g)) << f;
    }
  }
  EXPECT_GT(tr.counts.singular, 0u);
}

struct Figures {
  std::size_t hexes = 0, tets = 0, quads = 0, boundary_quads = 0;
  double hex_share = 0, quad_area_share = 0;
};

Figures mesh_box(const TetMesh& m, const Parameterization& p, MeshRun* keep = nullptr) {
  MeshOptions o = test::plain_options();
  auto r = mesh_tet_mesh(m, "box", o, &p, nullptr);
  EXPECT_TRUE(r.ok()) << r.error_message();
  if (!r.ok()) return {};
  const MeshRun& run = r.value();
  ValidationOptions vo;
  vo.allow_hybrid = true;
  const CellMeshValidation v = validate_cell_mesh(run.mesh, vo);
  for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id << ": " << (c.examples.empty() ? "" : c.examples[0]);
  Figures f;
  f.hexes = run.mesh.block(CellType::Hex).size();
  f.tets = run.mesh.block(CellType::Tet).size();
  f.quads = run.boundary_stats.used ? run.boundary_stats.quads : 0;
  f.boundary_quads = v.boundary_quads;
  f.quad_area_share = v.boundary_quad_area_share();
  if (keep) *keep = run;
  return f;
}

TEST(SeamsEndToEnd, RandomGridMapsPerTetMeshAsTheSeamlessMap) {
  const int n = 3;
  const TetMesh m = box_tets(n);
  const Figures seamless = mesh_box(m, test::parameterization_of(m, [](Vec3 x) { return UVW{x.x, x.y, x.z}; }));
  EXPECT_EQ(seamless.hexes, static_cast<std::size_t>(n * n * n));
  EXPECT_EQ(seamless.quads, 6u * n * n);
  for (unsigned seed : {1u, 2u, 3u}) {
    MeshRun run;
    const Figures f = mesh_box(m, scrambled(m, seed), &run);
    EXPECT_GT(run.transitions.rotation, 0u);
    EXPECT_EQ(f.hexes, seamless.hexes) << "seed " << seed;
    EXPECT_EQ(f.tets, 0u);
    EXPECT_EQ(f.quads, seamless.quads);
    EXPECT_EQ(f.boundary_quads, 6u * n * n);
    EXPECT_DOUBLE_EQ(f.quad_area_share, 1.0);
  }
}

TEST(SeamsEndToEnd, NoQuadCornerOnASingularEdge) {
  // Box [0,2]^3, identity map, except one tet around the vertical edge
  // (1,1,0)-(1,1,1): its corner off the edge on one side takes the value
  // turned a quarter about the edge's line. Every face around the edge
  // still glues, but the maps compose to that quarter turn: a singular edge
  // that meets the boundary at (1,1,0).
  const TetMesh m = box_tets(2);
  Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x, x.y, x.z}; });
  Index e0 = kNone, e1 = kNone;
  for (Index v = 0; v < static_cast<Index>(m.points.size()); ++v) {
    if (same(m.points[v], {1, 1, 0})) e0 = v;
    if (same(m.points[v], {1, 1, 1})) e1 = v;
  }
  ASSERT_NE(e0, kNone);
  ASSERT_NE(e1, kNone);
  bool made = false;
  for (std::size_t t = 0; t < m.tets.size() && !made; ++t) {
    const auto& T = m.tets[t];
    int has = 0;
    for (Index v : T) has += v == e0 || v == e1;
    if (has != 2) continue;
    for (int k = 0; k < 4 && !made; ++k) {
      if (T[k] == e0 || T[k] == e1) continue;
      for (int turn : {1, -1}) {
        Parameterization q = p;
        const UVW x = q.corners[t][k];
        q.corners[t][k] = turn > 0 ? UVW{2 - x[1], x[0], x[2]} : UVW{x[1], 2 - x[0], x[2]};
        const auto& c = q.corners[t];
        const Sign s = orient3d({c[0][0], c[0][1], c[0][2]}, {c[1][0], c[1][1], c[1][2]}, {c[2][0], c[2][1], c[2][2]},
                                {c[3][0], c[3][1], c[3][2]});
        if (s != Sign::Positive) continue;
        const Transitions tr = compute_transitions(m, q);
        if (tr.counts.singular_edges == 0) continue;
        EXPECT_TRUE(tr.on_singular_edge[e0]);
        p = q;
        made = true;
        break;
      }
    }
  }
  ASSERT_TRUE(made);
  MeshRun run;
  mesh_box(m, p, &run);
  EXPECT_GT(run.transitions.singular_edges, 0u);
  ASSERT_TRUE(run.boundary_stats.used) << run.boundary_stats.fallback;
  EXPECT_GT(run.boundary_stats.singular_corner_charts, 0u);
  for (const auto& quad : run.mesh.quads)
    for (Index v : quad) EXPECT_FALSE(same(run.mesh.points[v], {1, 1, 0})) << "a quad corner on the singular edge";
  EXPECT_GT(run.mesh.quads.size(), 0u);  // the rest of the boundary keeps its quads
}

}  // namespace
}  // namespace hexgap
