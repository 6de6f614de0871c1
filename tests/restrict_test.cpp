// §3.1 restrict to the boundary: analytic parameterizations of a box.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/boundary/restrict.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;

// u, v, w = f(x, 0), f(x, 1), f(x, 2).
Parameterization affine(const TetMesh& m, double (*f)(Vec3, int)) {
  return test::parameterization_of(m, [f](Vec3 x) { return UVW{f(x, 0), f(x, 1), f(x, 2)}; });
}

TEST(Restrict, IdentityOnABoxMakesEveryBoundaryTriangleValid) {
  TetMesh m = box_tets(3);
  auto r = restrict_to_boundary(m, affine(m, [](Vec3 x, int a) { return x[a]; }));
  ASSERT_EQ(r.size(), 6u * 9 * 2);
  for (const auto& b : r) {
    ASSERT_TRUE(b.valid);
    // The constant axis is the face's normal axis, at level 0 or 3.
    const Vec3& p = m.points[b.triangle[0]];
    EXPECT_EQ(p[b.axis], b.level);
    EXPECT_TRUE(b.level == 0 || b.level == 3);
    // The 2D parameterization is the two other coordinates.
    int k = 0;
    for (int a = 0; a < 3; ++a) {
      if (a != b.axis) {
        EXPECT_EQ(b.uv[0][k++], p[a]);
      }
    }
  }
}

TEST(Restrict, TrianglesSpanningTooManyCellsAreInvalid) {
  // Box triangles have legs of 1: with u = k x (and v, w alike) they span k
  // cells, valid up to kMaxCellsAcross and invalid beyond it.
  const TetMesh m = box_tets(2);
  for (double k : {kMaxCellsAcross, 2 * kMaxCellsAcross}) {
    SCOPED_TRACE(k);
    const auto b = restrict_to_boundary(m, test::parameterization_of(m, [k](Vec3 x) {
                                          return UVW{k * x.x, k * x.y, k * x.z};
                                        }));
    std::size_t valid = 0;
    for (const auto& t : b) valid += t.valid ? 1 : 0;
    EXPECT_EQ(valid, k <= kMaxCellsAcross ? b.size() : 0u);
  }
}

TEST(Restrict, NonIntegerOrNonConstantLevelsAreInvalid) {
  TetMesh m = box_tets(2);
  auto half = restrict_to_boundary(m, affine(m, [](Vec3 x, int a) { return x[a] + 0.5; }));
  for (const auto& b : half) EXPECT_FALSE(b.valid);
  auto rotated = restrict_to_boundary(m, affine(m, [](Vec3 x, int a) {
                                        return a == 0 ? 0.8 * x.x - 0.6 * x.y : (a == 1 ? 0.6 * x.x + 0.8 * x.y : x.z);
                                      }));
  std::size_t valid = 0;
  for (const auto& b : rotated) valid += b.valid;
  EXPECT_EQ(valid, 2u * 4 * 2);  // only the z = 0 and z = 2 faces keep a constant integer w
}

TEST(Restrict, SnappingWithinTheTolerance) {
  TetMesh m = box_tets(1);
  auto close = restrict_to_boundary(m, affine(m, [](Vec3 x, int a) { return x[a] + 1e-12; }));
  for (const auto& b : close) EXPECT_TRUE(b.valid);
  auto far = restrict_to_boundary(m, affine(m, [](Vec3 x, int a) { return x[a] + 1e-8; }));
  for (const auto& b : far) EXPECT_FALSE(b.valid);
}

TEST(Restrict, FlagsAndNonFiniteValuesMakeTrianglesInvalid) {
  TetMesh m = box_tets(1);
  Parameterization p = affine(m, [](Vec3 x, int a) { return x[a]; });
  for (auto& f : p.facet_valid) f = {0, 0, 0, 0};
  for (const auto& b : restrict_to_boundary(m, p)) EXPECT_FALSE(b.valid);
  p = affine(m, [](Vec3 x, int a) { return a == 1 ? std::nan("") : x[a]; });
  for (const auto& b : restrict_to_boundary(m, p)) EXPECT_FALSE(b.valid);
}

}  // namespace
}  // namespace hexgap
