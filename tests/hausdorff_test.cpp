// robust/hausdorff and kernel/distance: certified bounds against analytic
// Hausdorff distances (a certificate must never be given below the true
// distance, and must be given comfortably above it).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "kernel/face_key.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_3.h>
#include <random>

#include "algorithms/models/builtin_part.h"
#include "kernel/distance.h"
#include "robust/hausdorff.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

// distance_at_most's own shortcuts (a certified near point, a certified
// lower bound by box and plane) against CGAL's squared distance in exact
// rationals, on random triangles (slivers and degenerate ones included) and
// points on them, on their edges, near and far, with eps at the exact
// distance, just below and just above it.
TEST(Distance, ShortcutsAgreeWithExactRationals) {
  using Q = CGAL::Simple_cartesian<CGAL::Gmpq>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), t(0, 1);
  auto exact_at_most = [](Vec3 p, Vec3 a, Vec3 b, Vec3 c, double eps) {
    const Q::Point_3 P(p.x, p.y, p.z), A(a.x, a.y, a.z), B(b.x, b.y, b.z), C(c.x, c.y, c.z);
    CGAL::Gmpq d2;
    if (CGAL::collinear(A, B, C)) {
      d2 = CGAL::squared_distance(P, A);
      for (const auto& s : {Q::Segment_3(A, B), Q::Segment_3(B, C), Q::Segment_3(C, A)})
        if (!s.is_degenerate()) d2 = std::min(d2, CGAL::squared_distance(P, s));
    } else {
      d2 = CGAL::squared_distance(P, Q::Triangle_3(A, B, C));
    }
    return d2 <= CGAL::Gmpq(square_rounded_down(eps));
  };
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    if (trial % 5 == 1) c = a + 0.37 * (b - a);              // degenerate (collinear up to rounding)
    if (trial % 5 == 2) c = b + Vec3{1e-12, -1e-12, 3e-13};  // sliver
    const double s = t(rng), r = t(rng) * (1 - s);
    Vec3 p = a + s * (b - a) + r * (c - a);        // on the triangle (up to rounding)
    if (trial % 4 == 1) p = a + t(rng) * (b - a);  // on an edge
    if (trial % 4 == 2) p = p + 1e-9 * Vec3{u(rng), u(rng), u(rng)};
    if (trial % 4 == 3) p = Vec3{2 * u(rng), 2 * u(rng), 2 * u(rng)};
    // The exact distance rounded, and its neighbours, as thresholds.
    const Q::Point_3 P(p.x, p.y, p.z);
    const double d = std::sqrt(
        CGAL::to_double(CGAL::squared_distance(P, Q::Triangle_3({a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}))));
    for (double eps : {0.0, d, std::nextafter(d, 0.0), std::nextafter(d, 10.0), 1e-12, 0.5}) {
      if (!(eps >= 0) || !std::isfinite(eps)) continue;
      EXPECT_EQ(distance_at_most(p, a, b, c, eps), exact_at_most(p, a, b, c, eps))
          << "trial " << trial << " eps " << eps;
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
}

TEST(Distance, CertifiedComparisonIsExactAtTheThreshold) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_TRUE(distance_at_most({0.2, 0.2, 0.5}, a, b, c, 0.5));
  EXPECT_FALSE(distance_at_most({0.2, 0.2, 0.5}, a, b, c, std::nextafter(0.5, 0.0)));
  EXPECT_TRUE(distance_at_most({0.2, 0.2, 0}, a, b, c, 0.0));
  EXPECT_FALSE(distance_at_most({0.2, 0.2, 1e-300}, a, b, c, 0.0));
  // Nearest point on an edge / a corner.
  EXPECT_TRUE(distance_at_most({2, 0, 0}, a, b, c, 1.0));
  EXPECT_FALSE(distance_at_most({2, 0, 0}, a, b, c, std::nextafter(1.0, 0.0)));
  EXPECT_TRUE(distance_at_most({0.5, -3, 4}, a, b, c, 5.0));
  // 0.1 is not representable: 0.1^2 rounds; the certified square never rounds up.
  EXPECT_LE(square_rounded_down(0.1), 0.1 * 0.1);
  EXPECT_EQ(std::fma(0.1, 0.1, -square_rounded_down(0.1)) >= 0, true);
  // Degenerate triangle: treated as its segment.
  EXPECT_TRUE(distance_at_most({0.5, 1, 0}, a, b, Vec3{2, 0, 0}, 1.0));
}

PolySurface translated(PolySurface s, Vec3 t) {
  for (Vec3& p : s.points) p = p + t;
  return s;
}

TEST(Hausdorff, IdenticalSurfacesAreCertifiedAtZero) {
  PolySurface s = make_block_with_hole();
  HausdorffCertificate c = certify_hausdorff(s, s, 0.0);
  EXPECT_TRUE(c.certified);
}

TEST(Hausdorff, TranslatedCubeIsCertifiedExactlyAboveItsDistance) {
  // The Hausdorff distance between [0,1]^3 and [0.125,1.125]x[0,1]^2 is 0.125.
  PolySurface a = test::unit_cube_triangles();
  PolySurface b = translated(a, {0.125, 0, 0});
  EXPECT_TRUE(certify_hausdorff(a, b, 0.126).certified);
  HausdorffCertificate below = certify_hausdorff(a, b, 0.124);
  EXPECT_FALSE(below.certified);
  EXPECT_TRUE(below.violation_proven);  // corner (0,0,0) is 0.125 from the shifted cube
  EXPECT_FALSE(certify_hausdorff(a, b, 0.126).violation_proven);
  // The blamed facets are the two faces x = 0 and x = 1 of each (their triangles).
  EXPECT_FALSE(below.far_facets_a.empty());
  EXPECT_FALSE(below.far_facets_b.empty());
  // Quads: the same answers.
  PolySurface qa = test::unit_cube_quads(), qb = translated(qa, {0.125, 0, 0});
  EXPECT_TRUE(certify_hausdorff(qa, qb, 0.126).certified);
  EXPECT_FALSE(certify_hausdorff(qa, qb, 0.124).certified);
}

TEST(Hausdorff, RefinementOfAPlanarFaceIsWithinZero) {
  // The top face of the cube refined into a fan around its centre (exactly
  // on the plane z = 1): every new triangle lies on an old one.
  PolySurface a = test::unit_cube_triangles();
  PolySurface b = a;
  Index centre = static_cast<Index>(b.points.size());
  b.points.push_back({0.5, 0.5, 1});
  // top quad (4,5,6,7) was triangles 2 and 3
  b.facets[2] = Facet::triangle(4, 5, centre);
  b.facets[3] = Facet::triangle(5, 6, centre);
  b.facets.push_back(Facet::triangle(6, 7, centre));
  b.facets.push_back(Facet::triangle(7, 4, centre));
  HausdorffCertificate c = certify_hausdorff(a, b, 0.0);
  EXPECT_TRUE(c.far_facets_b.empty());  // every refined triangle lies on one old triangle
  // An old triangle is covered by no single new one, but by the flat convex
  // fan around the new centre vertex: proven at eps = 0 exactly.
  EXPECT_TRUE(c.far_facets_a.empty());
  EXPECT_TRUE(c.certified);
  // Lift the centre by one ulp: the fan is no longer flat, and no proof at 0 exists.
  b.points[centre].z = std::nextafter(1.0, 2.0);
  EXPECT_FALSE(certify_hausdorff(a, b, 0.0).certified);
}

TEST(Hausdorff, HexGridBoundaryAgainstTheCubeAtZero) {
  // 3x3 quads per face against 2 triangles per face: seams everywhere.
  CellMesh grid = test::hex_grid(3);
  PolySurface quads;
  quads.points = grid.points;
  const auto& topo = topology(CellType::Hex);
  std::map<FaceKey, std::pair<int, Facet>> faces;
  for (std::size_t c = 0; c < grid.block(CellType::Hex).size(); ++c)
    for (int f = 0; f < 6; ++f) {
      const Index* v = grid.cell(CellType::Hex, c);
      Facet F = Facet::quad(v[topo.faces[f].v[0]], v[topo.faces[f].v[1]], v[topo.faces[f].v[2]], v[topo.faces[f].v[3]]);
      auto& e = faces[make_key(F.v, 4)];
      e.first++;
      e.second = F;
    }
  for (const auto& [k, e] : faces)
    if (e.first == 1) quads.facets.push_back(e.second);
  ASSERT_EQ(quads.facets.size(), 54u);
  EXPECT_TRUE(certify_hausdorff(quads, test::unit_cube_triangles(), 0.0).certified);
  // Push one boundary vertex out by 1e-6: a proven violation at 1e-7, a proof at 2e-6.
  PolySurface bumped = quads;
  bumped.points[1] = bumped.points[1] + Vec3{0, -1e-6, 0};  // (1/3, 0, 0) leaves the face y = 0
  HausdorffCertificate low = certify_hausdorff(bumped, test::unit_cube_triangles(), 1e-7);
  EXPECT_FALSE(low.certified);
  EXPECT_TRUE(low.violation_proven);
  // Away from flat regions a proof needs children of diameter ~ eps - 1e-6
  // (depth 10: ~1.4e-3 here), so 5e-3 is proven.
  EXPECT_TRUE(certify_hausdorff(bumped, test::unit_cube_triangles(), 5e-3).certified);
}

TEST(Hausdorff, CurvedSurfaceAgainstAnalyticDistance) {
  // Builtin part with 24 vs 12 hole segments: the walls differ by at most the
  // 12-gon's sagitta r (1 - cos(pi/12)); the rest coincides.
  BlockWithHole fine, coarse;
  fine.segments = 24;
  coarse.segments = 12;
  PolySurface a = make_block_with_hole(fine), b = make_block_with_hole(coarse);
  const double r = fine.hole_radius;
  const double sagitta = r * (1 - std::cos(M_PI / 12));  // deviation of the 12-gon from the circle
  EXPECT_TRUE(certify_hausdorff(a, b, 1.05 * sagitta).certified);
  // A 24-gon vertex midway between two 12-gon vertices lies on the circle,
  // exactly one sagitta away from the coarse wall.
  EXPECT_FALSE(certify_hausdorff(a, b, 0.95 * sagitta).certified);
}

}  // namespace
}  // namespace hexgap
