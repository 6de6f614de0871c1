// The removal screen of section 3.4 (a heuristic gate): its distance against
// a brute force over dense samples of the triangle, its input proximity
// against a brute force over every input facet, and its answers on holes
// whose true distance is known analytically.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/boundary/hausdorff_screen.h"

namespace hexgap {
namespace {

// min over a barycentric grid of n x n samples (an upper bound of the distance
// that converges to it).
double sampled_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c, int n) {
  double best = HUGE_VAL;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      best = std::min(best, norm(p - ((1 - u - v) * a + u * b + v * c)));
    }
  return best;
}

TEST(HausdorffScreen, PointTriangleDistanceMatchesDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  auto point = [&] { return Vec3{U(rng), U(rng), U(rng)}; };
  const int n = 200;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a = point(), b = point(), c = point(), p = 2.0 * point();
    const double d = point_triangle_distance(p, a, b, c);
    const double s = sampled_distance(p, a, b, c, n);
    // The samples are at most one grid step from every point of the triangle.
    const double step = std::max({norm(b - a), norm(c - a), norm(c - b)}) / n;
    EXPECT_LE(d, s + 1e-12) << trial;
    EXPECT_GE(d, s - step) << trial;
  }
}

TEST(HausdorffScreen, DistanceToDegenerateTrianglesIsTheSegmentOrPoint) {
  const Vec3 a{0, 0, 0}, b{2, 0, 0};
  EXPECT_DOUBLE_EQ(point_triangle_distance({1, 3, 0}, a, b, b), 3);
  EXPECT_DOUBLE_EQ(point_triangle_distance({1, 0, 4}, a, b, 0.5 * (a + b)), 4);
  EXPECT_DOUBLE_EQ(point_triangle_distance({0, 0, 5}, a, a, a), 5);
  EXPECT_DOUBLE_EQ(point_triangle_distance({-3, 4, 0}, a, b, b), 5);
}

// A bumpy height field z = 0.2 sin(3x) cos(2y) over [0,1]^2, triangulated.
PolySurface height_field(int n) {
  PolySurface s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      s.points.push_back({x, y, 0.2 * std::sin(3 * x) * std::cos(2 * y)});
    }
  auto id = [n](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.facets.push_back(Facet::triangle(id(i, j), id(i + 1, j), id(i + 1, j + 1)));
      s.facets.push_back(Facet::triangle(id(i, j), id(i + 1, j + 1), id(i, j + 1)));
    }
  return s;
}

TEST(HausdorffScreen, InputProximityAgreesWithABruteForce) {
  const PolySurface input = height_field(12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-0.2, 1.2), Z(-0.4, 0.4);
  for (double eps : {0.01, 0.05, 0.3}) {
    const InputProximity near(input, eps);
    int agree = 0, total = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      const Vec3 p{U(rng), U(rng), Z(rng)};
      double d = HUGE_VAL;
      for (const Facet& f : input.facets)
        d = std::min(d, point_triangle_distance(p, input.points[f.v[0]], input.points[f.v[1]], input.points[f.v[2]]));
      ++total;
      agree += near.near(p) == (d <= eps) ? 1 : 0;
    }
    EXPECT_EQ(agree, total) << "eps " << eps;
  }
  EXPECT_FALSE(InputProximity(input, 0.1).near({std::nan(""), 0, 0}));
}

// The star of vertex 0 at height h over a unit hexagon in the plane z = 0;
// the input is that plane's hexagon, so removing vertex 0 (the new triangles
// lie in z = 0) moves the surface by exactly h.
struct Hexagon {
  std::vector<Vec3> points;
  PolySurface input;
  std::vector<std::vector<Index>> facets;  // the star, as store facets
  std::vector<std::array<Index, 3>> fan;   // the hole's new triangles
};

Hexagon hexagon(double h) {
  Hexagon H;
  H.points.push_back({0, 0, h});
  for (int k = 0; k < 6; ++k) H.points.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0});
  H.input.points = H.points;
  H.input.points[0] = {0, 0, 0};
  for (Index k = 0; k < 6; ++k) {
    H.input.facets.push_back(Facet::triangle(0, 1 + k, 1 + (k + 1) % 6));
    H.facets.push_back({0, 1 + k, 1 + (k + 1) % 6});
  }
  for (Index k = 1; k < 5; ++k) H.fan.push_back({1, static_cast<Index>(1 + k), static_cast<Index>(2 + k)});
  return H;
}

TEST(HausdorffScreen, RemovalIsAcceptedExactlyWhenTheVertexStaysWithinEps) {
  for (double h : {0.0, 0.05, 0.2}) {
    Hexagon H = hexagon(h);
    for (double eps : {0.01, 0.1, 0.3}) {
      const InputProximity near(H.input, eps);
      RemovalScreen screen(near, eps, H.facets, H.points);
      const std::vector<Index> star{0, 1, 2, 3, 4, 5};
      // The star's own centroids lie h/3 above the plane; the vertex h.
      EXPECT_EQ(screen.accepts(0, star, H.fan), h <= eps) << "h " << h << " eps " << eps;
    }
  }
}

TEST(HausdorffScreen, OwnedPointsFollowTheirFacetsAcrossRemovals) {
  // After an accepted removal the new triangles own the star's samples: a
  // second removal that would leave one of them beyond eps is refused.
  Hexagon H = hexagon(0.0);
  const double eps = 0.05;
  const InputProximity near(H.input, 1.0);  // the input side never refuses here
  RemovalScreen screen(near, eps, H.facets, H.points);
  const std::vector<Index> star{0, 1, 2, 3, 4, 5};
  ASSERT_TRUE(screen.accepts(0, star, H.fan));
  screen.commit(star, 6, H.fan.size());
  // Replacing the fan (facets 6..9) by a cone over the hexagon whose apex
  // is raised 0.3 leaves the owned samples (in z = 0) about 0.28 from it,
  // beyond eps; with the apex raised 0.01 they stay within eps.
  H.points.push_back({0, 0, 0.3});
  const std::vector<std::array<Index, 3>> lifted{{1, 2, 7}, {2, 3, 7}, {3, 4, 7}, {4, 5, 7}, {5, 6, 7}, {6, 1, 7}};
  EXPECT_FALSE(screen.accepts(4, {6, 7, 8, 9}, lifted));
  H.points.back() = {0, 0, 0.01};
  EXPECT_TRUE(screen.accepts(4, {6, 7, 8, 9}, lifted));
}

TEST(HausdorffScreen, AQuadIsCheckedWithItsOtherDiagonal) {
  // The input is the quad (0,0,0) (1,0,0) (1,1,h) (0,1,0) split along the
  // diagonal through the lifted corner; the other diagonal passes h/2 below
  // its midpoint, so a quad is within eps only when eps covers that sag.
  const double h = 0.2;
  PolySurface input;
  input.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}};
  input.facets = {Facet::triangle(0, 1, 2), Facet::triangle(0, 2, 3)};
  const std::vector<std::vector<Index>> facets{{0, 1, 2}, {0, 2, 3}};
  for (double eps : {0.01, 0.05, 0.3}) {
    const InputProximity near(input, eps);
    const RemovalScreen screen(near, eps, facets, input.points);
    EXPECT_EQ(screen.quad_stays_near({0, 1, 2, 3}, {}, {0, 1}), eps > h / 2) << eps;
  }
  // A flat quad passes at any eps.
  input.points[2].z = 0;
  const InputProximity near(input, 1e-9);
  EXPECT_TRUE(RemovalScreen(near, 1e-9, facets, input.points).quad_stays_near({0, 1, 2, 3}, {}, {0, 1}));
}

}  // namespace
}  // namespace hexgap
