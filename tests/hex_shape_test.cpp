// algorithms/hexes/hex_shape: the filters every kept hex passes, on
// parallelepipeds whose measures have closed forms. Unit edges with pairwise
// cosine c: the scaled Jacobian of every corner is sqrt((1+2c)(1-c)^2) and
// the metric condition number (1+2c)/(1-c), so c = 0.7 (0.465, 8) is the case
// the condition number alone lets through and the scaled-Jacobian bound
// stops.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <random>

#include "algorithms/hexes/hex_shape.h"
#include "kernel/cell_mesh.h"
#include "kernel/quality.h"

namespace hexgap {
namespace {

// The parallelepiped on unit edges a, b, c with pairwise cosine `cosine`, in
// kernel/cells.h's hex order.
std::vector<Vec3> rhombohedron(double cosine) {
  const Vec3 a{1, 0, 0}, b{cosine, std::sqrt(1 - cosine * cosine), 0};
  const double cy = (cosine - cosine * cosine) / b.y;
  const Vec3 c{cosine, cy, std::sqrt(1 - cosine * cosine - cy * cy)};
  return {Vec3{0, 0, 0}, a, a + b, b, c, a + c, a + b + c, b + c};
}

const std::array<Index, 8> kHex{0, 1, 2, 3, 4, 5, 6, 7};

TEST(HexShape, ParallelepipedMeasuresHaveTheirClosedForms) {
  for (double c : {0.0, 0.3, 0.5, 0.7}) {
    SCOPED_TRACE(c);
    const std::vector<Vec3> p = rhombohedron(c);
    EXPECT_TRUE(positive_hex(p, kHex));
    EXPECT_NEAR(min_corner_scaled_jacobian(p, kHex), std::sqrt((1 + 2 * c) * (1 - c) * (1 - c)), 1e-12);
    EXPECT_NEAR(worst_shape(p, kHex), (1 + 2 * c) / (1 - c), 1e-7);  // two eigenvalues meet (metric_condition)
    // The validator's measure is the same one.
    CellMesh m;
    m.points = p;
    m.add_cell(CellType::Hex, kHex.data());
    EXPECT_NEAR(scaled_jacobian(m, CellType::Hex, 0), min_corner_scaled_jacobian(p, kHex), 1e-12);
  }
}

TEST(HexShape, ScaledJacobianBoundStopsWhatTheConditionNumberLetsThrough) {
  const double max_condition = 10;  // HexExtractionOptions' default
  const std::vector<Vec3> skewed = rhombohedron(0.7), fine = rhombohedron(0.5);
  EXPECT_LE(worst_shape(skewed, kHex), max_condition);
  EXPECT_LT(min_corner_scaled_jacobian(skewed, kHex), kMinHexScaledJacobian);
  EXPECT_FALSE(well_shaped(skewed, kHex, max_condition));
  EXPECT_TRUE(well_shaped(fine, kHex, max_condition));
  // NaN corners are never well shaped.
  std::vector<Vec3> broken = fine;
  broken[6].x = std::nan("");
  EXPECT_FALSE(well_shaped(broken, kHex, max_condition));
}

// The closed-form eigenvalues metric_condition uses, against the squared
// ratio of J's singular values by Jacobi SVD, on random corners whose
// condition spans the filter's range and far beyond it.
TEST(HexShape, MetricConditionMatchesTheSingularValues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), exponent(-4, 0);
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE(k);
    Eigen::Matrix3d J;
    for (int i = 0; i < 9; ++i) J(i) = u(rng);
    // Squash J along a random direction so the condition reaches 1e8.
    Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (d.norm() < 1e-3) continue;
    d.normalize();
    J = (Eigen::Matrix3d::Identity() - (1 - std::pow(10.0, exponent(rng))) * d * d.transpose()) * J;
    const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(J).singularValues();
    if (!(sigma(2) > 1e-12 * sigma(0))) continue;
    const double expected = (sigma(0) / sigma(2)) * (sigma(0) / sigma(2));
    const double got = metric_condition(Vec3{J(0, 0), J(1, 0), J(2, 0)}, Vec3{J(0, 1), J(1, 1), J(2, 1)},
                                        Vec3{J(0, 2), J(1, 2), J(2, 2)});
    // The closed form's relative error: about 1e-8 where two eigenvalues
    // meet, growing with the condition (the smallest eigenvalue of J^T J
    // carries an absolute error of a few 1e-14 of the largest).
    EXPECT_NEAR(got / expected, 1, 1e-7 + 1e-13 * expected) << "condition " << expected;
  }
  // Singular corners: a repeated edge (determinant exactly zero), and an
  // edge in the others' plane to rounding.
  EXPECT_EQ(metric_condition(Vec3{1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}), HUGE_VAL);
  const Vec3 a{1, 0.2, 0.3}, b{0.1, 0.7, 0.4};
  EXPECT_GT(metric_condition(a, b, 0.3 * a + 0.6 * b), 1e12);
}

}  // namespace
}  // namespace hexgap
