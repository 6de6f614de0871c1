// algorithms/hexes/void_conflicts: hexes that pinch the void are dropped one
// at a time, not all around the pinch. Oracles: the configurations' closed
// forms (which hexes touch how), and the void's boundary checked to be a
// solid's boundary afterwards by surface_topology.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "algorithms/hexes/void_conflicts.h"
#include "algorithms/void/void_surface.h"
#include "robust/surface_topology.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

// Unit cubes on the grid points of [0, 6]^3, inside the box [0, 6]^3; the
// tests use cubes in [1, 5]^3 (a cell of room: no boundary contact).
struct Cubes {
  PolySurface box;
  std::vector<Vec3> points;
  std::vector<std::array<Index, 8>> hexes;

  Cubes() : box(test::unit_cube_triangles()) {
    for (Vec3& p : box.points) p = 6.0 * p;
    for (int k = 0; k <= 6; ++k)
      for (int j = 0; j <= 6; ++j)
        for (int i = 0; i <= 6; ++i) points.push_back({double(i), double(j), double(k)});
  }
  static Index id(int i, int j, int k) { return static_cast<Index>(i + 7 * (j + 7 * k)); }
  // The cube with its lowest corner at (i, j, k), in hex_grid's corner order.
  std::array<Index, 8> cube(int i, int j, int k) const {
    return {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
  }
  ConflictStats drop(std::vector<std::array<Index, 8>>& kept) const {
    return drop_conflicting_hexes(box, points, std::vector<Index>(points.size(), kNone),
                                  std::vector<char>(points.size(), 0), kept);
  }
  bool void_is_solid(const std::vector<std::array<Index, 8>>& kept) const {
    const VoidSurface vs = combine_boundary_and_hexes(box, points, std::vector<Index>(points.size(), kNone), kept);
    return analyse_surface_topology(vs.surface).is_solid_boundary();
  }
};

TEST(VoidConflicts, ACleanBlockLosesNothing) {
  const Cubes c;
  std::vector<std::array<Index, 8>> kept;
  for (int k = 1; k < 3; ++k)
    for (int j = 1; j < 3; ++j)
      for (int i = 1; i < 3; ++i) kept.push_back(c.cube(i, j, k));
  const ConflictStats st = c.drop(kept);
  EXPECT_EQ(st.dropped, 0u);
  EXPECT_EQ(st.rounds, 1u);
  EXPECT_EQ(kept.size(), 8u);
}

// Two cubes meeting along an edge only (a non-manifold edge of the void's
// boundary), or at a corner only: one of the two goes, the other stays.
TEST(VoidConflicts, TwoCubesMeetingAlongAnEdgeOrAtACornerLoseOne) {
  const Cubes c;
  for (const std::array<int, 3>& other : {std::array<int, 3>{2, 2, 1}, std::array<int, 3>{2, 2, 2}}) {
    std::vector<std::array<Index, 8>> kept = {c.cube(1, 1, 1), c.cube(other[0], other[1], other[2])};
    EXPECT_FALSE(c.void_is_solid(kept));
    const ConflictStats st = c.drop(kept);
    EXPECT_EQ(st.dropped, 1u);
    EXPECT_EQ(kept.size(), 1u);
    EXPECT_LE(st.rounds, st.round_bound);
    EXPECT_TRUE(c.void_is_solid(kept));
  }
}

// A pair of face neighbours A-B and a cube C meeting B along an edge only:
// C, with no face against another hex, is the one dropped.
TEST(VoidConflicts, TheCubeWithFewerFaceNeighboursIsBlamed) {
  const Cubes c;
  std::vector<std::array<Index, 8>> kept = {c.cube(1, 1, 1), c.cube(2, 1, 1), c.cube(3, 2, 1)};
  const ConflictStats st = c.drop(kept);
  EXPECT_EQ(st.dropped, 1u);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0], c.cube(1, 1, 1));
  EXPECT_EQ(kept[1], c.cube(2, 1, 1));
  EXPECT_TRUE(c.void_is_solid(kept));
}

// A 3 x 3 checkerboard of cubes in one layer: every cube meets its diagonal
// neighbours along edges only. The rounds end within their bound with a void
// that is a solid's boundary, and some cubes stay.
TEST(VoidConflicts, ACheckerboardEndsWithinTheBoundAndKeepsSome) {
  const Cubes c;
  std::vector<std::array<Index, 8>> kept;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      if ((i + j) % 2 == 0) kept.push_back(c.cube(i + 1, j + 1, 1));
  ASSERT_EQ(kept.size(), 5u);
  const ConflictStats st = c.drop(kept);
  EXPECT_LE(st.rounds, st.round_bound);
  EXPECT_TRUE(c.void_is_solid(kept));
  EXPECT_GE(kept.size(), 1u);
  EXPECT_EQ(st.dropped + kept.size(), 5u);
}

}  // namespace
}  // namespace hexgap
