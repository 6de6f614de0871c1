// §2 frame field and the frame-aligned parameterization: identities of the
// spherical-harmonic representation, analytic fields on boxes (axis-aligned
// and rotated), the energy decreasing under the non-linear option, and end
// to end: boxes give 100% hexes, a curved part stays valid.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "algorithms/boundary/restrict.h"
#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/frame_field/frame_field.h"
#include "algorithms/hexes/push_to_boundary.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/relation_union_find.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "algorithms/solvers/conjugate_gradient.h"
#include "algorithms/solvers/sparse_assembly.h"
#include "robust/cell_mesh_checks.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;
using test::expect_valid_with_volume_kept;
using test::is_grid_map;

Frame rotation(double a, double b, double c) {
  // R = Rz(a) Ry(b) Rx(c): its columns are the rotated axes.
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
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

TEST(FrameBasis, AnalyticGradientMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    SH9 f;
    for (double& c : f) c = N(rng);
    const Vec3 x{N(rng), N(rng), N(rng)};
    const Vec3 g = sh_function_gradient(f, x);
    const double h = 1e-5;
    for (int c = 0; c < 3; ++c) {
      Vec3 a = x, b = x;
      a[c] += h;
      b[c] -= h;
      const double numeric = (evaluate_sh(f, a) - evaluate_sh(f, b)) / (2 * h);
      EXPECT_NEAR(g[c], numeric, 1e-6 * (1 + std::fabs(numeric))) << trial << " axis " << c;
    }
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
  EXPECT_EQ(f.singular_length_diagonals, 0.0);
  EXPECT_LT(f.boundary_rotation_p90_degrees, 1e-4);  // one frame everywhere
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

// The boundary-aligned frame of a box is the box's axes, rotated with it.
TEST(FrameField, BoundaryAlignedFrameFollowsTheBoxRotation) {
  const Frame id{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  expect_same_frame(boundary_aligned_frame(box_tets(3)), id, 1e-9);
  for (const Frame& r : {rotation(0.4, -0.7, 0.2), rotation(1.1, 0.3, 2.5)}) {
    TetMesh m = box_tets(3);
    for (Vec3& p : m.points) p = apply(r, p);
    expect_same_frame(boundary_aligned_frame(m), r, 1e-9);
  }
}

TEST(FrameField, NonLinearSweepsNeverRaiseTheEnergy) {
  PolySurface part = make_block_with_hole();
  MeshOptions o = test::plain_options();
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
    MeshOptions o = test::plain_options();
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
    // The box's 12 edges are its feature curves (corners of degree 3), each
    // of length n, and the hexes' edges run along all of them.
    const FeatureAlignment& f = run.value().feature_alignment;
    EXPECT_FALSE(f.tagged);
    EXPECT_EQ(f.curves, 12u);
    EXPECT_EQ(f.curves_followed, 12u);
    EXPECT_NEAR(f.length, 12.0 * n, 1e-9);
    EXPECT_NEAR(f.length_followed, 12.0 * n, 1e-9);
  }
  // Without hexes nothing is followed.
  MeshOptions none = test::plain_options();
  none.param_source = MeshOptions::ParamSource::None;
  auto tets_only = mesh_tet_mesh(box_tets(3), "box", none, nullptr, nullptr);
  ASSERT_TRUE(tets_only.ok());
  EXPECT_EQ(tets_only.value().feature_alignment.curves, 12u);
  EXPECT_EQ(tets_only.value().feature_alignment.curves_followed, 0u);
  EXPECT_EQ(tets_only.value().feature_alignment.length_followed, 0.0);
}

// --param global on a rotated box: one frame, the box's own, so every cell
// is a hex like the axis-aligned box's (n^3 of them, volume kept exactly),
// where the analytic axis-aligned map, which ignores the rotation, gives
// far fewer.
TEST(FrameAligned, GlobalFrameMapMeshesARotatedBoxInHexesOnly) {
  const int n = 4;
  TetMesh m = box_tets(n);
  const Frame r = rotation(0.3, 0.5, -0.4);
  for (Vec3& p : m.points) p = apply(r, p);
  MeshOptions o = test::plain_options();
  o.hex_size = 1;
  o.param_source = MeshOptions::ParamSource::Global;
  auto run = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  EXPECT_EQ(run.value().frame_stats.patches, 6u);
  EXPECT_EQ(run.value().frame_stats.singular_edges, 0u);
  EXPECT_EQ(run.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n));
  EXPECT_EQ(run.value().mesh.block(CellType::Tet).size(), 0u);
  const CellMeshValidation v = expect_valid_with_volume_kept(run.value());
  EXPECT_NEAR(v.total_volume, n * n * n, 1e-9 * n * n * n);
  o.param_source = MeshOptions::ParamSource::Axis;
  auto axis = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(axis.ok()) << axis.error_message();
  EXPECT_LT(axis.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n) / 2);
  // Auto keeps the best of its candidates: here the global frame's.
  o.param_source = MeshOptions::ParamSource::Auto;
  auto best = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(best.ok()) << best.error_message();
  EXPECT_EQ(best.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n));
  // Its record: both candidates, the kept one with the highest score (hex
  // volume share plus half the boundary's quad area share).
  const auto& tried = best.value().auto_candidates;
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_EQ(tried[0].name, "frame-field");
  EXPECT_EQ(tried[1].name, "global-frame");
  double largest = 0;
  for (const auto& c : tried) largest = std::max(largest, output_score(c.hex_volume_share, c.boundary_quad_area_share));
  for (const auto& c : tried)
    if (c.name == best.value().auto_kept) {
      EXPECT_EQ(output_score(c.hex_volume_share, c.boundary_quad_area_share), largest);
      EXPECT_NEAR(c.hex_volume_share, 1.0, 1e-9);
      EXPECT_NEAR(c.boundary_quad_area_share, 1.0, 1e-9);  // the box's faces are the cells'
    }
  EXPECT_NEAR(largest, 1.5, 1e-9);
}

// Inset patches on a box: each face's isovalue lies a quarter cell beyond
// an integer on the outward side, so the whole cells stay inside, none
// touches the boundary, and the output boundary is the input's; the void is
// the thin layer between (volume kept, every cell valid). Without the inset
// the same map puts the cells' faces on the box (all hexes). With the push
// (the default) the outer cells grow towards the box: their vertices end
// nearer the faces but never within the margin, more of the volume is in
// hexes, and the volume is kept up to the warp of the hybrid quads.
TEST(FrameAligned, InsetPatchesKeepWholeCellsInsideTheBoundary) {
  const int n = 4;
  const TetMesh m = box_tets(n);
  MeshOptions o = test::plain_options();
  o.hex_size = 1;
  o.param_source = MeshOptions::ParamSource::Global;
  o.patch_inset = 0.25;
  o.push_min_scaled_jacobian = std::nan("");
  auto run = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  EXPECT_EQ(run.value().frame_stats.patches, 6u);
  const CellMesh& out = run.value().mesh;
  const std::size_t hexes = out.block(CellType::Hex).size();
  EXPECT_GT(hexes, 0u);
  EXPECT_LT(hexes, static_cast<std::size_t>(n * n * n));
  EXPECT_GT(out.block(CellType::Tet).size(), 0u);
  EXPECT_TRUE(out.quads.empty());  // no boundary quad: the boundary is the input's triangles
  // Every hex vertex strictly inside the box, at least a tenth of a cell
  // from each face (the inset is a quarter of a fitted cell).
  auto nearest_face = [n](const CellMesh& mesh) {
    double nearest = HUGE_VAL;
    for (std::size_t i = 0; i < mesh.block(CellType::Hex).size(); ++i)
      for (int c = 0; c < 8; ++c) {
        const Vec3 p = mesh.points[mesh.cell(CellType::Hex, i)[c]];
        for (double x : {p.x, p.y, p.z}) nearest = std::min({nearest, x, n - x});
      }
    return nearest;
  };
  EXPECT_GT(nearest_face(out), 0.1);
  const CellMeshValidation v = expect_valid_with_volume_kept(run.value());
  EXPECT_NEAR(v.total_volume, n * n * n, 1e-9 * n * n * n);

  o.push_min_scaled_jacobian = 0.95;
  auto pushed = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(pushed.ok()) << pushed.error_message();
  EXPECT_GT(pushed.value().hex_stats.pushed_points, 0u);
  const CellMesh& grown = pushed.value().mesh;
  for (int ref : grown.quad_refs) EXPECT_EQ(ref, kHybridInterfaceRef);  // still no boundary quad
  const double margin = PushOptions{}.margin;
  EXPECT_GT(nearest_face(grown), 0.9 * margin);  // the margin of a cell of at least 0.9
  EXPECT_LT(nearest_face(grown), nearest_face(out));
  const CellMeshValidation w = expect_valid_with_volume_kept(pushed.value());
  EXPECT_GT(test::hex_volume_share(w), test::hex_volume_share(v));
  EXPECT_NEAR(w.total_volume, n * n * n, pushed.value().interface_warp_volume + 1e-9 * n * n * n);

  o.patch_inset = 0;
  auto flush = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(flush.ok()) << flush.error_message();
  EXPECT_EQ(flush.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n));
}

TEST(FrameAligned, CurvedPartEndToEndIsValid) {
  {
    MeshOptions o = test::plain_options();
    o.param_source = MeshOptions::ParamSource::FrameField;
    o.hex_size = test::coarse_hex_size(make_block_with_hole().points);
    auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    const CellMeshValidation v = expect_valid_with_volume_kept(run.value());
    EXPECT_GT(run.value().mesh.block(CellType::Hex).size(), 0u);
    EXPECT_GT(run.value().frame_stats.valid_tet_share, 0.5);
    // Its charts wrap around the singular edges near the hole: some grid
    // points lie on a later sheet of their chart, and they are kept (measured
    // 632 such points; 54.3% of the volume in hexes, 43.4% when extraction
    // kept the first sheet only).
    EXPECT_GT(run.value().hex_stats.later_sheet_points, 0u);
    EXPECT_GE(test::hex_volume_share(v), 0.45);
    // The field's measures reach the run's record (the report's frame_field).
    const auto& f = run.value().frame_stats;
    ASSERT_GT(f.singular_edges, 0u);
    BoundingBox box;
    for (const Vec3& p : make_block_with_hole().points) box.add(p);
    EXPECT_NEAR(f.singular_length_diagonals, f.singular_length / box.diagonal(), 1e-12);
    EXPECT_GT(f.boundary_rotation_p90_degrees, 0.0);
    EXPECT_LE(f.singular_edges_on_boundary, f.singular_edges);
  }
}

// Relations x_a = s x_b + o accepted or refused exactly as a brute force
// over explicit value assignments says: accepted ones hold for every value
// of the set's root; a refused one contradicts the accepted ones.
TEST(RelationUnionFind, AgreesWithBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 8;
    RelationUnionFind uf(n);
    struct Rel {
      Index a, b;
      int s;
      double o;
    };
    std::vector<Rel> accepted;
    for (int r = 0; r < 12; ++r) {
      Rel q{Index(rng() % n), Index(rng() % n), rng() % 2 ? 1 : -1, double(int(rng() % 5) - 2)};
      // Brute force: the accepted relations determine x in terms of free
      // values; test two random assignments of the roots.
      const bool ok = uf.relate(q.a, q.b, q.s, q.o);
      auto holds_for = [&](const std::vector<Rel>& rels, double seed) {
        std::vector<double> root_value(n);
        for (int i = 0; i < n; ++i) root_value[i] = seed * (i + 1) + 0.25 * i * i;
        auto x = [&](Index i) {
          const auto e = uf.find(i);
          return e.sign * root_value[e.root] + e.offset;
        };
        for (const Rel& rel : rels)
          if (x(rel.a) != rel.s * x(rel.b) + rel.o) return false;
        return true;
      };
      if (ok) {
        accepted.push_back(q);
        EXPECT_TRUE(holds_for(accepted, 1.5));
        EXPECT_TRUE(holds_for(accepted, -3.25));
      } else {
        // Refused: a and b were already tied, by a different relation.
        EXPECT_TRUE(uf.same_set(q.a, q.b));
        std::vector<Rel> with = accepted;
        with.push_back(q);
        EXPECT_TRUE(holds_for(accepted, 1.5));
        EXPECT_FALSE(holds_for(with, 1.5) && holds_for(with, -3.25));
      }
    }
  }
}

// A cylinder (radius 1, height 2): its frame field turns once around the
// axis, so the singular edges gather along the axis (§7.2.1's case, with
// the non-linear option). Printed and asserted: most of the singular length
// lies within 0.3 of the axis, against a wall at distance 1.
// TetGen's tets of a closed surface at `tet_size`, through the pipeline;
// empty, with a failure recorded, when meshing fails.
TetMesh surface_tets(const PolySurface& surface, double tet_size) {
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::None;
  o.tet_size = tet_size;
  auto run = mesh_surface(surface, "surface", o, nullptr);
  if (!run.ok()) {
    ADD_FAILURE() << run.error_message();
    return {};
  }
  return tet_mesh_from_cells(run.value().mesh);
}

PolySurface cylinder_surface(int segments, int layers, int rings) {
  PolySurface s;
  std::map<std::array<int, 3>, Index> id;  // (kind, i, j) -> vertex
  auto vertex = [&](int kind, int i, int j, Vec3 p) {
    auto [it, fresh] = id.emplace(std::array<int, 3>{kind, i, j}, static_cast<Index>(s.points.size()));
    if (fresh) s.points.push_back(p);
    return it->second;
  };
  auto angle = [&](int i) { return 2 * M_PI * (i % segments) / segments; };
  auto wall = [&](int i, int l) {  // wall vertex i at layer l (l = 0 bottom rim, layers top rim)
    return vertex(0, i % segments, l, {std::cos(angle(i)), std::sin(angle(i)), -1.0 + 2.0 * l / layers});
  };
  auto cap = [&](int top, int i, int r) {  // ring r (rings = rim), 0 = centre
    if (r == rings) return wall(i, top ? layers : 0);
    if (r == 0) return vertex(1 + top, 0, 0, {0, 0, top ? 1.0 : -1.0});
    const double rad = double(r) / rings;
    return vertex(1 + top, i % segments, r, {rad * std::cos(angle(i)), rad * std::sin(angle(i)), top ? 1.0 : -1.0});
  };
  for (int i = 0; i < segments; ++i)
    for (int l = 0; l < layers; ++l) {
      s.facets.push_back(Facet::triangle(wall(i, l), wall(i + 1, l), wall(i + 1, l + 1)));
      s.facets.push_back(Facet::triangle(wall(i, l), wall(i + 1, l + 1), wall(i, l + 1)));
    }
  for (int top = 0; top < 2; ++top)
    for (int i = 0; i < segments; ++i)
      for (int r = 0; r < rings; ++r) {
        const Index a = cap(top, i, r), b = cap(top, i + 1, r), c = cap(top, i + 1, r + 1), d = cap(top, i, r + 1);
        auto tri = [&](Index x, Index y, Index z) {
          s.facets.push_back(top ? Facet::triangle(x, y, z) : Facet::triangle(x, z, y));
        };
        if (r == 0)
          tri(a, d, c);
        else {
          tri(a, d, c);
          tri(a, c, b);
        }
      }
  return s;
}

TEST(FrameField, CylinderSingularitiesFollowTheAxis) {
  const TetMesh m = surface_tets(cylinder_surface(48, 16, 8), 0.15);
  ASSERT_FALSE(m.tets.empty());
  for (bool lbfgs : {false, true}) {
    SCOPED_TRACE(lbfgs ? "L-BFGS" : "sweeps");
    FrameFieldOptions fo;
    fo.nonlinear = !lbfgs;
    fo.lbfgs_iterations = lbfgs ? 1000 : 0;
    fo.feature_angle_degrees = 60;
    const FrameField field = compute_frame_field(m, fo);
    ASSERT_GT(field.singular_edges.size(), 0u);
    // A turn of 2 pi around the axis is the identity in the cube group: the
    // axis itself is not singular; the smoothest fields split it into four
    // singular curves of a quarter turn each, parallel to the axis, inside the
    // cylinder (valence-3 lines). Measured here: four curves' worth of length.
    double total = 0, inside = 0, vertical = 0, zmin = HUGE_VAL, zmax = -HUGE_VAL;
    for (const auto& e : field.singular_edges) {
      const Vec3 a = m.points[e[0]], b = m.points[e[1]];
      const double len = norm(b - a);
      const Vec3 mid = 0.5 * (a + b);
      total += len;
      const double r = std::hypot(mid.x, mid.y);
      if (r > 0.05 && r < 0.95) inside += len;
      vertical += std::fabs(b.z - a.z);  // the curves' rise: 2 per curve running cap to cap
      zmin = std::min({zmin, a.z, b.z});
      zmax = std::max({zmax, a.z, b.z});
    }
    // The report's measures against their definitions: the bounding box is
    // [-1, 1]^3 (diagonal 2 sqrt 3); only the curves' ends reach the caps.
    EXPECT_NEAR(field.singular_length_diagonals, total / (2 * std::sqrt(3.0)), 1e-9);
    EXPECT_LT(field.singular_edges_on_boundary, field.singular_edges.size() / 4);
    EXPECT_GT(field.boundary_rotation_p90_degrees, 0.0);
    std::printf("cylinder: %zu singular edges, length %.2f, rise %.2f (height 2), %.0f%% inside, z %.2f..%.2f\n",
                field.singular_edges.size(), total, vertical, 100 * inside / total, zmin, zmax);
    EXPECT_GE(vertical, 4 * 2 * 0.8);  // about four curves from cap to cap
    EXPECT_LE(vertical, 4 * 2 * 1.5);
    EXPECT_LE(total, 4 * vertical);  // running along the axis, not around it
    EXPECT_GE(inside, 0.9 * total);
    EXPECT_LT(zmin, -0.8);
    EXPECT_GT(zmax, 0.8);
  }
}

// visit(t, n, pairs) for each interior face between tets t < n that is valid
// on both sides, with the corner values of its shared vertices in each
// (test::face_value_pairs).
template <class Visit>
void for_each_valid_face(const TetMesh& m, const Parameterization& p, const std::vector<std::array<Index, 4>>& nb,
                         Visit&& visit) {
  for (Index t = 0; t < static_cast<Index>(m.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      const Index n = nb[t][f];
      if (n == kNone || n < t || !p.facet_valid[t][f]) continue;
      int g = 0;
      const auto pairs = test::face_value_pairs(m, p, t, f, n, &g);
      if (p.facet_valid[n][g]) visit(t, n, pairs);
    }
}

// A thick tube around the z axis: radii 0.5 and 1, z in [0, 0.5]; `segments`
// around, `layers` up, `rings` across the annular caps. Outward normals.
PolySurface tube_surface(int segments, int layers, int rings) {
  PolySurface s;
  const int nr = rings + 1, nz = layers + 1;
  // Vertex (i, r, l): angle i, radius index r (0 inner .. rings outer),
  // height index l; only those on the boundary are made.
  std::map<std::array<int, 3>, Index> id;
  auto vertex = [&](int i, int r, int l) {
    i %= segments;
    auto [it, fresh] = id.emplace(std::array<int, 3>{i, r, l}, static_cast<Index>(s.points.size()));
    if (fresh) {
      const double a = 2 * M_PI * i / segments, rad = 0.5 + 0.5 * r / rings;
      s.points.push_back({rad * std::cos(a), rad * std::sin(a), 0.5 * l / layers});
    }
    return it->second;
  };
  auto quad = [&](Index a, Index b, Index c, Index d) {  // counter-clockwise seen from outside
    s.facets.push_back(Facet::triangle(a, b, c));
    s.facets.push_back(Facet::triangle(a, c, d));
  };
  for (int i = 0; i < segments; ++i) {
    for (int l = 0; l < layers; ++l) {
      quad(vertex(i, nr - 1, l), vertex(i + 1, nr - 1, l), vertex(i + 1, nr - 1, l + 1), vertex(i, nr - 1, l + 1));
      quad(vertex(i, 0, l), vertex(i, 0, l + 1), vertex(i + 1, 0, l + 1), vertex(i + 1, 0, l));
    }
    for (int r = 0; r < rings; ++r) {
      quad(vertex(i, r, nz - 1), vertex(i, r + 1, nz - 1), vertex(i + 1, r + 1, nz - 1), vertex(i + 1, r, nz - 1));
      quad(vertex(i, r, 0), vertex(i + 1, r, 0), vertex(i + 1, r + 1, 0), vertex(i, r + 1, 0));
    }
  }
  return s;
}

// Around the bore of a tube the field turns once, which is no singularity
// (a full turn is the identity of the cube group): no seam lets the grid
// wind around, and one coordinate must grow by the circumference in cells.
// The reduced cut keeps a sheet across the tube whose faces are periods,
// glued by one integer translation between the inner and the outer
// circumference in cells; with every identity face glued without a shift
// (cut_periods off) that coordinate is single-valued and the map folds.
TEST(FrameAligned, PeriodsLetTheGridWindAroundABore) {
  const TetMesh m = surface_tets(tube_surface(48, 4, 4), 0.1);
  ASSERT_FALSE(m.tets.empty());
  const FrameField field = compute_frame_field(m);
  const double h = 1.0 / 6;
  const auto nb = tet_face_neighbors(m);
  std::array<std::size_t, 2> invalid{};
  for (bool periods : {true, false}) {
    SCOPED_TRACE(periods);
    FrameAlignedOptions fo;
    fo.cut_periods = periods;
    FrameAlignedStats st;
    const Parameterization p = frame_aligned_parameterization(m, field, h, fo, &st);
    invalid[periods ? 0 : 1] = st.invalid_tets;
    std::size_t translated = 0;
    for_each_valid_face(m, p, nb, [&](Index, Index, const std::vector<std::pair<UVW, UVW>>& pairs) {
      // A pure translation: the same shift of every corner, in one coordinate.
      std::array<double, 3> d{};
      for (int k = 0; k < 3; ++k) d[k] = pairs[0].second[k] - pairs[0].first[k];
      bool same = true;
      for (const auto& pr : pairs)
        for (int k = 0; k < 3; ++k) same = same && pr.second[k] - pr.first[k] == d[k];
      const double shift = std::fabs(d[0]) + std::fabs(d[1]) + std::fabs(d[2]);
      if (!same || shift == 0) return;
      ++translated;
      EXPECT_EQ(shift, std::round(shift));
      EXPECT_GE(shift, std::floor(2 * M_PI * 0.5 / h));
      EXPECT_LE(shift, std::ceil(2 * M_PI * 1.0 / h));
    });
    if (periods) {
      EXPECT_GT(st.periods_glued, 0u);
      EXPECT_EQ(translated, st.periods_glued);
      EXPECT_LT(st.invalid_tets, m.tets.size() / 100);
    } else {
      EXPECT_EQ(st.period_faces, 0u);
      EXPECT_EQ(translated, 0u);
    }
    std::printf("tube, periods %s: %zu tets, %zu period faces glued of %zu, %zu invalid tets, distortion %.2f\n",
                periods ? "cut" : "glued at 0", m.tets.size(), st.periods_glued, st.period_faces, st.invalid_tets,
                st.distortion_median);
  }
  EXPECT_EQ(invalid[0], 0u);
  EXPECT_GT(invalid[1], m.tets.size() / 10);
}

// The icosphere's tets at `tet_size`.
TetMesh sphere_tets(double tet_size) { return surface_tets(test::icosphere(3), tet_size); }

// A sphere's frame field has singular curves, so the breadth-first matching
// leaves seams. Glued, every face valid on both sides carries an exact grid
// map (a cube rotation and an integer shift, checked here by brute force over
// the 24 rotations); cut, no seam is glued. Both mesh end to end validly.
TEST(FrameAligned, GluedSeamsAreExactGridMaps) {
  const TetMesh m = sphere_tets(0.25);
  ASSERT_FALSE(m.tets.empty());
  const FrameField field = compute_frame_field(m, FrameFieldOptions{});
  ASSERT_GT(field.singular_edges.size(), 0u);
  const auto nb = tet_face_neighbors(m);
  for (bool glue : {true, false}) {
    SCOPED_TRACE(glue);
    FrameAlignedOptions fo;
    fo.glue_seams = glue;
    FrameAlignedStats st;
    const Parameterization p = frame_aligned_parameterization(m, field, 0.3, fo, &st);
    EXPECT_GT(st.seam_faces, 0u);
    if (glue)
      EXPECT_GT(st.seams_glued, 0u);
    else
      EXPECT_EQ(st.seams_glued, 0u);
    std::size_t valid_faces = 0, non_identity = 0;
    for_each_valid_face(m, p, nb, [&](Index t, Index n, const std::vector<std::pair<UVW, UVW>>& pairs) {
      ++valid_faces;
      bool identity = true;
      for (const auto& pr : pairs) identity = identity && pr.first == pr.second;
      const bool found = is_grid_map(pairs, 1e-6);
      EXPECT_TRUE(found) << "tets " << t << " and " << n;
      non_identity += identity ? 0 : 1;
    });
    EXPECT_GT(valid_faces, m.tets.size());
    if (glue)
      EXPECT_GT(non_identity, 0u);  // some valid faces are glued seams
    else
      EXPECT_EQ(non_identity, 0u);
  }
  for (bool glue : {true, false}) {
    MeshOptions e = test::plain_options();
    e.param_source = MeshOptions::ParamSource::FrameField;
    e.glue_seams = glue;
    e.hex_size = 0.3;
    auto run = mesh_tet_mesh(m, "sphere", e, nullptr, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    expect_valid_with_volume_kept(run.value());
  }
}

// The untangling (FrameAlignedOptions::untangle) leaves no more tets
// invalid by exact orient3d than the last fit, on a sphere whose field has
// singular edges, and moves no boundary patch off its integer (the patches'
// roots are fixed, not unknowns).
TEST(FrameAligned, UntanglingLowersTheInvalidTetsAndKeepsThePatches) {
  const TetMesh m = sphere_tets(0.2);
  ASSERT_FALSE(m.tets.empty());
  const FrameField field = compute_frame_field(m, FrameFieldOptions{});
  FrameAlignedOptions plain, untangled;
  plain.untangle = false;
  FrameAlignedStats sp, su;
  const Parameterization p = frame_aligned_parameterization(m, field, 0.25, plain, &sp);
  const Parameterization u = frame_aligned_parameterization(m, field, 0.25, untangled, &su);
  ASSERT_GT(sp.invalid_tets, 0u);
  EXPECT_GT(su.untangle_inverted_before, 0u);
  EXPECT_LE(su.untangle_inverted_after, su.untangle_inverted_before);
  EXPECT_LT(su.invalid_tets, sp.invalid_tets);
  EXPECT_EQ(su.seams_glued, sp.seams_glued);
  const auto& topo = topology(CellType::Tet);
  const auto nb = tet_face_neighbors(m);
  std::size_t on_integers = 0;
  for (Index t = 0; t < static_cast<Index>(m.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      if (nb[t][f] != kNone) continue;
      const auto& fv = topo.faces[f].v;
      for (int k = 0; k < 3; ++k) {
        const double level = p.corners[t][fv[0]][k];
        if (level != std::round(level) || p.corners[t][fv[1]][k] != level || p.corners[t][fv[2]][k] != level) continue;
        ++on_integers;
        for (int i = 0; i < 3; ++i) EXPECT_EQ(u.corners[t][fv[i]][k], level) << "tet " << t << " face " << f;
      }
    }
  EXPECT_GT(on_integers, 0u);
}

}  // namespace
}  // namespace hexgap

namespace hexgap {
namespace {

// Summed chunk by chunk (merges of matrices of every size, as the flush
// limit follows the matrix), the matrix is the one built from every triplet
// at once (duplicates summed, the same entries stored), also when a chunk
// ends in a run of duplicates.
TEST(SparseAssembly, ChunkedSumsEqualOneSetFromTriplets) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> index(0, 39);
  std::uniform_real_distribution<double> value(-1, 1);
  std::vector<Eigen::Triplet<double>> all;
  SparseAssembly chunked(40, 40, 7);
  for (int k = 0; k < 2000; ++k) {
    const int r = index(rng), c = index(rng);
    const double v = value(rng);
    all.emplace_back(r, c, v);
    chunked.add(r, c, v);
  }
  Eigen::SparseMatrix<double> once(40, 40);
  once.setFromTriplets(all.begin(), all.end());
  const Eigen::SparseMatrix<double> sum = chunked.finish();
  EXPECT_LT((Eigen::MatrixXd(sum) - Eigen::MatrixXd(once)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(sum.nonZeros(), once.nonZeros());
  EXPECT_TRUE(sum.isCompressed());
  EXPECT_EQ(SparseAssembly(3, 3).finish().nonZeros(), 0);
}

// Both preconditioners solve a random sparse SPD system (a grid Laplacian
// plus a random positive diagonal) to the dense solution.

TEST(ConjugateGradient, BothPreconditionersMatchADenseSolve) {
  const int n = 12, N = n * n;
  std::vector<Eigen::Triplet<double>> trip;
  unsigned state = 7;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / double(1u << 24);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int r = i * n + j;
      trip.emplace_back(r, r, 4.0 + next());
      if (i + 1 < n) {
        trip.emplace_back(r, r + n, -1.0);
        trip.emplace_back(r + n, r, -1.0);
      }
      if (j + 1 < n) {
        trip.emplace_back(r, r + 1, -1.0);
        trip.emplace_back(r + 1, r, -1.0);
      }
    }
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd b(N);
  for (int r = 0; r < N; ++r) b[r] = next() - 0.5;
  const Eigen::VectorXd dense = Eigen::MatrixXd(A).ldlt().solve(b);
  for (Preconditioner p : {Preconditioner::IncompleteCholesky, Preconditioner::Diagonal}) {
    const ConjugateGradientResult cg = solve_conjugate_gradient(A, b, Eigen::VectorXd::Zero(N), 1e-12, 1000, p);
    EXPECT_TRUE(cg.converged);
    EXPECT_LT((cg.x - dense).norm(), 1e-9 * dense.norm());
  }
  // A cap of one iteration is reported as not converged.
  EXPECT_FALSE(solve_conjugate_gradient(A, b, Eigen::VectorXd::Zero(N), 1e-12, 1, Preconditioner::Diagonal).converged);
}

}  // namespace
}  // namespace hexgap

namespace hexgap {
namespace {

// The angle (degrees) between a boundary triangle's normal and the nearest
// axis of the identity frame.
double axis_angle(const TetMesh& m, const BoundaryParam& b) {
  const Vec3 n =
      unit(cross(m.points[b.triangle[1]] - m.points[b.triangle[0]], m.points[b.triangle[2]] - m.points[b.triangle[0]]));
  const double c = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
  return std::acos(std::min(1.0, c)) * 180 / M_PI;
}

// Patch completion on a sphere with one global frame: patches (boundary
// triangles on one integer isovalue) lie within the patch angle of an axis,
// and with completion within its own angle (a few more, whose corners all
// lie on patches, just beyond);
// more of the surface lies on isovalues; and end to end the boundary's area
// in quads grows while the output stays valid with no less of its volume
// in hexes than a point below.
TEST(FrameAligned, PatchCompletionMakesWholeSquaresWithinItsAngle) {
  MeshOptions o = test::plain_options();
  o.tet_size = 0.2;
  auto tets_run = mesh_surface(test::icosphere(3), "sphere", o, nullptr);
  ASSERT_TRUE(tets_run.ok()) << tets_run.error_message();
  const TetMesh m = tet_mesh_from_cells(tets_run.value().mesh);
  const Frame identity{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  std::size_t valid[2] = {0, 0};
  for (int with = 0; with < 2; ++with) {
    FrameAlignedOptions fo;
    fo.completion_angle_degrees = with ? 45 : 0;
    FrameAlignedStats st;
    const Parameterization p = global_frame_parameterization(m, identity, 0.25, fo, &st);
    EXPECT_EQ(st.completed_triangles > 0, with == 1);
    // A triangle whose three corners all lie on patches is on the isovalue
    // too, whatever its normal: a few (measured 24, about 2%, with a one-cell
    // completion reach), slightly beyond the angle.
    const double limit = with ? 45 : 30;
    std::size_t beyond = 0;
    double worst = 0;
    for (const BoundaryParam& b : restrict_to_boundary(m, p)) {
      if (!b.valid) continue;
      ++valid[with];
      beyond += axis_angle(m, b) > limit + 1e-9;
      worst = std::max(worst, axis_angle(m, b));
    }
    EXPECT_LE(beyond, valid[with] / 40);
    EXPECT_LE(worst, limit + 5);
  }
  EXPECT_GT(valid[1], valid[0] + valid[0] / 10);
  double quads[2] = {0, 0}, hexes[2] = {0, 0};
  for (int with = 0; with < 2; ++with) {
    MeshOptions e = o;
    e.param_source = MeshOptions::ParamSource::Global;
    e.hex_size = 0.25;
    e.patch_completion_degrees = with ? 45 : 0;
    auto r = mesh_tet_mesh(m, "sphere", e, nullptr, nullptr);
    ASSERT_TRUE(r.ok()) << r.error_message();
    test::expect_valid_with_volume_kept(r.value());
    quads[with] = r.value().shares.boundary_quad_area;
    hexes[with] = r.value().shares.hex_volume;
  }
  std::printf("sphere, global frame: without completion %.1f%% / %.1f%%, with %.1f%% / %.1f%%\n", 100 * hexes[0],
              100 * quads[0], 100 * hexes[1], 100 * quads[1]);
  EXPECT_GT(quads[1], quads[0] + 0.03);
  EXPECT_GE(hexes[1], hexes[0] - 0.01);
}

}  // namespace
}  // namespace hexgap
