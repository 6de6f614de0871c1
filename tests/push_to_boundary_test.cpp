// algorithms/hexes/push_to_boundary: the outer hexes stretched towards the
// boundary. Checked against closed forms (a block of cubes in a cube grows to
// the margin and stays made of boxes) and against the promises every kept
// hex keeps, re-checked here (exact positivity and boundary contacts, the
// shape bounds and the scaled-Jacobian floors), on a block inside a sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "algorithms/hexes/boundary_contact.h"
#include "algorithms/hexes/hex_shape.h"
#include "algorithms/hexes/push_to_boundary.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

struct Hexes {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 8>> hexes;
};

// The n x n x n grid of cubes of edge `edge` from `origin`.
Hexes block(int n, double edge, Vec3 origin) {
  const CellMesh g = test::hex_grid(n);
  Hexes b;
  for (const Vec3& p : g.points) b.points.push_back(origin + (edge * n) * p);
  for (std::size_t c = 0; c < g.block(CellType::Hex).size(); ++c) {
    std::array<Index, 8> h{};
    for (int k = 0; k < 8; ++k) h[k] = g.cell(CellType::Hex, c)[k];
    b.hexes.push_back(h);
  }
  return b;
}

PolySurface scaled(PolySurface s, double f) {
  for (Vec3& p : s.points) p = f * p;
  return s;
}

// Hex points are not boundary vertices: ids past the boundary's.
std::vector<Index> ids_past(const PolySurface& boundary, std::size_t points) {
  std::vector<Index> id(points);
  for (std::size_t i = 0; i < points; ++i) id[i] = static_cast<Index>(boundary.points.size() + i);
  return id;
}

TEST(PushToBoundary, ABlockInACubeGrowsToTheMarginAndStaysMadeOfBoxes) {
  const PolySurface cube = scaled(test::unit_cube_triangles(), 4);  // [0, 4]^3
  Hexes b = block(3, 1.0, {0.5, 0.5, 0.5});                         // [0.5, 3.5]^3: a gap of half a cell
  const std::vector<Vec3> before = b.points;
  const std::vector<Index> id = ids_past(cube, b.points.size());
  const PushOptions o;
  const PushStats st = push_hexes_to_boundary(b.points, b.hexes, std::vector<char>(b.points.size(), 0), cube, id, o);
  EXPECT_GT(st.moved, 0u);
  for (std::size_t v = 0; v < b.points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double was = before[v][c], now = b.points[v][c];
      if (was == 0.5 || was == 3.5) {
        // On the block's boundary: moved out to the margin. The margin is 0.1
        // of the vertex's mean hex edge, which the stretch makes at most 1.4
        // (so 0.14); the steps land on it, up to the halvings of the margin
        // test (a corner moves along its diagonal).
        const double gap = was == 0.5 ? now : 4 - now;
        EXPECT_GE(gap, 0.1 - 1e-12) << v;
        EXPECT_LE(gap, 0.2) << v;
      } else {
        // Along the block's faces a vertex drifts a little where the
        // normals tilt next to the moving edges and corners.
        EXPECT_NEAR(now, was, 0.05) << v;
      }
    }
  // Nearly boxes still.
  for (const auto& h : b.hexes) {
    EXPECT_TRUE(positive_hex(b.points, h));
    EXPECT_GE(min_corner_scaled_jacobian(b.points, h), 0.99);
  }
  const std::vector<char> touch = touching_boundary(b.points, b.hexes, cube, id);
  EXPECT_EQ(std::count(touch.begin(), touch.end(), 1), 0);
  EXPECT_GT(st.volume_gained, std::pow(3.6, 3) - 27);
}

TEST(PushToBoundary, AnchoredVerticesStayAndOffTheMarginNothingMoves) {
  const PolySurface cube = scaled(test::unit_cube_triangles(), 4);
  Hexes b = block(3, 1.0, {0.5, 0.5, 0.5});
  const std::vector<Vec3> before = b.points;
  std::vector<char> anchored(b.points.size(), 0);
  for (std::size_t v = 0; v < b.points.size(); ++v) anchored[v] = before[v].z == 0.5;
  const std::vector<Index> id = ids_past(cube, b.points.size());
  push_hexes_to_boundary(b.points, b.hexes, anchored, cube, id);
  for (std::size_t v = 0; v < b.points.size(); ++v)
    if (anchored[v]) {
      EXPECT_EQ(norm(b.points[v] - before[v]), 0.0) << v;
    }
  // A block already at the margin everywhere has nothing to gain.
  Hexes tight = block(3, 1.3, {0.05, 0.05, 0.05});  // gap 0.05 < 0.1 x 1.3
  const std::vector<Vec3> tight_before = tight.points;
  const PushStats st = push_hexes_to_boundary(tight.points, tight.hexes, std::vector<char>(tight.points.size(), 0),
                                              cube, ids_past(cube, tight.points.size()));
  EXPECT_EQ(st.moved, 0u);
  for (std::size_t v = 0; v < tight.points.size(); ++v) EXPECT_EQ(norm(tight.points[v] - tight_before[v]), 0.0) << v;
}

constexpr double kBallRadius = 3.0;

// The cubes of edge 0.5 in [-3, 3]^3 whose corners are all within 2.4 of the
// centre of a sphere of radius 3: a staircase with gaps from 0.6 to over a
// cell under a curved boundary.
Hexes staircase_in_ball() {
  Hexes grid = block(12, 0.5, {-3, -3, -3});
  Hexes b;
  std::vector<Index> remap(grid.points.size(), kNone);
  for (const auto& h : grid.hexes) {
    bool inside = true;
    for (Index v : h) inside = inside && norm(grid.points[v]) < 2.4;
    if (!inside) continue;
    std::array<Index, 8> k{};
    for (int c = 0; c < 8; ++c) {
      if (remap[h[c]] == kNone) {
        remap[h[c]] = static_cast<Index>(b.points.size());
        b.points.push_back(grid.points[h[c]]);
      }
      k[c] = remap[h[c]];
    }
    b.hexes.push_back(k);
  }
  return b;
}

// Pushes the staircase with `o` and checks every promise of the header on
// the result, recomputed here: no contact, exact positivity, the shape
// bound, each hex's floor, and the band's budget (the hexes that left the
// 0.95 band at most the band's size less keep_high_share of all, each at
// least min_scaled_jacobian). Returns the stats.
PushStats push_and_check(const PushOptions& o, Hexes& b) {
  const PolySurface ball = scaled(test::icosphere(3), kBallRadius);  // 1,280 triangles, inscribed
  const std::vector<Index> id = ids_past(ball, b.points.size());
  const std::vector<Vec3> before = b.points;
  const PushStats st = push_hexes_to_boundary(b.points, b.hexes, std::vector<char>(b.points.size(), 0), ball, id, o);
  const std::vector<char> touch = touching_boundary(b.points, b.hexes, ball, id);
  const double high = std::max(o.high_scaled_jacobian, o.min_scaled_jacobian);
  std::size_t band = 0, left = 0;
  for (std::size_t i = 0; i < b.hexes.size(); ++i) {
    const auto& h = b.hexes[i];
    EXPECT_FALSE(touch[i]) << i;
    EXPECT_TRUE(positive_hex(b.points, h)) << i;
    EXPECT_TRUE(well_shaped(b.points, h, o.max_condition)) << i;
    const double own = min_corner_scaled_jacobian(before, h), now = min_corner_scaled_jacobian(b.points, h);
    if (own >= high) {
      ++band;
      EXPECT_GE(now, o.min_scaled_jacobian) << i;
      if (now < high) ++left;
    } else {
      EXPECT_GE(now, std::max(kMinHexScaledJacobian, own - o.below_floor_slack)) << i;
    }
  }
  const double keep = std::ceil(o.keep_high_share * static_cast<double>(b.hexes.size()));
  EXPECT_GE(static_cast<double>(band - left), std::min(keep, static_cast<double>(band)));
  EXPECT_EQ(st.left_band, left);
  // Every point stays inside the inscribed sphere's polyhedron, whose faces
  // are at least r cos(the largest triangle's angular radius) from the centre.
  for (const Vec3& p : b.points) EXPECT_LT(norm(p), kBallRadius);
  return st;
}

TEST(PushToBoundary, OnASphereEveryHexKeepsItsPromisesAndItsFloor) {
  Hexes b = staircase_in_ball();
  ASSERT_GT(b.hexes.size(), 20u);
  const PushStats st = push_and_check(PushOptions{}, b);
  EXPECT_GT(st.moved, 0u);
  EXPECT_GT(st.volume_gained, 0);
}

// The band's budget: with keep_high_share 1 (or a floor at the band) no hex
// leaves it; with the default share some do (the staircase's corners lean
// onto the sphere), and the push gains more volume for them.
TEST(PushToBoundary, TheBudgetKeepsTheShareOfHexesInTheBand) {
  PushOptions strict;
  strict.keep_high_share = 1;
  Hexes a = staircase_in_ball();
  const PushStats kept_all = push_and_check(strict, a);
  EXPECT_EQ(kept_all.left_band, 0u);
  PushOptions old_floor;  // the floor at the band: the rule before the budget
  old_floor.min_scaled_jacobian = old_floor.high_scaled_jacobian;
  Hexes c = staircase_in_ball();
  EXPECT_EQ(push_and_check(old_floor, c).left_band, 0u);
  Hexes b = staircase_in_ball();
  const PushStats spent = push_and_check(PushOptions{}, b);
  EXPECT_GT(spent.left_band, 0u);
  EXPECT_GT(spent.volume_gained, kept_all.volume_gained);
}

}  // namespace
}  // namespace hexgap
