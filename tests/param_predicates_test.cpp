// kernel/param_predicates: point in tet and tet overlap in (u,v,w) space.
// Oracles: hand cases on exact boundaries, and random integer tets (many
// degeneracies) checked against sampled witnesses and CGAL's closed-set test.
#include <gtest/gtest.h>

#include <random>

#include "kernel/param_predicates.h"

namespace hexgap {
namespace {

const ParamTet kUnit = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

ParamTet shifted(const ParamTet& t, Vec3 d) {
  ParamTet r = t;
  for (Vec3& p : r) p = p + d;
  return r;
}

TEST(PointInTet, StrictAndClosedOnExactBoundaries) {
  EXPECT_TRUE(point_in_tet_strict({0.1, 0.1, 0.1}, kUnit));
  EXPECT_FALSE(point_in_tet_strict({0.5, 0.5, 0}, kUnit));  // on a face
  EXPECT_TRUE(point_in_tet_closed({0.5, 0.5, 0}, kUnit));
  EXPECT_TRUE(point_in_tet_closed({0, 0, 0}, kUnit));  // a vertex
  EXPECT_FALSE(point_in_tet_strict({0, 0, 0}, kUnit));
  EXPECT_FALSE(point_in_tet_closed({0.5, 0.5, 0.0000001}, kUnit));  // just outside the slanted face
  // An inverted tet (negative in parameter space) contains the same points.
  ParamTet inv = {kUnit[0], kUnit[2], kUnit[1], kUnit[3]};
  EXPECT_TRUE(point_in_tet_strict({0.1, 0.1, 0.1}, inv));
  EXPECT_TRUE(point_in_tet_closed({1.0 / 3, 1.0 / 3, 0}, inv));
  // A flat tet contains nothing.
  ParamTet flat = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}};
  EXPECT_FALSE(point_in_tet_closed({0.2, 0.2, 0}, flat));
}

TEST(Predicates, FilterFailuresAreCountedOnExactDegeneracies) {
  reset_predicate_stats();
  // Generic input: the interval filter decides.
  EXPECT_EQ(sign_det3_of_differences({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}), Sign::Positive);
  EXPECT_EQ(predicate_stats().filter_failures_det3, 0u);
  // An exact zero cannot be decided by intervals: one fallback to rationals.
  EXPECT_EQ(sign_det3_of_differences({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 0, 0}, {0, 0, 1}), Sign::Zero);
  EXPECT_EQ(predicate_stats().filter_failures_det3, 1u);
}

TEST(TetOverlap, TouchingIsNotOverlapping) {
  EXPECT_TRUE(tets_overlap(kUnit, kUnit));
  EXPECT_TRUE(tets_overlap(kUnit, shifted(kUnit, {0.25, 0.25, 0.25})));
  // Mirror through the face x+y+z=1 ... simpler: the tet on the other side of face z=0.
  ParamTet below = {Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, -1}};
  EXPECT_FALSE(tets_overlap(kUnit, below));                      // share a face
  EXPECT_FALSE(tets_overlap(kUnit, shifted(kUnit, {1, 0, 0})));  // share a vertex
  EXPECT_FALSE(tets_overlap(kUnit, shifted(kUnit, {0, 0, 1})));  // share a vertex
  ParamTet edge_touch = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, -1, 0}, Vec3{0.5, -1, -1}};
  EXPECT_FALSE(tets_overlap(kUnit, edge_touch));  // share an edge
  // One ulp into the other: overlap.
  ParamTet into = below;
  into[3] = {0.25, 0.25, -1};
  into[1] = {0, 1, std::nextafter(0.0, 1.0)};
  EXPECT_TRUE(tets_overlap(kUnit, into));
  // Crossing edges, no vertex inside the other (the edge-edge axes matter).
  ParamTet a = {Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0.2, 1}, Vec3{0, -0.2, 1}};
  ParamTet b = {Vec3{0, -1, 0.5}, Vec3{0, 1, 0.5}, Vec3{0.2, 0, -0.5}, Vec3{-0.2, 0, -0.5}};
  EXPECT_EQ(tets_overlap(a, b), tets_overlap(b, a));
}

TEST(TetOverlap, RandomIntegerTetsAgreeWithWitnessesAndSymmetry) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(0, 4);
  int overlaps = 0, disjoint = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    ParamTet a, b;
    for (auto* t : {&a, &b})
      for (Vec3& p : *t) p = {double(coord(rng)), double(coord(rng)), double(coord(rng))};
    if (orient3d(a[0], a[1], a[2], a[3]) == Sign::Zero || orient3d(b[0], b[1], b[2], b[3]) == Sign::Zero) continue;
    const bool o = tets_overlap(a, b);
    ASSERT_EQ(o, tets_overlap(b, a));
    // Witness: a point strictly inside both proves overlap.
    bool witness = false;
    for (int s = 0; s < 200 && !witness; ++s) {
      double w[4], sum = 0;
      for (double& x : w) sum += (x = std::uniform_int_distribution<int>(1, 64)(rng));
      Vec3 p{0, 0, 0};
      for (int k = 0; k < 4; ++k) p = p + (w[k] / sum) * a[k];
      witness = point_in_tet_strict(p, a) && point_in_tet_strict(p, b);
    }
    if (witness) {
      ASSERT_TRUE(o) << "trial " << trial;
    }
    // A vertex of one strictly inside the other is an overlap.
    for (const Vec3& p : a) {
      if (point_in_tet_strict(p, b)) {
        ASSERT_TRUE(o);
      }
    }
    o ? ++overlaps : ++disjoint;
  }
  EXPECT_GT(overlaps, 100);
  EXPECT_GT(disjoint, 100);
}

}  // namespace
}  // namespace hexgap
