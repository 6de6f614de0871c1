// robust/mesh_store and robust/restart_loop: random operation sequences keep a
// closed 2-manifold and roll back to the identical store; the restart loop
// terminates within its bound under adversarial blame.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/models/builtin_part.h"
#include "kernel/check.h"
#include "robust/mesh_store.h"
#include "robust/restart_loop.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

std::vector<std::array<VertexId, 3>> fan(const std::vector<VertexId>& loop) {
  std::vector<std::array<VertexId, 3>> tris;
  for (std::size_t k = 1; k + 1 < loop.size(); ++k) tris.push_back({loop[0], loop[k], loop[k + 1]});
  return tris;
}

// One random operation; returns true when it was applied.
bool random_operation(MeshStore& s, std::mt19937& rng) {
  std::vector<FacetId> alive = s.alive_facets();
  FacetId f = alive[std::uniform_int_distribution<std::size_t>(0, alive.size() - 1)(rng)];
  const auto corners = s.facet(f).corners;
  const int n = static_cast<int>(corners.size());
  switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0: {  // split an edge of f at its midpoint
      int k = std::uniform_int_distribution<int>(0, n - 1)(rng);
      VertexId a = corners[k], b = corners[(k + 1) % n];
      Vec3 m = 0.5 * (s.vertices()[a].position + s.vertices()[b].position);
      return s.split_edge(a, b, m) == OpRefusal::None;
    }
    case 1: {
      if (n < 4) return false;
      int i = std::uniform_int_distribution<int>(0, n - 1)(rng),
          j = (i + 2 + std::uniform_int_distribution<int>(0, n - 4)(rng)) % n;
      return s.split_facet(f, i, j) == OpRefusal::None;
    }
    case 2: {  // fan triangulation
      std::vector<std::array<int, 3>> tris;
      for (int k = 1; k + 1 < n; ++k) tris.push_back({0, k, k + 1});
      return s.triangulate_facet(f, tris) == OpRefusal::None;
    }
    case 3: {  // remove a corner of f, fan-filling its hole
      VertexId v = corners[std::uniform_int_distribution<int>(0, n - 1)(rng)];
      std::vector<VertexId> loop = s.link_loop(v);
      if (loop.size() < 3) return false;
      return s.remove_vertex(v, fan(loop)) == OpRefusal::None;
    }
    case 4: {  // flip an edge of f
      int k = std::uniform_int_distribution<int>(0, n - 1)(rng);
      return s.flip_edge(corners[k], corners[(k + 1) % n]) == OpRefusal::None;
    }
    default:
      return s.flag_facet(f, std::uniform_int_distribution<int>(0, 1)(rng) == 1) == OpRefusal::None;
  }
}

TEST(MeshStore, RandomOperationsKeepAManifoldAndRollBackExactly) {
  const PolySurface input = make_block_with_hole(BlockWithHole{2.0, 1.25, 1.5, 0.6, 16});
  for (unsigned seed = 1; seed <= 6; ++seed) {
    MeshStore store(input);
    const MeshStore original = store;
    ASSERT_EQ(store.manifold_problem(), "");
    std::mt19937 rng(seed);
    const std::size_t outer = store.begin();
    int applied = 0;
    MeshStore middle = store;
    std::size_t mid_mark = 0;
    for (int i = 0; i < 3000; ++i) {
      if (i == 1500) {
        middle = store;
        mid_mark = store.begin();
      }
      if (random_operation(store, rng)) {
        ++applied;
        if (i % 50 == 0) {
          ASSERT_EQ(store.manifold_problem(), "") << "seed " << seed << " op " << i;
        }
      }
    }
    ASSERT_EQ(store.manifold_problem(), "");
    EXPECT_GT(applied, 1000);
    store.rollback(mid_mark);
    EXPECT_TRUE(store.same_state(middle)) << "nested rollback, seed " << seed;
    store.rollback(outer);
    EXPECT_TRUE(store.same_state(original)) << "seed " << seed;
    EXPECT_EQ(store.log_size(), 0u);
  }
}

TEST(MeshStore, EveryOperationKindIsRefusedWithoutChangeWhenInvalid) {
  MeshStore store(test::unit_cube_triangles());
  const MeshStore before = store;
  EXPECT_EQ(store.split_edge(0, 6, Vec3{0.5, 0.5, 0.5}), OpRefusal::NotAnEdge);
  EXPECT_EQ(store.split_edge(0, 1, Vec3{NAN, 0, 0}), OpRefusal::NotFinite);
  EXPECT_EQ(store.split_facet(0, 0, 2), OpRefusal::TooFewCorners);
  EXPECT_EQ(store.triangulate_facet(0, {{0, 1, 1}}), OpRefusal::NotATriangulation);
  EXPECT_EQ(store.triangulate_facet(99, {{0, 1, 2}}), OpRefusal::DeadElement);
  store.lock_vertex(0);
  EXPECT_EQ(store.remove_vertex(0, {}), OpRefusal::LockedVertex);
  EXPECT_EQ(store.remove_vertex(1, {{0, 2, 3}}), OpRefusal::NotATriangulation);
  EXPECT_EQ(store.flip_edge(0, 6), OpRefusal::NotAnEdge);
  EXPECT_EQ(store.flip_edge(0, 99), OpRefusal::DeadElement);
  EXPECT_TRUE(store.same_state(before));
  MeshStore quads(test::unit_cube_quads());
  EXPECT_EQ(quads.flip_edge(4, 5), OpRefusal::NotATriangulation);
}

// A flip on a tetrahedron's surface would make the edge its other diagonal
// already is; on an octahedron it is a plain flip, undone by flipping back.
TEST(MeshStore, FlipEdgeSwapsTheDiagonalAndKeepsTheOrientation) {
  PolySurface tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.facets = {Facet::triangle(0, 2, 1), Facet::triangle(0, 1, 3), Facet::triangle(1, 2, 3), Facet::triangle(0, 3, 2)};
  MeshStore t(tet);
  EXPECT_EQ(t.flip_edge(0, 1), OpRefusal::NonManifold);
  // An octahedron: apexes 4 (top) and 5 (bottom) over the square 0 1 2 3.
  PolySurface oct;
  oct.points = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 4; ++k) {
    oct.facets.push_back(Facet::triangle(k, (k + 1) % 4, 4));
    oct.facets.push_back(Facet::triangle((k + 1) % 4, k, 5));
  }
  MeshStore s(oct);
  const MeshStore before = s;
  s.lock_vertex(5);
  EXPECT_EQ(s.flip_edge(0, 1), OpRefusal::LockedVertex);
  MeshStore u(oct);
  FacetId first = kNone;
  ASSERT_EQ(u.flip_edge(0, 1, &first), OpRefusal::None);
  EXPECT_EQ(u.manifold_problem(), "");
  EXPECT_EQ(u.op_kind(0), OpKind::FlipEdge);
  EXPECT_EQ(u.facet(first).corners, (std::vector<VertexId>{1, 4, 5}));
  EXPECT_EQ(u.facet(first + 1).corners, (std::vector<VertexId>{4, 0, 5}));
  // The enclosed volume (divergence theorem) is the octahedron's minus the
  // tetrahedron 0 1 4 5 the flip cuts away: 4/3 - 1/3.
  double volume = 0;
  for (FacetId f : u.alive_facets()) {
    const auto& c = u.facet(f).corners;
    const Vec3 p = u.vertices()[c[0]].position, q = u.vertices()[c[1]].position, r = u.vertices()[c[2]].position;
    volume += dot(p, cross(q, r)) / 6;
  }
  EXPECT_NEAR(volume, 4.0 / 3 - 1.0 / 3, 1e-12);
  u.rollback(0);
  EXPECT_TRUE(u.same_state(before));
}

TEST(MeshStore, ProvenanceNamesTheInputFacetAndTheRemovedVertex) {
  MeshStore store(test::unit_cube_quads());
  VertexId v = kNone;
  ASSERT_EQ(store.split_edge(4, 5, Vec3{0.5, 0, 1}, &v), OpRefusal::None);
  // The top quad (4,5,6,7) became a pentagon; cut it and triangulate.
  FacetId a = kNone, b = kNone;
  const auto& top = store.facet(1).corners;
  ASSERT_EQ(top.size(), 5u);
  ASSERT_EQ(store.split_facet(1, 1, 3, &a, &b), OpRefusal::None);
  EXPECT_EQ(store.facet(a).provenance.input_facet, 1);
  EXPECT_EQ(store.facet(b).provenance.input_facet, 1);
  EXPECT_EQ(store.facet(a).provenance.created_by, 1);
  std::vector<VertexId> loop = store.link_loop(v);
  ASSERT_EQ(loop.size(), 6u);  // 5, 6 (facet a), 7, 4 (facet b), 0, 1 (side quad)
  ASSERT_EQ(store.remove_vertex(v, fan(loop)), OpRefusal::None);
  std::vector<FacetId> alive = store.alive_facets();
  FacetId last = alive.back();
  EXPECT_EQ(store.facet(last).provenance.removed_vertex, v);
  EXPECT_EQ(store.manifold_problem(), "");
  EXPECT_EQ(store.op_kind(0), OpKind::SplitEdge);
}

TEST(MeshStore, CompactRenumbersAndKeepsTheSurface) {
  MeshStore store(test::unit_cube_quads());
  VertexId v;
  ASSERT_EQ(store.split_edge(4, 5, Vec3{0.5, 0, 1}, &v), OpRefusal::None);
  auto loop = store.link_loop(v);
  ASSERT_EQ(loop.size(), 6u);  // 5, 6, 7, 4 (top pentagon) and 0, 1 (side quad)
  ASSERT_EQ(store.remove_vertex(v, fan(loop)), OpRefusal::None);
  store.compact();
  EXPECT_EQ(store.vertices().size(), 8u);
  EXPECT_EQ(store.manifold_problem(), "");
  EXPECT_EQ(store.log_size(), 0u);
}

// Restart loop with an adversarial blame: every run "conflicts" while any
// item is unlocked, blaming a random mix of locked and unlocked items.
TEST(RestartLoop, TerminatesWithinItsBoundUnderAdversarialBlame) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    MeshStore store(test::unit_cube_triangles());
    const MeshStore original = store;
    std::mt19937 rng(seed);
    const std::size_t items = 50;
    std::vector<char> locked(items, 0);
    RestartLoop loop;
    loop.lockable_items = items;
    loop.is_locked = [&](Index i) { return locked[i] != 0; };
    loop.lock = [&](Index i) { locked[i] = 1; };
    loop.step = [&](MeshStore& s) { s.flag_facet(0, false); };  // a real, undoable change
    loop.blame = [&](const MeshStore&) {
      std::vector<Index> unlocked, out;
      for (std::size_t i = 0; i < items; ++i)
        if (!locked[i]) unlocked.push_back(static_cast<Index>(i));
      if (unlocked.empty()) return out;
      out.push_back(unlocked[std::uniform_int_distribution<std::size_t>(0, unlocked.size() - 1)(rng)]);
      for (int k = 0; k < 5; ++k)
        out.push_back(static_cast<Index>(std::uniform_int_distribution<std::size_t>(0, items - 1)(rng)));
      return out;
    };
    RestartStats st = run_restart_loop(store, loop);
    EXPECT_LE(st.restarts, st.bound);
    EXPECT_EQ(st.bound, items);
    EXPECT_EQ(st.runs, st.restarts + 1);
    EXPECT_FALSE(store.facet(0).valid_param);  // the last run was committed
    EXPECT_EQ(store.rollbacks(), st.restarts);
  }
}

TEST(RestartLoop, BlamingOnlyLockedItemsIsAContractViolation) {
  MeshStore store(test::unit_cube_triangles());
  std::vector<char> locked(4, 1);
  RestartLoop loop;
  loop.lockable_items = 4;
  loop.is_locked = [&](Index i) { return locked[i] != 0; };
  loop.lock = [&](Index i) { locked[i] = 1; };
  loop.step = [](MeshStore&) {};
  loop.blame = [](const MeshStore&) { return std::vector<Index>{2}; };
  EXPECT_THROW(run_restart_loop(store, loop), InternalError);
}

}  // namespace
}  // namespace hexgap
