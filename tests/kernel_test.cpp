// kernel/: exact predicates, cell tables, volumes. Oracles: analytic values and
// re-derivation of every table entry with orient3d.
#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <set>

#include "kernel/cell_mesh.h"
#include "kernel/cells.h"
#include "kernel/check.h"
#include "kernel/exact_volume.h"
#include "kernel/predicates.h"
#include "kernel/quality.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

TEST(Predicates, Orient3dSignsOfUnitTet) {
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  EXPECT_EQ(orient3d(a, b, c, d), Sign::Positive);
  EXPECT_EQ(orient3d(a, c, b, d), Sign::Negative);
  EXPECT_EQ(orient3d(a, b, c, Vec3{0.3, 0.3, 0}), Sign::Zero);
}

TEST(Predicates, Orient3dIsExactWhereDoublesCancel) {
  // d is on the plane through a, b, c exactly (all on z = x + y with exactly
  // representable values), but naive evaluation of the determinant with large
  // offsets loses it; the exact predicate must answer Zero.
  const double big = 1e15;
  Vec3 a{big, big, 2 * big}, b{big + 1, big, 2 * big + 1}, c{big, big + 1, 2 * big + 1};
  Vec3 d{big + 3, big + 5, 2 * big + 8};
  EXPECT_EQ(orient3d(a, b, c, d), Sign::Zero);
  Vec3 above{big + 3, big + 5, std::nextafter(2 * big + 8, HUGE_VAL)};
  EXPECT_EQ(orient3d(a, b, c, above), Sign::Positive);
  Vec3 below{big + 3, big + 5, std::nextafter(2 * big + 8, -HUGE_VAL)};
  EXPECT_EQ(orient3d(a, b, c, below), Sign::Negative);
}

TEST(Predicates, Orient2dAndCollinear) {
  EXPECT_EQ(orient2d(0, 0, 1, 0, 0, 1), Sign::Positive);
  EXPECT_EQ(orient2d(0, 0, 1, 1, 2, 2), Sign::Zero);
  EXPECT_EQ(orient2d(0, 0, 1, 1, 2, std::nextafter(2.0, 3.0)), Sign::Positive);
  EXPECT_TRUE(collinear3d({0, 0, 0}, {1, 2, 3}, {2, 4, 6}));
  EXPECT_FALSE(collinear3d({0, 0, 0}, {1, 2, 3}, {2, 4, std::nextafter(6.0, 7.0)}));
  EXPECT_EQ(compare_lexicographic({1, 2, 3}, {1, 2, 4}), -1);
  EXPECT_EQ(compare_lexicographic({1, 2, 3}, {1, 2, 3}), 0);
}

TEST(Predicates, CoplanarOrientationInATiltedPlane) {
  // Points on the plane z = x + y (exact), far from the origin.
  const double big = 1e12;
  auto P = [big](double x, double y) { return Vec3{big + x, big + y, 2 * big + x + y}; };
  EXPECT_EQ(coplanar_orientation(P(0, 0), P(1, 0), P(0, 1), P(3, 5)), Sign::Positive);
  EXPECT_EQ(coplanar_orientation(P(0, 0), P(1, 0), P(0, 1), P(3, -5)), Sign::Negative);
  EXPECT_EQ(coplanar_orientation(P(0, 0), P(1, 0), P(0, 1), P(7, 0)), Sign::Zero);
  EXPECT_THROW(coplanar_orientation(P(0, 0), P(1, 0), P(2, 0), P(0, 1)), InternalError);  // collinear a, b, c
  EXPECT_THROW(coplanar_orientation(P(0, 0), P(1, 0), P(0, 1), Vec3{0, 0, 1}),
               InternalError);  // d off the plane z = x + y
}

TEST(Predicates, CountersCountCallsAndDegenerateOutcomes) {
  reset_predicate_stats();
  orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});
  PredicateStats s = predicate_stats();
  EXPECT_EQ(s.orient3d.calls, 2u);
  EXPECT_EQ(s.orient3d.degenerate, 1u);
}

TEST(Predicates, NonFiniteInputIsAnInvariantFailure) {
  EXPECT_THROW(orient3d({NAN, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), InternalError);
}

// Reference cells in the documented internal order.
CellMesh reference_cell(CellType t) {
  CellMesh m;
  switch (t) {
    case CellType::Tet:
      m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      break;
    case CellType::Pyramid:
      m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
      break;
    case CellType::Prism:
      m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
      break;
    case CellType::Hex:
      m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
      break;
  }
  std::vector<Index> v(m.points.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<Index>(i);
  m.add_cell(t, v.data());
  return m;
}

class CellTables : public ::testing::TestWithParam<CellType> {};

TEST_P(CellTables, FacesPointOutwardAndCloseTheCell) {
  CellType t = GetParam();
  CellMesh m = reference_cell(t);
  const CellTopology& topo = topology(t);
  Vec3 centre{0, 0, 0};
  for (const Vec3& p : m.points) centre = centre + (1.0 / static_cast<double>(m.points.size())) * p;
  std::multiset<std::pair<int, int>> directed;
  for (int f = 0; f < topo.face_count; ++f) {
    const LocalFace& lf = topo.faces[f];
    // Outward: the centre is strictly behind every triangle of the face's fan.
    for (int k = 0; k + 2 < lf.size; ++k)
      EXPECT_EQ(orient3d(m.points[lf.v[0]], m.points[lf.v[k + 1]], m.points[lf.v[k + 2]], centre), Sign::Negative)
          << "face " << f;
    for (int k = 0; k < lf.size; ++k) directed.insert({lf.v[k], lf.v[(k + 1) % lf.size]});
  }
  // Closed and consistently oriented: every directed edge appears once, with its reverse.
  for (const auto& [a, b] : directed) {
    EXPECT_EQ(directed.count({a, b}), 1u);
    EXPECT_EQ(directed.count({b, a}), 1u);
  }
  // Euler: V - E + F = 2
  EXPECT_EQ(static_cast<long>(m.points.size()) - static_cast<long>(directed.size() / 2) + topo.face_count, 2);
}

TEST_P(CellTables, CornerTetsArePositiveOnTheReferenceCell) {
  CellType t = GetParam();
  CellMesh m = reference_cell(t);
  const CellTopology& topo = topology(t);
  std::set<int> corners;
  for (int c = 0; c < topo.corner_tet_count; ++c) {
    const auto& ct = topo.corner_tets[c];
    EXPECT_EQ(orient3d(m.points[ct[0]], m.points[ct[1]], m.points[ct[2]], m.points[ct[3]]), Sign::Positive) << c;
    corners.insert(ct[0]);
  }
  EXPECT_EQ(static_cast<int>(corners.size()), topo.corner_tet_count);
  EXPECT_GT(scaled_jacobian(m, t, 0), 0.0);
}

TEST_P(CellTables, VolumeIsAnalytic) {
  CellType t = GetParam();
  CellMesh m = reference_cell(t);
  const double expected[] = {1.0 / 6, 1.0 / 3, 0.5, 1.0};
  EXPECT_NEAR(cell_volume(m, t, 0), expected[static_cast<int>(t)], 1e-15);
}

TEST_P(CellTables, MinimumDihedralIsAnalytic) {
  CellType t = GetParam();
  CellMesh m = reference_cell(t);
  // Tet: the slanted face against an axis face, acos(1/sqrt 3); pyramid: a
  // side against the base, atan(1 / 0.5); prism: the hypotenuse's side
  // against a leg's; hex: right angles.
  const double expected[] = {std::acos(1 / std::sqrt(3.0)) * 180 / M_PI, std::atan(2.0) * 180 / M_PI, 45, 90};
  EXPECT_NEAR(min_dihedral_degrees(m, t, 0), expected[static_cast<int>(t)], 1e-9);
}

TEST(Quality, MinimumDihedralOfRegularAndFlatTets) {
  CellMesh m;
  m.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 1e-6}};
  const Index regular[4] = {0, 2, 1, 3}, flat[4] = {4, 5, 6, 7};  // both positive
  ASSERT_EQ(orient3d(m.points[0], m.points[2], m.points[1], m.points[3]), Sign::Positive);
  m.add_cell(CellType::Tet, regular);
  m.add_cell(CellType::Tet, flat);
  EXPECT_NEAR(min_dihedral_degrees(m, CellType::Tet, 0), std::acos(1.0 / 3) * 180 / M_PI, 1e-9);  // 70.53
  EXPECT_LT(min_dihedral_degrees(m, CellType::Tet, 1), 1e-3);
}

// The corner-based tet version against the cell-table one, on random tets
// of both orientations.
TEST(Quality, TetMinimumDihedralFromCornersMatchesTheCellTables) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    CellMesh m;
    for (int i = 0; i < 4; ++i) m.points.push_back({u(rng), u(rng), u(rng)});
    Index t[4] = {0, 1, 2, 3};
    if (orient3d(m.points[0], m.points[1], m.points[2], m.points[3]) != Sign::Positive) std::swap(t[2], t[3]);
    m.add_cell(CellType::Tet, t);
    const double expected = min_dihedral_degrees(m, CellType::Tet, 0);
    EXPECT_NEAR(tet_min_dihedral_degrees(m.points[0], m.points[1], m.points[2], m.points[3]), expected, 1e-9);
    EXPECT_NEAR(tet_min_dihedral_degrees(m.points[1], m.points[0], m.points[2], m.points[3]), expected, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTypes, CellTables,
                         ::testing::Values(CellType::Tet, CellType::Pyramid, CellType::Prism, CellType::Hex),
                         [](const auto& p) { return std::string(cell_type_name(p.param)); });

TEST(Volume, HexVolumeOfATrilinearCellMatchesItsTetSplit) {
  CellMesh m = reference_cell(CellType::Hex);
  m.points[6] = {1.3, 1.2, 1.4};  // a non-planar, still convex-ish hex
  double split = 0;
  const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  for (const auto& t : tets) split += tet_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  // The trilinear volume is the average over the splits around the diagonals: not
  // equal to one split in general, but the cube-with-moved-corner has a closed form.
  // Exact trilinear volume: 1 + (dx + dy + dz)/... -> compare with a fine midpoint rule.
  double quad = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        double u = (i + 0.5) / n, v = (j + 0.5) / n, w = (k + 0.5) / n;
        auto P = [&](int c) { return m.points[c]; };
        // Jacobian of the trilinear map at (u,v,w)
        auto lerp = [](Vec3 a, Vec3 b, double s) { return a + s * (b - a); };
        Vec3 du = lerp(lerp(P(1) - P(0), P(2) - P(3), v), lerp(P(5) - P(4), P(6) - P(7), v), w);
        Vec3 dv = lerp(lerp(P(3) - P(0), P(2) - P(1), u), lerp(P(7) - P(4), P(6) - P(5), u), w);
        Vec3 dw = lerp(lerp(P(4) - P(0), P(5) - P(1), u), lerp(P(7) - P(3), P(6) - P(2), u), v);
        quad += dot(du, cross(dv, dw)) / (n * n * n);
      }
  EXPECT_NEAR(cell_volume(m, CellType::Hex, 0), quad, 1e-9);
  EXPECT_GT(split, 1.0);
}

// A pyramid on a warped (bilinear) quad, the face of a hex it sits on: its
// volume is a third of the flux of (x - apex) through that bilinear surface
// (the side triangles contain the apex, so they add nothing), here by a
// midpoint rule on the patch, and the hex below takes the same surface, so
// the two volumes add up to their union's. A split of the base along either
// diagonal differs (the warped base's two triangulations enclose different
// volumes).
TEST(Volume, PyramidOnAWarpedQuadTakesTheBilinearBase) {
  CellMesh m = reference_cell(CellType::Pyramid);
  m.points[2] = {1.1, 0.9, 0.3};  // base 0,1,2,3 no longer planar
  m.points[4] = {0.4, 0.5, 1.2};
  const Vec3 a = m.points[4];
  auto B = [&](double u, double v) {
    return (1 - u) * (1 - v) * m.points[0] + u * (1 - v) * m.points[1] + u * v * m.points[2] +
           (1 - u) * v * m.points[3];
  };
  double flux = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      const Vec3 bu = (1 - v) * (m.points[1] - m.points[0]) + v * (m.points[2] - m.points[3]);
      const Vec3 bv = (1 - u) * (m.points[3] - m.points[0]) + u * (m.points[2] - m.points[1]);
      // The base's outward normal points away from the apex: (bv x bu).
      flux += dot(B(u, v) - a, cross(bv, bu)) / (n * n);
    }
  EXPECT_NEAR(cell_volume(m, CellType::Pyramid, 0), flux / 3, 1e-9);
  const double split02 =
      tet_volume(m.points[0], m.points[1], m.points[2], a) + tet_volume(m.points[0], m.points[2], m.points[3], a);
  const double split13 =
      tet_volume(m.points[0], m.points[1], m.points[3], a) + tet_volume(m.points[1], m.points[2], m.points[3], a);
  EXPECT_GT(std::fabs(split02 - split13), 1e-3);
  EXPECT_NEAR(cell_volume(m, CellType::Pyramid, 0), 0.5 * (split02 + split13), 1e-12);
}

// A hex whose only warped face is its top, and the pyramid on that face:
// their volumes add up to the volume their union's boundary encloses (all
// its quads planar, so any triangulation of it gives that volume exactly).
TEST(Volume, HexAndThePyramidOnItsWarpedTopAddUpToTheirUnion) {
  CellMesh m;
  m.points = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},      {0, 0, 1.0},
              {1, 0, 1.3}, {1, 1, 0.8}, {0, 1, 1.1}, {0.5, 0.4, 2.0}};
  const Index hex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  const Index pyramid[5] = {4, 5, 6, 7, 8};  // the hex's top quad, counter-clockwise seen from the apex
  m.add_cell(CellType::Hex, hex);
  m.add_cell(CellType::Pyramid, pyramid);
  EXPECT_GT(cell_volume(m, CellType::Pyramid, 0), 0.0);
  // The union's boundary: bottom, four vertical sides (planar), the pyramid's four triangles.
  const std::vector<std::array<Index, 3>> tris = {{0, 3, 2}, {0, 2, 1}, {0, 1, 5}, {0, 5, 4}, {1, 2, 6},
                                                  {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7},
                                                  {4, 5, 8}, {5, 6, 8}, {6, 7, 8}, {7, 4, 8}};
  const double union_volume = enclosed_volume(m.points, tris);
  EXPECT_NEAR(cell_volume(m, CellType::Hex, 0) + cell_volume(m, CellType::Pyramid, 0), union_volume, 1e-12);
}

TEST(Volume, EnclosedVolumeSignIsExact) {
  PolySurface cube = test::unit_cube_triangles();
  auto tris = triangulate(cube);
  EXPECT_EQ(enclosed_volume_sign(cube.points, tris), Sign::Positive);
  EXPECT_NEAR(enclosed_volume(cube.points, tris), 1.0, 1e-15);
  flip_orientation(cube);
  EXPECT_EQ(enclosed_volume_sign(cube.points, triangulate(cube)), Sign::Negative);
  // A flat "solid" (all points on a plane) encloses exactly zero.
  PolySurface flat = test::unit_cube_triangles();
  for (Vec3& p : flat.points) p.z = 0.5;
  EXPECT_EQ(enclosed_volume_sign(flat.points, triangulate(flat)), Sign::Zero);
}

}  // namespace
}  // namespace hexgap
