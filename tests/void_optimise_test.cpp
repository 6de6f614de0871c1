// The tet store's exact refusals and exact rollback, and the void optimiser
// judged against independent facts: the exact orientation of every tet, the
// region's oriented boundary, its volume, and ratings computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "algorithms/fill/boundary_peel.h"
#include "algorithms/fill/star_placement.h"
#include "algorithms/fill/void_optimise.h"
#include "kernel/cells.h"
#include "kernel/exact_volume.h"
#include "kernel/predicates.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "robust/tet_store.h"
#include "test_util.h"

namespace hexgap {
namespace {

std::vector<Tet> tets_of(const CellMesh& m) {
  std::vector<Tet> out;
  for (std::size_t t = 0; t < m.block(CellType::Tet).size(); ++t) {
    const Index* q = m.cell(CellType::Tet, t);
    out.push_back({q[0], q[1], q[2], q[3]});
  }
  return out;
}

std::size_t below(const CellMesh& m, double degrees) {
  std::size_t n = 0;
  for (const Tet& t : tets_of(m))
    n += tet_min_dihedral_degrees(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < degrees;
  return n;
}

double volume(const CellMesh& m) {
  double v = 0;
  for (const Tet& t : tets_of(m)) v += tet_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  return v;
}

// Tets below `degrees` with a vertex off the region's boundary.
std::size_t inner_below(const CellMesh& m, double degrees) {
  std::set<Index> on_boundary;
  for (const auto& f : oriented_boundary(tets_of(m))) on_boundary.insert(f.begin(), f.end());
  std::size_t n = 0;
  for (const Tet& t : tets_of(m))
    n += tet_min_dihedral_degrees(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < degrees &&
         std::any_of(t.begin(), t.end(), [&](Index v) { return !on_boundary.count(v); });
  return n;
}

// Two tets on the face (0, 1, 2), apexes 3 (below) and 4 (above).
TetStore two_tets() {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, -1}, {0.3, 0.3, 1}};
  return TetStore(p, {{0, 2, 1, 3}, {0, 1, 2, 4}});
}

TEST(TetStore, TwoThreeFlipKeepsTheBoundaryAndRollsBackExactly) {
  TetStore store = two_tets();
  const TetStore before = store;
  ASSERT_EQ(orient3d(store.points()[0], store.points()[2], store.points()[1], store.points()[3]), Sign::Positive);
  const std::size_t mark = store.begin();
  const std::vector<Tet> fresh{{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}};
  ASSERT_EQ(store.replace({0, 1}, fresh), TetRefusal::None);
  EXPECT_EQ(store.alive_tets().size(), 3u);
  EXPECT_EQ(oriented_boundary(store.alive_tets()), oriented_boundary({{0, 2, 1, 3}, {0, 1, 2, 4}}));
  EXPECT_EQ(store.tets_around(3, 4).size(), 3u);
  store.rollback(mark);
  EXPECT_TRUE(store.same_state(before));
  EXPECT_EQ(store.rollbacks(), 1u);
}

TEST(TetStore, RefusesWhatWouldNotTileTheCavity) {
  TetStore store = two_tets();
  const TetStore before = store;
  // Reversed orientation: not positive.
  EXPECT_EQ(store.replace({0, 1}, {{4, 3, 0, 1}, {4, 3, 1, 2}, {4, 3, 2, 0}}), TetRefusal::NotPositive);
  // Two of the three: positive, but a hole in the cavity.
  EXPECT_EQ(store.replace({0, 1}, {{3, 4, 0, 1}, {3, 4, 1, 2}}), TetRefusal::BoundaryChanged);
  EXPECT_EQ(store.replace({0, 0}, {}), TetRefusal::DeadTet);
  EXPECT_EQ(store.replace({0}, {{0, 2, 1, 9}}), TetRefusal::BadVertex);
  // A vertex on the region's boundary cannot move, even to a positive place.
  EXPECT_EQ(store.move(3, {0.3, 0.3, -2}), TetRefusal::BoundaryChanged);
  store.lock_vertex(4);
  EXPECT_EQ(store.move(4, {0.3, 0.3, 2}), TetRefusal::LockedVertex);
  EXPECT_TRUE(store.same_state(before));
  EXPECT_EQ(store.log_size(), 0u);
}

TEST(TetStore, MovesAnInnerVertexOnlyWhereItsStarStaysPositive) {
  // The octahedron around its centre 6: eight tets.
  std::vector<Vec3> p{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, 0, 0}};
  std::vector<Tet> tets;
  for (int k = 0; k < 4; ++k) {
    tets.push_back({(k + 1) % 4, k, 4, 6});
    tets.push_back({k, (k + 1) % 4, 5, 6});
  }
  for (const Tet& t : tets) ASSERT_EQ(orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]), Sign::Positive);
  TetStore store(p, tets);
  const TetStore before = store;
  EXPECT_EQ(store.move(6, {2, 0, 0}), TetRefusal::NotPositive);      // outside the octahedron
  EXPECT_EQ(store.move(6, {0.5, 0.5, 0}), TetRefusal::NotPositive);  // on the face (0, 1, ...) plane: flat
  EXPECT_EQ(store.move(6, {0, 0, NAN}), TetRefusal::NotFinite);
  const std::size_t mark = store.begin();
  ASSERT_EQ(store.move(6, {0.2, -0.1, 0.3}), TetRefusal::None);
  store.rollback(mark);
  EXPECT_TRUE(store.same_state(before));
}

// Three tets around a long edge whose ring is a fat triangle: the two tets
// on the triangle rate far better (checked here), so edge removal makes them.
TEST(VoidOptimise, ThreeTwoFlipWhereTheTwoTetsRateBetter) {
  CellMesh m;
  m.points = {{0, 0, 0.8}, {0, 0, -0.8}, {1, 0, 0}, {-0.5, 0.866, 0}, {-0.5, -0.866, 0}};
  const Index a = 0, b = 1;
  for (int i = 0; i < 3; ++i) {
    Index t[4] = {a, b, static_cast<Index>(2 + i), static_cast<Index>(2 + (i + 1) % 3)};
    if (orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != Sign::Positive)
      std::swap(t[2], t[3]);
    m.add_cell(CellType::Tet, t, 0);
  }
  const double old_worst = test::worst_tet_dihedral(m);
  const double two = std::min(tet_min_dihedral_degrees(m.points[2], m.points[3], m.points[4], m.points[a]),
                              tet_min_dihedral_degrees(m.points[2], m.points[3], m.points[4], m.points[b]));
  ASSERT_GT(two, old_worst);
  const double v = volume(m);
  VoidOptimiseOptions o;
  o.target_degrees = 90;  // work on every tet
  const VoidOptimiseStats s = optimise_void_tets(m, o);
  EXPECT_EQ(m.block(CellType::Tet).size(), 2u);
  EXPECT_EQ(s.edge_removals, 1u);
  EXPECT_NEAR(test::worst_tet_dihedral(m), two, 1e-12);
  EXPECT_NEAR(volume(m), v, 1e-15);
}

// A regular tet with one Steiner point v near its centre split into four,
// and, when `with_flat_tet`, a flat tet glued on the face (0, 1, 2) whose
// fourth corner lies just below that face's plane beyond its edge (1, 2):
// all its corners on the region's boundary, so no move makes it better.
// Points 0-3 the regular tet, 4 = v, 5 the flat tet's apex.
CellMesh steiner_in_regular_tet(bool with_flat_tet) {
  CellMesh m;
  const double s = std::sqrt(2.0 / 3.0);
  m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0.5, std::sqrt(3.0) / 6, s}};
  m.points.push_back(0.25 * (m.points[0] + m.points[1] + m.points[2] + m.points[3]) + Vec3{0.01, -0.02, 0.03});
  const Index v = 4;
  Tet base{0, 1, 2, 3};
  if (orient3d(m.points[0], m.points[1], m.points[2], m.points[3]) != Sign::Positive) std::swap(base[1], base[2]);
  for (const auto& f : kTetOutwardFace) {
    const Index t[4] = {base[f[0]], base[f[2]], base[f[1]], v};  // an outward face reversed, then v
    m.add_cell(CellType::Tet, t, 0);
  }
  if (with_flat_tet) {
    m.points.push_back({1.0, 0.6, -0.01});  // beyond edge (1, 2), just below the plane z = 0
    const Index t[4] = {base[0], base[2], base[1], 5};
    m.add_cell(CellType::Tet, t, 0);
  }
  for (const Tet& t : tets_of(m))
    EXPECT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
  return m;
}

VoidOptimiseStats optimise_with_target(CellMesh& m, double degrees) {
  VoidOptimiseOptions o;
  o.target_degrees = degrees;
  return optimise_void_tets(m, o);
}

// No place for v gives its four tets more than about 35.3 degrees (the
// centroid's split, by symmetry), below a 40-degree target; the only better
// tiling is the tet without v, which no flip reaches (v is inside every
// edge's ring): the vertex removal must find it.
TEST(VoidOptimise, RemovesASteinerPointNoPlaceMakesGood) {
  CellMesh m = steiner_in_regular_tet(false);
  const auto boundary = oriented_boundary(tets_of(m));
  const double v = volume(m);
  const VoidOptimiseStats s = optimise_with_target(m, 40);
  EXPECT_EQ(s.vertex_removals, 1u);
  ASSERT_EQ(m.block(CellType::Tet).size(), 1u);
  EXPECT_EQ(m.points.size(), 4u);  // v dropped with the cells that used it
  EXPECT_NEAR(test::worst_tet_dihedral(m), std::acos(1.0 / 3.0) * 180 / M_PI, 1e-9);
  EXPECT_EQ(oriented_boundary(tets_of(m)), boundary);
  EXPECT_NEAR(volume(m), v, 1e-15);
}

// The flat tet is the worst of v's removal cavity before and after (it rates
// below the target, so it joins the cavity, and comes back unchanged): the
// removal is kept because the worst does not drop while the tets below the
// target with an inner vertex do, and the flat tet is left as it was.
TEST(VoidOptimise, RemovesASteinerPointWhoseCavityWorstStays) {
  CellMesh m = steiner_in_regular_tet(true);
  const double flat = tet_min_dihedral_degrees(m.points[0], m.points[1], m.points[2], m.points[5]);
  ASSERT_LT(flat, 5);
  const auto boundary = oriented_boundary(tets_of(m));
  const double v = volume(m);
  const VoidOptimiseStats s = optimise_with_target(m, 40);
  EXPECT_EQ(s.vertex_removals, 1u);
  EXPECT_EQ(inner_below(m, 40), 0u);
  EXPECT_EQ(s.below_with_inner_vertex, 0u);
  EXPECT_EQ(m.block(CellType::Tet).size(), 2u);
  EXPECT_NEAR(test::worst_tet_dihedral(m), flat, 1e-12);
  for (const Tet& t : tets_of(m))
    ASSERT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
  // v (4) is dropped with the cells that used it: the flat tet's apex (5) is now point 4.
  ASSERT_EQ(m.points.size(), 5u);
  auto renumbered = boundary;
  for (auto& f : renumbered) std::replace(f.begin(), f.end(), Index{5}, Index{4});
  EXPECT_EQ(oriented_boundary(tets_of(m)), renumbered);
  EXPECT_NEAR(volume(m), v, 1e-15);
}

// star_rating_above against star_rating at random places of a shaken grid's
// inner vertex: the full rating whenever it beats the floor, otherwise a
// rating at most the floor (so "beats the floor" is decided the same).
TEST(StarPlacement, RatingAboveAFloorDecidesAsTheFullRating) {
  const CellMesh m = test::tet_grid(3);
  TetStore store(m.points, tets_of(m));
  Index v = kNone;
  for (Index i = 0; i < static_cast<Index>(m.points.size()) && v == kNone; ++i)
    if (store.tets_around(i).size() > 20) v = i;  // an inner vertex
  ASSERT_NE(v, kNone);
  const std::vector<TetId> star = store.tets_around(v);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> step(-0.3, 0.3), floor(-1, 40);
  std::size_t first = 0, above = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 x = store.points()[v] + Vec3{step(rng), step(rng), step(rng)};
    const double f = floor(rng), full = star_rating(store, v, star, x);
    const double fast = star_rating_above(store, v, star, x, f, first);
    ASSERT_LT(first, star.size());
    if (full > f) {
      ++above;
      EXPECT_EQ(fast, full);
    } else {
      EXPECT_LE(fast, f);
    }
  }
  EXPECT_GT(above, 50u);
  EXPECT_LT(above, 450u);
}

// The shortfall below `target` of the tets `tets`, rated here.
double shortfall_of(const TetStore& store, const std::vector<TetId>& tets, const std::vector<Index>& moved,
                    const std::vector<Vec3>& places, double target) {
  double sum = 0;
  for (TetId t : tets) {
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) {
      const Index w = store.tet(t)[k];
      const auto it = std::find(moved.begin(), moved.end(), w);
      c[k] = it == moved.end() ? store.points()[w] : places[static_cast<std::size_t>(it - moved.begin())];
    }
    sum += std::max(0.0, target - tet_min_dihedral_degrees(c[0], c[1], c[2], c[3]));
  }
  return sum;
}

// A tet grid (its height scaled) whose inner vertices were moved at random
// by `seed`, each move checked by the store, so the mesh stays valid.
CellMesh shaken_grid(unsigned seed, double sigma, double height = 1) {
  CellMesh m = test::tet_grid(4);
  for (Vec3& p : m.points) p.z *= height;
  TetStore shaker(m.points, tets_of(m));
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0, sigma);
  for (int k = 0; k < 4000; ++k) {
    const Index v = static_cast<Index>(rng() % m.points.size());
    shaker.move(v, shaker.points()[v] + Vec3{step(rng), step(rng), step(rng)});
  }
  m.points = shaker.points();
  return m;
}

// On a shaken grid, pairs of neighbouring inner vertices placed together:
// never a higher shortfall of their stars below the target than where they
// were (rated independently here), strictly lower for most pairs with one.
TEST(StarPlacement, JointPlacesLowerTheShortfallOfTheStars) {
  const CellMesh m = shaken_grid(7, 0.12);
  TetStore store(m.points, tets_of(m));
  for (const auto& f : oriented_boundary(tets_of(m)))
    for (Index v : f) store.lock_vertex(v);
  std::size_t pairs = 0, lower = 0;
  for (Index v = 0; v < static_cast<Index>(m.points.size()) && pairs < 40; ++v) {
    if (store.is_locked(v)) continue;
    Index w = kNone;
    for (TetId t : store.tets_around(v))
      for (Index u : store.tet(t))
        if (u != v && !store.is_locked(u)) w = u;
    if (w == kNone) continue;
    std::vector<TetId> tets = store.tets_around(v);
    for (TetId t : store.tets_around(w))
      if (std::find(tets.begin(), tets.end(), t) == tets.end()) tets.push_back(t);
    const std::vector<Index> both{v, w};
    const double before = shortfall_of(store, tets, {}, {}, 30);
    if (before == 0) continue;
    ++pairs;
    const std::vector<Vec3> x = best_joint_positions(store, both, tets, 30, 40);
    const double after = shortfall_of(store, tets, both, x, 30);
    EXPECT_LE(after, before * (1 + 1e-12));
    lower += after < before;
  }
  EXPECT_GE(pairs, 20u);
  EXPECT_GT(2 * lower, pairs);
}

// On a shaken grid, with bad tets, the optimiser
// must raise the worst angle, lower the count below the target, keep every
// tet strictly positive, the boundary and the boundary's points as they were
// and the volume; the validator agrees.
TEST(VoidOptimise, ImprovesAShakenGridAndKeepsItsBoundary) {
  CellMesh m = shaken_grid(7, 0.12);
  const std::vector<Vec3> start_points = m.points;
  const auto boundary = oriented_boundary(tets_of(m));
  const double v = volume(m), worst = test::worst_tet_dihedral(m);
  const std::size_t bad = below(m, 10), inner_bad = inner_below(m, 10);
  ASSERT_GT(bad, 20u);
  const VoidOptimiseStats s = optimise_void_tets(m);
  EXPECT_EQ(s.below_with_inner_vertex, inner_below(m, 10));
  EXPECT_LE(s.below_with_inner_vertex, inner_bad);  // no move adds one
  EXPECT_EQ(s.below_target_before, bad);
  EXPECT_EQ(s.below_target_after, below(m, 10));
  EXPECT_LT(2 * s.below_target_after, bad) << s.below_target_after << " of " << bad << " left; " << s.edge_removals
                                           << " edge removals, " << s.smoothing_moves << " moves";
  EXPECT_GT(test::worst_tet_dihedral(m), worst);
  EXPECT_GT(s.edge_removals + s.flips_23 + s.smoothing_moves, 0u);
  for (const Tet& t : tets_of(m))
    ASSERT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
  EXPECT_EQ(oriented_boundary(tets_of(m)), boundary);
  for (const auto& f : boundary)
    for (Index p : f) EXPECT_TRUE(same_coordinates(m.points[p], start_points[p]));
  EXPECT_NEAR(volume(m), v, 1e-12);
  EXPECT_TRUE(validate_cell_mesh(m).valid());
}

// Relaxation starts where the other moves stop, and each relaxation raises
// its tets' worst angle and lowers (tets below the target with an inner
// vertex, all tets below it) lexicographically or keeps it: so with it that
// pair ends no higher, and the worst is not lower. The output is
// the same on a second run (the random samples are seeded by the vertex).
TEST(VoidOptimise, RelaxationOnlyAddsToTheOtherMoves) {
  std::size_t relaxations = 0, joint_moves = 0;
  for (unsigned seed : {24u, 32u, 61u}) {
    const CellMesh shaken = shaken_grid(seed, 0.1, 0.2);  // a flat box: its inner vertices have little room
    CellMesh with = shaken, without = shaken, again = shaken;
    VoidOptimiseOptions off;
    off.relax = false;
    const VoidOptimiseStats a = optimise_void_tets(with), b = optimise_void_tets(without, off);
    ASSERT_LT(std::max(a.passes, b.passes), 8u) << "the pass bound cut a run short: the comparison needs convergence";
    EXPECT_LE(std::make_pair(a.below_with_inner_vertex, a.below_target_after),
              std::make_pair(b.below_with_inner_vertex, b.below_target_after))
        << "seed " << seed;
    EXPECT_GE(test::worst_tet_dihedral(with), test::worst_tet_dihedral(without)) << "seed " << seed;
    EXPECT_EQ(b.relaxations, 0u);
    relaxations += a.relaxations;
    joint_moves += a.joint_moves;
    optimise_void_tets(again);
    EXPECT_EQ(tets_of(again), tets_of(with));
    ASSERT_EQ(again.points.size(), with.points.size());
    for (std::size_t i = 0; i < with.points.size(); ++i) EXPECT_TRUE(same_coordinates(again.points[i], with.points[i]));
    EXPECT_TRUE(validate_cell_mesh(with).valid());
  }
  EXPECT_GT(relaxations, 0u) << "no seed exercised a relaxation";
  EXPECT_GT(joint_moves, 0u) << "no seed moved an inner vertex with its neighbours";
}

// The smallest dihedral angle against the six computed edge by edge (the
// angle between the other two corners seen along the edge) on random tets,
// and the regular tet's arccos(1/3).
TEST(Quality, TetMinDihedralIsTheSmallestOfTheSixEdgeAngles) {
  const double regular = tet_min_dihedral_degrees({1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1});
  EXPECT_NEAR(regular, std::acos(1.0 / 3) * 180 / M_PI, 1e-12);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  for (int k = 0; k < 500; ++k) {
    std::array<Vec3, 4> p;
    for (Vec3& q : p) q = {coordinate(rng), coordinate(rng), coordinate(rng)};
    double smallest = 180;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        int o[2], n = 0;
        for (int l = 0; l < 4; ++l)
          if (l != i && l != j) o[n++] = l;
        const Vec3 e = (1 / norm(p[j] - p[i])) * (p[j] - p[i]);
        auto across = [&](Vec3 x) { return (x - p[i]) - dot(x - p[i], e) * e; };
        const Vec3 u = across(p[o[0]]), w = across(p[o[1]]);
        smallest = std::min(smallest, std::acos(std::clamp(dot(u, w) / (norm(u) * norm(w)), -1.0, 1.0)) * 180 / M_PI);
      }
    EXPECT_NEAR(tet_min_dihedral_degrees(p[0], p[1], p[2], p[3]), smallest, 1e-9) << "tet " << k;
  }
  EXPECT_EQ(tet_min_dihedral_degrees({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}), 0);  // a zero face normal
}

// The other cells and their vertices stay; no new tet stands on a quad's corners.
TEST(VoidOptimise, LeavesHexesAndTheirVerticesAlone) {
  CellMesh m = test::tet_grid(3);
  CellMesh hexes = test::hex_grid(3);
  // The first hex of the grid replaces its six tets.
  const Index* h = hexes.cell(CellType::Hex, 0);
  CellBlock& tets = m.block(CellType::Tet);
  tets.vertices.erase(tets.vertices.begin(), tets.vertices.begin() + 24);
  tets.refs.erase(tets.refs.begin(), tets.refs.begin() + 6);
  m.add_cell(CellType::Hex, h, 1);
  std::mt19937 rng(3);
  std::normal_distribution<double> step(0, 0.1);
  {
    TetStore shaker(m.points, tets_of(m));
    for (Index v : m.block(CellType::Hex).vertices) shaker.lock_vertex(v);
    for (int k = 0; k < 2000; ++k) {
      const Index v = static_cast<Index>(rng() % m.points.size());
      shaker.move(v, shaker.points()[v] + Vec3{step(rng), step(rng), step(rng)});
    }
    m.points = shaker.points();
  }
  const std::vector<Vec3> start = m.points;
  optimise_void_tets(m);
  for (Index v : m.block(CellType::Hex).vertices) EXPECT_TRUE(same_coordinates(m.points[v], start[v]));
  const CellTopology& ht = topology(CellType::Hex);
  for (int f = 0; f < 6; ++f) {
    std::array<Index, 4> q{};
    for (int k = 0; k < 4; ++k) q[k] = h[ht.faces[f].v[k]];
    std::sort(q.begin(), q.end());
    for (Tet t : tets_of(m)) {
      std::sort(t.begin(), t.end());
      EXPECT_NE(t, q);
    }
  }
  ValidationOptions vo;
  vo.allow_hybrid = true;
  EXPECT_TRUE(validate_cell_mesh(m, vo).valid());
}

// A tet on a tet's bottom face whose apex lies 1e-12 under it: a flat cap
// with three faces on the boundary. Peeled within a slack larger than its
// height, kept within a smaller one; the result is the upper tet alone.
TEST(BoundaryPeel, PeelsAFlatCapWithinTheSlackOnly) {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1e-12}};
  t.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  t.tet_refs = {0, 0};
  for (const auto& q : t.tets)
    ASSERT_EQ(orient3d(t.points[q[0]], t.points[q[1]], t.points[q[2]], t.points[q[3]]), Sign::Positive);
  const CellMesh start = cell_mesh_from_tets(t, true);
  ASSERT_EQ(start.triangles.size(), 6u);
  CellMesh m = start;
  EXPECT_EQ(peel_flat_boundary_tets(m, 0).peeled, 0u);
  EXPECT_EQ(peel_flat_boundary_tets(m, 1e-14).peeled, 0u);  // below the cap's height: not proven
  EXPECT_EQ(m.block(CellType::Tet).size(), 2u);
  // The certificate subdivides faces to 2^-16 of their size: a slack above
  // that resolution (the unit faces here; 5e-8 on the bunny's) is provable.
  const PeelStats s = peel_flat_boundary_tets(m, 1e-4);
  EXPECT_EQ(s.peeled, 1u);
  EXPECT_NEAR(s.volume, 1e-12 / 6, 1e-20);
  ASSERT_EQ(m.block(CellType::Tet).size(), 1u);
  EXPECT_EQ(m.cell(CellType::Tet, 0)[3], 3);
  remove_unused_points(m);
  EXPECT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_TRUE(validate_cell_mesh(m).valid());
}

// Two nearly coplanar boundary triangles folded by a flat tet whose other
// diagonal the tets above use: peeled, the boundary takes that diagonal.
TEST(BoundaryPeel, PeelsAFlatFoldOfTwoBoundaryTriangles) {
  TetMesh t;
  // The quad 0-1-2-3 in z = 0, its diagonal 0-2 lifted by 1e-12 (the tets
  // above stand on it; the boundary takes the diagonal 1-3 below), the apex 4.
  t.points = {{0, 0, 1e-12}, {1, 0, 0}, {1, 1, 1e-12}, {0, 1, 0}, {0.5, 0.5, 1}};
  t.tets = {{0, 1, 2, 4}, {0, 2, 3, 4}};
  t.tets.push_back({0, 1, 2, 3});
  for (auto& q : t.tets)
    if (orient3d(t.points[q[0]], t.points[q[1]], t.points[q[2]], t.points[q[3]]) != Sign::Positive)
      std::swap(q[2], q[3]);
  for (const auto& q : t.tets)
    ASSERT_EQ(orient3d(t.points[q[0]], t.points[q[1]], t.points[q[2]], t.points[q[3]]), Sign::Positive);
  t.tet_refs = {0, 0, 0};
  CellMesh m = cell_mesh_from_tets(t, true);
  ASSERT_TRUE(validate_cell_mesh(m).valid());
  const PeelStats s = peel_flat_boundary_tets(m, 1e-4);
  EXPECT_EQ(s.peeled, 1u);
  EXPECT_EQ(m.block(CellType::Tet).size(), 2u);
  EXPECT_TRUE(validate_cell_mesh(m).valid());
  std::set<std::array<Index, 3>> boundary;
  for (auto f : m.triangles) {
    std::sort(f.begin(), f.end());
    boundary.insert(f);
  }
  EXPECT_TRUE(boundary.count({0, 1, 2}) && boundary.count({0, 2, 3}));  // the diagonal 0-2
}

}  // namespace
}  // namespace hexgap
