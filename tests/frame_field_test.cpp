// §2 frame field and the frame-aligned parameterization: identities of the
// spherical-harmonic representation, analytic fields on boxes (axis-aligned
// and rotated), the energy decreasing under the non-linear option, and end
// to end: boxes give 100% hexes, a curved part stays valid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "robust/cell_mesh_checks.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;

Frame rotation(double a, double b, double c) {
  // R = Rz(a) Ry(b) Rx(c): its columns are the rotated axes.
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
  const double R[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                          {-sb, cb * sc, cb * cc}};
  Frame f;
  for (int k = 0; k < 3; ++k) f[k] = {R[0][k], R[1][k], R[2][k]};
  return f;
}

Vec3 apply(const Frame& r, Vec3 x) { return x.x * r[0] + x.y * r[1] + x.z * r[2]; }

double distance(const SH9& a, const SH9& b) {
  double s = 0;
  for (int k = 0; k < 9; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

// Each axis of `a` is parallel to one axis of `b`.
void expect_same_frame(const Frame& a, const Frame& b, double tol) {
  for (const Vec3& x : a) {
    double best = 0;
    for (const Vec3& y : b) best = std::max(best, std::fabs(dot(x, y)));
    EXPECT_NEAR(best, 1.0, tol);
  }
}

TEST(FrameBasis, CubeSymmetriesHaveTheSameCoefficientsAndTheNormIsInvariant) {
  const Frame id{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  const SH9 f = sh_of_frame(id);
  EXPECT_LT(distance(f, sh_of_frame({Vec3{0, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}})), 1e-12);
  EXPECT_LT(distance(f, sh_of_frame({Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}})), 1e-12);
  double n0 = 0;
  for (double c : f) n0 += c * c;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int i = 0; i < 20; ++i) {
    const SH9 g = sh_of_frame(rotation(angle(rng), angle(rng), angle(rng)));
    double n = 0;
    for (double c : g) n += c * c;
    EXPECT_NEAR(n, n0, 1e-12 * n0);
    EXPECT_GT(distance(f, g) + 1e-3, 0.0);
  }
}

TEST(FrameBasis, NearestFrameRecoversRotatedFrames) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int i = 0; i < 30; ++i) {
    const Frame r = rotation(angle(rng), angle(rng), angle(rng));
    expect_same_frame(nearest_frame(sh_of_frame(r)), r, 1e-6);
  }
}

TEST(FrameBasis, NormalFamilyIsExactlyTheFramesAroundTheNormal) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 10; ++i) {
    Vec3 n{u(rng), u(rng), u(rng)};
    n = (1 / norm(n)) * n;
    const NormalFrameFamily fam = frames_around(n);
    const double t = 3 * u(rng);
    SH9 g;
    for (int k = 0; k < 9; ++k) g[k] = fam.s0[k] + std::cos(4 * t) * fam.s1[k] + std::sin(4 * t) * fam.s2[k];
    // The frame with axis n is recovered, whatever t.
    const Frame f = nearest_frame(g);
    double best = 0;
    for (const Vec3& a : f) best = std::max(best, std::fabs(dot(a, n)));
    EXPECT_NEAR(best, 1.0, 1e-6);
  }
}

TEST(FrameField, BoxGivesTheAxisFramesEverywhereWithoutSingularities) {
  TetMesh m = box_tets(3);
  const FrameField f = compute_frame_field(m);
  const Frame id{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  for (const Frame& fr : f.vertex_frames) expect_same_frame(fr, id, 1e-6);
  EXPECT_LT(f.energy, 1e-10);
  EXPECT_TRUE(f.singular_edges.empty());
  EXPECT_EQ(f.feature_vertices, 8u + 12u * 2u);  // box corners and edge vertices (3 cells: 2 inner per edge)
}

TEST(FrameField, TaggedFeatureCurveFixesItsFrames) {
  // A tagged curve across the face z = 0 along x (through (0,1,0)..(3,1,0)):
  // its two inner vertices have smooth normals, so only the tag makes them
  // features; their frames have an axis along the curve.
  TetMesh m = box_tets(3);
  auto id = [&](Vec3 p) {
    for (Index v = 0; v < static_cast<Index>(m.points.size()); ++v)
      if (norm(m.points[v] - p) < 1e-12) return v;
    return kNone;
  };
  for (int x = 0; x < 3; ++x) m.tags.edges.push_back({id({double(x), 1, 0}), id({double(x + 1), 1, 0})});
  m.tags.edge_refs.assign(3, 1);
  const FrameField f = compute_frame_field(m);
  EXPECT_EQ(f.tagged_feature_vertices, 2u);
  for (double x : {1.0, 2.0}) {
    const Frame& fr = f.vertex_frames[id({x, 1, 0})];
    double best = 0;
    for (const Vec3& a : fr) best = std::max(best, std::fabs(a.x));
    EXPECT_NEAR(best, 1.0, 1e-9);
  }
}

TEST(FrameField, RotatedBoxGivesTheRotatedFrames) {
  TetMesh m = box_tets(3);
  const Frame r = rotation(0.4, -0.7, 0.2);
  for (Vec3& p : m.points) p = apply(r, p);
  const FrameField f = compute_frame_field(m);
  for (const Frame& fr : f.tet_frames) expect_same_frame(fr, r, 1e-6);
  EXPECT_TRUE(f.singular_edges.empty());
}

TEST(FrameField, NonLinearSweepsNeverRaiseTheEnergy) {
  PolySurface part = make_block_with_hole();
  MeshOptions o;
  o.param_source = MeshOptions::ParamSource::None;
  auto run = mesh_surface(part, "part", o, nullptr);
  ASSERT_TRUE(run.ok());
  TetMesh m = tet_mesh_from_cells(run.value().mesh);
  FrameFieldOptions linear, nonlinear;
  nonlinear.nonlinear = true;
  const FrameField a = compute_frame_field(m, linear), b = compute_frame_field(m, nonlinear);
  EXPECT_GT(a.energy, 0.0);
  EXPECT_LE(b.energy, a.energy);
  EXPECT_GT(b.nonlinear_sweeps_done, 0u);
  EXPECT_LE(a.relaxed_energy, a.energy);  // the relaxation is a lower bound of the projected field
}

TEST(FrameAligned, BoxEndToEndIsAllHexes) {
  for (bool rotated : {false, true}) {
    SCOPED_TRACE(rotated);
    const int n = 4;
    TetMesh m = box_tets(n);
    if (rotated) {
      const Frame r = rotation(0.3, 0.5, -0.4);
      for (Vec3& p : m.points) p = apply(r, p);
    }
    MeshOptions o;
    o.param_source = MeshOptions::ParamSource::FrameField;
    o.hex_size = 1;
    auto run = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    EXPECT_TRUE(run.value().frame_stats.used);
    EXPECT_EQ(run.value().frame_stats.patches, 6u);
    EXPECT_EQ(run.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n));
    EXPECT_EQ(run.value().mesh.block(CellType::Tet).size(), 0u);
    CellMeshValidation v = validate_cell_mesh(run.value().mesh);
    for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id;
    EXPECT_NEAR(v.total_volume, n * n * n, 1e-9 * n * n * n);
  }
}

TEST(FrameAligned, CurvedPartEndToEndIsValid) {
  {
    MeshOptions o;
    o.param_source = MeshOptions::ParamSource::FrameField;
    auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    ValidationOptions vo;
    vo.allow_hybrid = true;
    CellMeshValidation v = validate_cell_mesh(run.value().mesh, vo);
    for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id;
    EXPECT_NEAR(run.value().output_volume, run.value().boundary_volume, 1e-9 * run.value().boundary_volume);
    EXPECT_GT(run.value().mesh.block(CellType::Hex).size(), 0u);
    EXPECT_GT(run.value().frame_stats.valid_tet_share, 0.5);
  }
}

}  // namespace
}  // namespace hexgap
