// algorithms/hexes/shape_repair: oracles are a regular grid (a displaced
// inner vertex goes back to where the grid has it), and a brute-force
// evaluation of well_shaped and positive_hex on every cell before and after
// random displacements (no good cell turns bad; anchored points stay).
#include <gtest/gtest.h>

#include <random>

#include "algorithms/hexes/hex_shape.h"
#include "algorithms/hexes/shape_repair.h"

namespace hexgap {
namespace {

struct Grid {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 8>> hexes;
  std::vector<char> anchored;  // the grid's outer points
  int n;                       // points per side
  Index id(int i, int j, int k) const { return static_cast<Index>((k * n + j) * n + i); }
};

// n^3 points at the integers, (n-1)^3 unit cubes in cells.h's hex order.
Grid grid(int n) {
  Grid g;
  g.n = n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        g.points.push_back({double(i), double(j), double(k)});
        g.anchored.push_back(i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1);
      }
  for (int k = 0; k + 1 < n; ++k)
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i)
        g.hexes.push_back({g.id(i, j, k), g.id(i + 1, j, k), g.id(i + 1, j + 1, k), g.id(i, j + 1, k),
                           g.id(i, j, k + 1), g.id(i + 1, j, k + 1), g.id(i + 1, j + 1, k + 1), g.id(i, j + 1, k + 1)});
  return g;
}

bool good(const std::vector<Vec3>& P, const std::array<Index, 8>& h) {
  return positive_hex(P, h) && well_shaped(P, h, 10);
}

std::size_t good_count(const Grid& g) {
  std::size_t n = 0;
  for (const auto& h : g.hexes) n += good(g.points, h);
  return n;
}

TEST(ShapeRepair, RegularGridNeedsNoMove) {
  Grid g = grid(4);
  const auto before = g.points;
  const ShapeRepairStats st = repair_hex_shapes(g.points, g.hexes, g.anchored, 10);
  EXPECT_EQ(st.failing, 0u);
  EXPECT_EQ(st.moves, 0u);
  EXPECT_EQ(g.points.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(norm(g.points[i] - before[i]), 0.0);
}

TEST(ShapeRepair, DisplacedInnerVertexGoesBackToTheGrid) {
  Grid g = grid(3);  // 8 cubes around the one inner point (1,1,1)
  const Index c = g.id(1, 1, 1);
  ASSERT_FALSE(g.anchored[c]);
  g.points[c] = {1.7, 1.6, 1.65};
  ASSERT_LT(good_count(g), 8u);
  const ShapeRepairStats st = repair_hex_shapes(g.points, g.hexes, g.anchored, 10);
  EXPECT_EQ(good_count(g), 8u);
  EXPECT_EQ(st.mended, st.failing);
  EXPECT_GE(st.moves, 1u);
  // The mean of its six neighbours is the grid point itself.
  EXPECT_NEAR(norm(g.points[c] - Vec3{1, 1, 1}), 0.0, 1e-12);
}

TEST(ShapeRepair, RandomDisplacementsNeverTurnAGoodCellBadAndAnchorsStay) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.45, 0.45);
  for (int trial = 0; trial < 5; ++trial) {
    Grid g = grid(6);
    for (std::size_t i = 0; i < g.points.size(); ++i)
      if (!g.anchored[i]) g.points[i] = g.points[i] + Vec3{d(rng), d(rng), d(rng)};
    const auto before = g.points;
    std::vector<char> was_good;
    for (const auto& h : g.hexes) was_good.push_back(good(g.points, h));
    const ShapeRepairStats st = repair_hex_shapes(g.points, g.hexes, g.anchored, 10);
    std::size_t now_good = 0;
    for (std::size_t h = 0; h < g.hexes.size(); ++h) {
      const bool is_good = good(g.points, g.hexes[h]);
      if (was_good[h]) {
        EXPECT_TRUE(is_good) << "trial " << trial << " hex " << h;
      }
      now_good += is_good;
    }
    const std::size_t good_before = std::count(was_good.begin(), was_good.end(), 1);
    EXPECT_EQ(now_good, good_before + st.mended);
    EXPECT_EQ(st.failing, g.hexes.size() - good_before);
    for (std::size_t i = 0; i < g.points.size(); ++i) {
      if (g.anchored[i]) {
        EXPECT_EQ(norm(g.points[i] - before[i]), 0.0);
      }
    }
    if (st.failing > 0) {
      EXPECT_GT(st.mended, 0u) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace hexgap
