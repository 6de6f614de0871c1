// §4-§6 from a given parameterization: analytic cases with exact expected
// counts, and perturbed parameterizations that must still give valid meshes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <functional>
#include <random>

#include "algorithms/hexes/extract_hexes.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/predicates.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;

// The identity parameterization (optionally scaled and shifted).
Parameterization identity(const TetMesh& m, double scale = 1.0, Vec3 shift = {}) {
  return test::parameterization_of(m, [&](Vec3 x) {
    Vec3 q = scale * x + shift;
    return UVW{q.x, q.y, q.z};
  });
}

// Valid by the validator; the volume invariant (void tets + hexes bounded by
// the interface triangles) holds to rounding; the trilinear volume differs at
// most by the interface warp (non-planar quads against two triangles).
void expect_valid(const MeshRun& r, double volume) {
  ValidationOptions vo;
  vo.allow_hybrid = true;
  CellMeshValidation v = validate_cell_mesh(r.mesh, vo);
  for (const auto& c : v.checks) EXPECT_TRUE(c.passed) << c.id << ": " << (c.examples.empty() ? "" : c.examples[0]);
  EXPECT_NEAR(r.output_volume, r.boundary_volume, 1e-9 * volume);
  EXPECT_LE(std::fabs(v.total_volume - r.boundary_volume), r.interface_warp_volume + 1e-9 * volume);
  // The output's boundary: the input's, or certified within the Hausdorff bound of it.
  const double eps = r.boundary_stats.used ? r.hausdorff_used : 0.0;
  EXPECT_LE(std::fabs(r.boundary_volume - volume), 1e-9 * volume + 6 * std::cbrt(volume) * std::cbrt(volume) * eps);
}

TEST(HexPipeline, AxisAlignedBoxIsAllHexes) {
  // Sides of whole numbers of cells: the quad-dominant boundary is the n x n
  // grid on each side, every cell is a hex, no tet, the boundary unchanged.
  const int n = 5;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m);
  auto r = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  const MeshRun& run = r.value();
  EXPECT_TRUE(run.boundary_stats.used) << run.boundary_stats.fallback;
  EXPECT_EQ(run.mesh.block(CellType::Hex).size(), 125u);
  EXPECT_EQ(run.mesh.block(CellType::Tet).size(), 0u);
  EXPECT_EQ(run.boundary_stats.quads, 6u * n * n);
  EXPECT_EQ(run.mesh.quads.size(), 6u * n * n);
  EXPECT_EQ(run.mesh.triangles.size(), 0u);
  EXPECT_EQ(run.hybrid_interfaces, 0u);
  expect_valid(run, n * n * n);
  CellMeshValidation strict = validate_cell_mesh(run.mesh);  // conforming: no hybrid face at all
  for (const auto& c : strict.checks) EXPECT_TRUE(c.passed) << c.id;
  // Every output vertex is a grid point of the box (the boundary kept exactly).
  for (const Vec3& x : run.mesh.points)
    for (int a = 0; a < 3; ++a) EXPECT_EQ(x[a], std::round(x[a]));
}

// Input tags (HexMe's per-triangle CellEntityIds) reach the output's
// boundary faces: each side of the box tagged by its outward axis, each
// output boundary quad must carry its own side's tag.
TEST(HexPipeline, InputTagsReachTheOutputBoundary) {
  const int n = 4;
  TetMesh m = box_tets(n);
  auto side = [&](const std::array<Index, 3>& t) {
    const Vec3 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]];
    const Vec3 normal = cross(b - a, c - a);
    for (int axis = 0; axis < 3; ++axis)
      if (std::fabs(normal[axis]) > 0) return 1 + 2 * axis + (normal[axis] > 0 ? 1 : 0);
    return 0;
  };
  for (const auto& t : tet_boundary_triangles(m)) {
    m.tags.triangles.push_back(t);
    m.tags.triangle_refs.push_back(side(t));
  }
  Parameterization p = identity(m);
  auto r = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  const CellMesh& out = r.value().mesh;
  ASSERT_EQ(out.quads.size(), 6u * n * n);
  for (std::size_t q = 0; q < out.quads.size(); ++q) {
    const std::array<Index, 3> t{out.quads[q][0], out.quads[q][1], out.quads[q][2]};
    const Vec3 a = out.points[t[0]], b = out.points[t[1]], c = out.points[t[2]];
    const Vec3 normal = cross(b - a, c - a);
    int expected = 0;
    for (int axis = 0; axis < 3; ++axis)
      if (std::fabs(normal[axis]) > 0) expected = 1 + 2 * axis + (normal[axis] > 0 ? 1 : 0);
    EXPECT_EQ(out.quad_refs[q], expected) << "quad " << q;
  }
}

TEST(HexPipeline, DihedralFilterDropsShearedHexesAtItsAnalyticAngle) {
  // u = x + y / 2: every hex is a parallelepiped with edges (1,0,0),
  // (-1/2,1,0), (0,0,1), so its dihedral angles are 90 and
  // acos(-1/sqrt(5)) = 116.57 / 63.43 degrees.
  const std::array<Vec3, 8> cell{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 1, 0}, Vec3{-0.5, 1, 0},
                                 Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0.5, 1, 1}, Vec3{-0.5, 1, 1}};
  const auto range = hex_dihedral_range(cell);
  const double acute = std::acos(1 / std::sqrt(5.0)) * 180 / M_PI;
  EXPECT_NEAR(range[0], acute, 1e-9);
  EXPECT_NEAR(range[1], 180 - acute, 1e-9);
  TetMesh m = box_tets(4);
  const Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x + 0.5 * x.y, x.y, x.z}; });
  MeshOptions o = test::plain_options();
  auto plain = mesh_tet_mesh(m, "box", o, &p, nullptr);
  ASSERT_TRUE(plain.ok()) << plain.error_message();
  const std::size_t hexes = plain.value().mesh.block(CellType::Hex).size();
  EXPECT_GT(hexes, 0u);
  o.hex_min_dihedral = 60;
  auto loose = mesh_tet_mesh(m, "box", o, &p, nullptr);
  ASSERT_TRUE(loose.ok());
  EXPECT_EQ(loose.value().mesh.block(CellType::Hex).size(), hexes);
  EXPECT_EQ(loose.value().hex_stats.dropped_dihedral, 0u);
  o.hex_min_dihedral = 64;
  auto strict = mesh_tet_mesh(m, "box", o, &p, nullptr);
  ASSERT_TRUE(strict.ok());
  EXPECT_EQ(strict.value().mesh.block(CellType::Hex).size(), 0u);
  EXPECT_GT(strict.value().hex_stats.dropped_dihedral, 0u);
  expect_valid(strict.value(), 64);
}

TEST(HexPipeline, InputBoundaryFallbackKeepsInteriorCells) {
  // A parameterization whose boundary is not on integer isovalues (shifted
  // by a quarter): no quad chart, so hexes are extracted inside the input
  // boundary: lattice points at 0.75 .. 3.75, 3 cells per axis, all inside.
  const int n = 4;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m, 1.0, {0.25, 0.25, 0.25});
  auto r = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_FALSE(r.value().boundary_stats.used);
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  expect_valid(r.value(), n * n * n);
}

TEST(HexPipeline, ConformingPyramidsRemoveEveryHybridInterface) {
  // Shifted by half a cell: the boundary is not an isovalue, so the 3x3x3
  // lattice block sits inside a tet layer and gets a pyramid on each face.
  const int n = 4;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m, 1.0, {0.5, 0.5, 0.5});
  MeshOptions o = test::plain_options();
  o.conforming = true;
  auto r = mesh_tet_mesh(m, "box", o, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  EXPECT_EQ(r.value().mesh.block(CellType::Pyramid).size(), 54u);  // one per face of the 3x3x3 block
  EXPECT_EQ(r.value().hybrid_interfaces, 0u);
  CellMeshValidation strict = validate_cell_mesh(r.value().mesh);  // no --allow-hybrid needed
  for (const auto& c : strict.checks) EXPECT_TRUE(c.passed) << c.id;
  EXPECT_NEAR(r.value().output_volume, n * n * n, 1e-9 * n * n * n);
  EXPECT_NEAR(strict.total_volume, n * n * n, 1e-9 * n * n * n);  // planar quads: no warp
}

TEST(HexPipeline, FlippedInputKeepsItsParameterizationAndNotes) {
  // An all-negative input is flipped by the check; its parameterization must
  // follow the swapped corners (same hexes as the positive input), and the
  // notes saying so must survive the hex stages.
  const int n = 5;
  TetMesh m = box_tets(n);
  for (auto& t : m.tets) std::swap(t[2], t[3]);
  Parameterization p = identity(m);
  auto r = mesh_tet_mesh(m, "flipped", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 125u);
  expect_valid(r.value(), n * n * n);
  bool flipped = false, reordered = false;
  for (const Event& e : r.value().events) {
    flipped = flipped || (e.kind == EventKind::InputWarning && e.texts.size() == 2 &&
                          e.texts[1].find("all were flipped") != std::string::npos);
    reordered = reordered || e.kind == EventKind::ParameterizationReordered;
  }
  EXPECT_TRUE(flipped);
  EXPECT_TRUE(reordered);
}

TEST(HexPipeline, HalfCellShiftGivesTheShiftedLattice) {
  const int n = 4;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m, 1.0, {0.5, 0.5, 0.5});  // integer points at half-integers of the box
  auto r = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  // Lattice points at 0.5 .. 3.5: 4 per axis, 3 cells per axis, none touching the boundary.
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  expect_valid(r.value(), n * n * n);
}

// The built-in part as the CLI meshes it by default (axis-aligned map,
// recombined fill): no tet as flat as a boundary cap triangle makes it
// (a quad-dominant boundary with triangles on three points of one isoline
// gave a tet at -1.2e-17 in floating point; docs/decisions/004). Oracle: the validator's shape measure.
TEST(HexPipeline, BuiltinPartHasNoCapFlatTets) {
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::Axis;
  o.fill = MeshOptions::Fill::Recombine;
  auto r = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  ASSERT_TRUE(r.value().boundary_stats.used);
  const CellMesh& m = r.value().mesh;
  double flattest = HUGE_VAL;
  for (std::size_t t = 0; t < m.block(CellType::Tet).size(); ++t)
    flattest = std::min(flattest, scaled_jacobian(m, CellType::Tet, t));
  EXPECT_GT(flattest, 1e-5);
  EXPECT_GT(test::hex_volume_share(test::expect_valid_with_volume_kept(r.value())), 0.95);
}

// --param auto's candidates two at a time give the same mesh, bit for bit,
// and the same choice as one after another (every default, a coarse part).
TEST(HexPipeline, AutoCandidatesInParallelGiveTheSerialMesh) {
  MeshOptions o;
  o.hex_size = 0.4;
  o.parallel_candidates = false;
  auto serial = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  o.parallel_candidates = true;
  std::size_t progress_calls = 0;
  auto parallel = mesh_surface(make_block_with_hole(), "part", o, [&](const StageRecord&) { ++progress_calls; });
  ASSERT_TRUE(serial.ok() && parallel.ok());
  const CellMesh& a = serial.value().mesh;
  test::expect_same_mesh(a, parallel.value().mesh);
  EXPECT_EQ(serial.value().auto_kept, parallel.value().auto_kept);
  ASSERT_EQ(serial.value().auto_candidates.size(), parallel.value().auto_candidates.size());
  for (std::size_t k = 0; k < serial.value().auto_candidates.size(); ++k)
    EXPECT_EQ(serial.value().auto_candidates[k].hex_volume_share, parallel.value().auto_candidates[k].hex_volume_share);
  EXPECT_GT(progress_calls, 0u);
  const auto in_sequence = [](const MeshRun& r) {
    return std::count_if(r.events.begin(), r.events.end(),
                         [](const Event& e) { return e.kind == EventKind::CandidatesInSequence; });
  };
  EXPECT_EQ(in_sequence(parallel.value()), 0);  // a small input: side by side, no event
  EXPECT_EQ(in_sequence(serial.value()), 0);    // asked for: no event either
  // At or above the tet limit the candidates run one after another, say so,
  // and give the same mesh.
  o.side_by_side_tet_limit = 1;
  auto limited = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  ASSERT_TRUE(limited.ok());
  EXPECT_EQ(in_sequence(limited.value()), 1);
  for (int t = 0; t < kCellTypeCount; ++t) EXPECT_EQ(limited.value().mesh.cells[t].vertices, a.cells[t].vertices) << t;
}

// With no hex (a map that is flat everywhere), the output is the tet mesh,
// and its tets get the void's optimiser: a cube coned from a point 0.02 above
// its floor (the floor's two tets nearly flat) comes back with every tet at
// 10 degrees or more, its boundary and volume the input's; without the
// optimiser the tets are the input's.
TEST(HexPipeline, TheTetrahedralFallbackGetsTheVoidsOptimiser) {
  const PolySurface cube = test::unit_cube_triangles();
  TetMesh m;
  m.points = cube.points;
  m.points.push_back({0.5, 0.5, 0.02});
  const Index apex = static_cast<Index>(m.points.size() - 1);
  for (const Facet& f : cube.facets) {
    std::array<Index, 4> t{f.v[0], f.v[1], f.v[2], apex};
    if (orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) != Sign::Positive)
      std::swap(t[0], t[1]);
    m.tets.push_back(t);
  }
  const Parameterization flat = test::parameterization_of(m, [](Vec3) { return UVW{0, 0, 0}; });
  MeshOptions o = test::plain_options();
  auto optimised = mesh_tet_mesh(m, "cube", o, &flat, nullptr);
  o.optimise_void = false;
  auto kept = mesh_tet_mesh(m, "cube", o, &flat, nullptr);
  ASSERT_TRUE(optimised.ok() && kept.ok());
  EXPECT_EQ(optimised.value().mesh.block(CellType::Hex).size(), 0u);
  EXPECT_LT(test::worst_tet_dihedral(kept.value().mesh), 10);
  EXPECT_EQ(kept.value().mesh.block(CellType::Tet).vertices,
            cell_mesh_from_tets(m, true).block(CellType::Tet).vertices);
  EXPECT_GE(test::worst_tet_dihedral(optimised.value().mesh), 10);
  const CellMeshValidation v = test::expect_valid_with_volume_kept(optimised.value());
  EXPECT_NEAR(v.total_volume, 1.0, 1e-12);
}

// The same mesh, bit for bit, on one thread as on every core: TBB's loops,
// reductions and sorts (the frame field, the untangling, the void's
// optimiser) are written to give one result whatever the split, and the
// solvers' OpenMP products compute each row on one thread. Every default
// (both candidates of `auto`), a coarse part.
TEST(HexPipeline, OneThreadGivesTheMeshOfEveryCore) {
  MeshOptions o;
  o.hex_size = 0.4;
  auto every_core = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  ASSERT_TRUE(every_core.ok()) << every_core.error_message();
  auto one_thread = [&] {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    return mesh_surface(make_block_with_hole(), "part", o, nullptr);
  }();
  ASSERT_TRUE(one_thread.ok()) << one_thread.error_message();
  test::expect_same_mesh(every_core.value().mesh, one_thread.value().mesh);
  EXPECT_EQ(every_core.value().auto_kept, one_thread.value().auto_kept);
}

// The push's retry, every step of it: with TetGen given no time to fill any
// void (the deadline has passed before the parent first looks: a memory
// limit is no sure failure, since the child may run in the heap it
// inherits), the fill fails after the push, again with the push
// stopping a quarter cell from the boundary, and again without the push;
// the notes say so in that order, the run falls back to the input's tets,
// and the output is valid. (No shared model needs the retry since TetGen's
// regions are found from the facets; this is its only exercise.)
TEST(HexPipeline, FillFailingAfterThePushRetriesWiderThenWithout) {
  const int n = 4;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m, 1.0, {0.5, 0.5, 0.5});  // a half-cell layer for the push
  MeshOptions o = test::plain_options();
  o.limits.seconds = 1e-6;  // every TetGen child is stopped at once
  auto r = mesh_tet_mesh(m, "box", o, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  const MeshRun& run = r.value();
  // Both retries failed, each with its reason: the push, then the wider margin.
  const Event* retracted = nullptr;
  for (const Event& e : run.events)
    if (e.kind == EventKind::PushRetracted) retracted = &e;
  ASSERT_NE(retracted, nullptr);
  EXPECT_EQ(retracted->texts.size(), 2u);
  EXPECT_EQ(retracted->number("wider_kept"), 0.0);
  EXPECT_TRUE(run.hex_stats.push_retracted);
  EXPECT_EQ(run.mesh.block(CellType::Hex).size(), 0u);  // nothing could be filled: the tetrahedral baseline
  expect_valid(run, n * n * n);
  // With enough memory the same run pushes, fills and needs no retry.
  auto fine = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(fine.ok()) << fine.error_message();
  EXPECT_FALSE(fine.value().hex_stats.push_retracted);
  EXPECT_GT(fine.value().hex_stats.pushed_points, 0u);
  EXPECT_EQ(fine.value().mesh.block(CellType::Hex).size(), 27u);
}

TEST(HexPipeline, RotatedParameterizationGivesValidHexesInside) {
  const int n = 6;
  TetMesh m = box_tets(n);
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  Parameterization p = test::parameterization_of(m, [&](Vec3 x) {
    return UVW{c * x.x - s * x.y + 0.1, s * x.x + c * x.y + 0.2, x.z + 0.3};
  });
  auto r = mesh_tet_mesh(m, "rotated", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_GT(r.value().mesh.block(CellType::Hex).size(), 20u);
  expect_valid(r.value(), n * n * n);
}

TEST(HexPipeline, PerturbedParameterizationsAlwaysGiveValidMeshes) {
  const int n = 4;
  TetMesh m = box_tets(n);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(trial);
    Parameterization p = identity(m);
    std::normal_distribution<double> noise(0.0, trial / 11.0);  // 0 to 1 cell, as issue 4 asks
    std::uniform_int_distribution<std::size_t> pick(0, p.size() - 1);
    for (auto& c : p.corners)
      for (auto& q : c)
        for (double& x : q) x += noise(rng);
    for (int k = 0; k < 10; ++k) {
      auto& c = p.corners[pick(rng)];
      switch (k % 5) {
        case 0:
          c[0][0] = std::nan("");
          break;
        case 1:
          std::swap(c[0], c[1]);
          break;  // inverted tet
        case 2:
          for (auto& q : c)
            for (double& x : q) x = std::round(x);
          break;  // snapped exactly
        case 3:
          c[2][1] = k < 5 ? 1e300 : HUGE_VAL;
          break;  // huge, then infinite
        default:
          p.facet_valid[pick(rng)][k % 4] = 0;
      }
    }
    auto r = mesh_tet_mesh(m, "perturbed", test::plain_options(), &p, nullptr);
    ASSERT_TRUE(r.ok()) << r.error_message();
    expect_valid(r.value(), n * n * n);
    EXPECT_LE(r.value().hex_stats.rounds, r.value().hex_stats.round_bound);
  }
}

TEST(HexPipeline, ConsistentVertexNoiseKeepsChartsAndStaysValid) {
  // Noise per mesh vertex (the same in every tet), up to 0.6 of a cell: the
  // chart stays glued, hexes get distorted, inverted or snapped; the filters
  // and the final validation keep the output valid.
  const int n = 6;
  TetMesh m = box_tets(n);
  std::mt19937 rng(9);
  std::size_t total_hexes = 0;
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE(trial);
    std::normal_distribution<double> noise(0.0, 0.08 * trial);
    std::vector<Vec3> uvw(m.points.size());
    for (std::size_t i = 0; i < uvw.size(); ++i) {
      uvw[i] = m.points[i] + Vec3{noise(rng), noise(rng), noise(rng)};
      if (trial % 3 == 2) uvw[i] = Vec3{std::round(uvw[i].x), std::round(uvw[i].y), uvw[i].z};  // exact degeneracies
    }
    Parameterization p;
    for (const auto& t : m.tets) {  // per vertex: the same value in every tet
      std::array<UVW, 4> c;
      for (int k = 0; k < 4; ++k) c[k] = {uvw[t[k]].x, uvw[t[k]].y, uvw[t[k]].z};
      p.corners.push_back(c);
      p.facet_valid.push_back({1, 1, 1, 1});
    }
    MeshOptions o = test::plain_options();
    o.conforming = trial % 2 == 1;  // every other trial with pyramids
    auto r = mesh_tet_mesh(m, "noisy", o, &p, nullptr);
    ASSERT_TRUE(r.ok()) << r.error_message();
    expect_valid(r.value(), n * n * n);
    total_hexes += r.value().mesh.block(CellType::Hex).size();
  }
  EXPECT_GT(total_hexes, 64u);
}

// TetGen's mesh of a test solid (the pipeline's checked tetrahedralization).
TetMesh tetrahedralized(const PolySurface& s, double tet_size) {
  MeshOptions o = test::plain_options();
  o.tet_size = tet_size;
  auto run = mesh_surface(s, "solid", o, nullptr);
  EXPECT_TRUE(run.ok()) << run.error_message();
  return run.ok() ? tet_mesh_from_cells(run.value().mesh) : TetMesh{};
}

// The default hex edge: the edge of 12,000 cubes holding the volume, at
// least 0.5% of the diagonal. Oracle: closed forms on a cube (12,000 cubes of
// side s / 12000^(1/3)) and on a plate too thin for that, and the run's
// recorded edge on a surface and on a tet mesh.
TEST(HexPipeline, DefaultHexEdgeHoldsTwelveThousandCubes) {
  const double side = 3;
  EXPECT_NEAR(default_hex_size(27, side * std::sqrt(3.0)), side / std::cbrt(12000.0), 1e-12);
  EXPECT_NEAR(default_hex_size(-27, side * std::sqrt(3.0)), side / std::cbrt(12000.0), 1e-12);  // orientation-free
  // A 10 x 10 x 0.001 plate: cbrt(0.1 / 12000) = 0.0203 < 0.5% of 14.14.
  const double plate_diag = std::sqrt(200 + 1e-6);
  EXPECT_DOUBLE_EQ(default_hex_size(0.1, plate_diag), 0.005 * plate_diag);
  EXPECT_DOUBLE_EQ(default_hex_size(0, plate_diag), 0.005 * plate_diag);
  PolySurface box = test::unit_cube_quads();
  for (Vec3& p : box.points) p = side * p;
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::None;  // the edge is chosen before any stage uses it
  auto s = mesh_surface(box, "box", o, nullptr);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_NEAR(s.value().hex_size_used, side / std::cbrt(12000.0), 1e-12);
  TetMesh m = box_tets(3);  // the cube [0, 3]^3
  auto t = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
  ASSERT_TRUE(t.ok()) << t.error_message();
  EXPECT_NEAR(t.value().hex_size_used, 3 / std::cbrt(12000.0), 1e-12);
  bool said = false;
  for (const Event& e : t.value().events)
    said = said || (e.kind == EventKind::DefaultHexSize && e.number("cubes") == 12000);
  EXPECT_TRUE(said);
}

// The default tet edge: 4% of the diagonal, or 4/3 of a finer hex edge
// (exactly 4% near it); an explicit --tet-size wins. Oracle: the rule's
// arithmetic on a box of diagonal 10.
TEST(HexPipeline, DefaultTetEdgeFollowsAFinerHexEdge) {
  const double side = 10 / std::sqrt(3.0), diag = side * std::sqrt(3.0);
  PolySurface box = test::unit_cube_quads();
  for (Vec3& p : box.points) p = side * p;
  auto used = [&](double hex, double tet) {
    MeshOptions o = test::plain_options();
    o.hex_size = hex;
    o.tet_size = tet;
    auto run = mesh_surface(box, "box", o, nullptr);
    EXPECT_TRUE(run.ok()) << run.error_message();
    return run.ok() ? run.value().tet_size_used : -1.0;
  };
  EXPECT_DOUBLE_EQ(used(0.03 * diag, 0), diag / 25);  // kept exactly at 4% near it
  EXPECT_DOUBLE_EQ(used(0.015 * diag, 0), 0.02 * diag);
  EXPECT_EQ(used(0.015 * diag, 0.5), 0.5);
  EXPECT_EQ(used(0.1 * diag, 0), diag / 25);  // coarser hexes: 4% still
  // The default hex edge (a box: 2.52% of the diagonal) is followed.
  EXPECT_DOUBLE_EQ(used(0, 0), 4.0 / 3.0 * default_hex_size(side * side * side, diag));
}

// A parameterization in cylindrical coordinates around the z axis: for each
// tet, `centre(angle of its centroid)` picks the tet's reference angle tc,
// and each corner gets uvw(tc, a, r, z) with its angle a unwrapped to within
// pi of tc (no branch cut inside a tet). Every facet valid.
Parameterization polar_parameterization(const TetMesh& m, const std::function<double(double)>& centre,
                                        const std::function<UVW(double tc, double a, double r, double z)>& uvw) {
  Parameterization p;
  for (const auto& t : m.tets) {
    Vec3 c{0, 0, 0};
    for (Index v : t) c = c + 0.25 * m.points[v];
    const double tc = centre(std::atan2(c.y, c.x));
    std::array<UVW, 4> q;
    for (int k = 0; k < 4; ++k) {
      const Vec3 x = m.points[t[k]];
      const double a = tc + std::remainder(std::atan2(x.y, x.x) - tc, 2 * M_PI);
      q[k] = uvw(tc, a, std::hypot(x.x, x.y), x.z);
    }
    p.corners.push_back(q);
    p.facet_valid.push_back({1, 1, 1, 1});
  }
  return p;
}

// A cylinder of radius 2.5 and height 3 around the z axis, closed by two caps.
PolySurface cylinder_surface(int segments) {
  PolySurface s;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments;
      s.points.push_back({2.5 * std::cos(a), 2.5 * std::sin(a), 3.0 * z});
    }
  const Index bottom = static_cast<Index>(s.points.size()), top = bottom + 1;
  s.points.push_back({0, 0, 0});
  s.points.push_back({0, 0, 3});
  for (Index k = 0; k < segments; ++k) {
    const Index k1 = (k + 1) % segments;
    s.facets.push_back(Facet::triangle(k, k1, segments + k1));
    s.facets.push_back(Facet::triangle(k, segments + k1, segments + k));
    s.facets.push_back(Facet::triangle(bottom, k1, k));
    s.facets.push_back(Facet::triangle(top, segments + k, segments + k1));
  }
  return s;
}

TEST(HexPipeline, CylinderWithASingularAxisStaysValid) {
  // Five sectors of 72 degrees around the axis, each mapped onto a quarter
  // turn of the (u,v) plane (angles stretched by 5/4) and turned back by its
  // own multiple of 90 degrees: neighbouring sectors meet through a quarter
  // turn (a grid-preserving transition), and the five compose to a quarter
  // turn around the axis: the axis is a singular line of the map.
  const TetMesh m = tetrahedralized(cylinder_surface(48), 0.4);
  ASSERT_FALSE(m.tets.empty());
  const Parameterization p = polar_parameterization(
      m, [](double tc) { return tc < 0 ? tc + 2 * M_PI : tc; },
      [](double tc, double a, double r, double z) {
        const int sector = std::min(4, static_cast<int>(tc / (2 * M_PI / 5)));
        const double phi = a * 1.25 - sector * M_PI / 2;
        return UVW{1.25 * r * std::cos(phi), 1.25 * r * std::sin(phi), z};
      });
  auto r = mesh_tet_mesh(m, "cylinder", test::plain_options(), &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  expect_valid(r.value(), r.value().input_volume);
  // The sectors glue across their quarter-turn transitions (the gluing walk
  // is a tree, so the singularity only shows where two branches meet), and
  // cells away from the axis and the boundary become hexes.
  EXPECT_GT(r.value().hex_stats.candidates, 30u);              // measured: 48
  EXPECT_GE(r.value().mesh.block(CellType::Hex).size(), 10u);  // measured: 19
  EXPECT_LE(r.value().boundary_stats.imprint_restarts, r.value().boundary_stats.imprint_bound);
}

// A tube (radii 2 and 3, height 2) as a closed surface, `segments` around.
PolySurface tube_surface(int segments) {
  PolySurface s;
  const double radius[2] = {2.0, 3.0};
  for (int ring = 0; ring < 4; ++ring)  // inner bottom, inner top, outer bottom, outer top
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments, r = radius[ring / 2];
      s.points.push_back({r * std::cos(a), r * std::sin(a), 2.0 * (ring % 2)});
    }
  auto at = [segments](int ring, int k) { return static_cast<Index>(ring * segments + (k % segments)); };
  for (int k = 0; k < segments; ++k) {
    // outer wall (outward), inner wall (inward), bottom (down), top (up)
    s.facets.push_back(Facet::triangle(at(2, k), at(2, k + 1), at(3, k + 1)));
    s.facets.push_back(Facet::triangle(at(2, k), at(3, k + 1), at(3, k)));
    s.facets.push_back(Facet::triangle(at(0, k), at(1, k + 1), at(0, k + 1)));
    s.facets.push_back(Facet::triangle(at(0, k), at(1, k), at(1, k + 1)));
    s.facets.push_back(Facet::triangle(at(0, k), at(0, k + 1), at(2, k + 1)));
    s.facets.push_back(Facet::triangle(at(0, k), at(2, k + 1), at(2, k)));
    s.facets.push_back(Facet::triangle(at(1, k), at(3, k + 1), at(1, k + 1)));
    s.facets.push_back(Facet::triangle(at(1, k), at(3, k), at(3, k + 1)));
  }
  return s;
}

TEST(HexPipeline, ConcentricCurvedFeaturesGiveBoundaryQuadsAndHexes) {
  // Fig. 7's situation: isovalues following concentric curved walls. A tube
  // with u = radial distance (walls at u = 4 and u = 6), v = arc length
  // (periodic: 2 pi x 2.5 / 0.5 = 31.4 is not whole, so the map has a seam
  // where v jumps, and no hex crosses it), w = height (caps at 0 and 4): all of
  // the boundary lies on isovalues, so hexes reach it through boundary quads.
  const TetMesh m = tetrahedralized(tube_surface(64), 0.35);
  ASSERT_FALSE(m.tets.empty());
  const Parameterization p = polar_parameterization(
      m, [](double tc) { return tc; },
      [](double, double a, double r, double z) {
        return UVW{2 * r, 2 * 2.5 * a, 2 * z};
      });
  MeshOptions loose = test::plain_options();
  // A quad spanning 0.2 rad of the outer wall is about 0.015 off the input's
  // facets: the default bound of a given map (0.1% of the diagonal, 0.0087) refuses every
  // wall quad (measured: 360 quad charts, 0 quads, 2 hexes); 0.02 allows them.
  loose.hausdorff = 0.02;
  auto r = mesh_tet_mesh(m, "tube", loose, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  expect_valid(r.value(), r.value().input_volume);
  EXPECT_TRUE(r.value().boundary_stats.used) << r.value().boundary_stats.fallback;
  EXPECT_GT(r.value().boundary_stats.quads, 200u);             // measured: 269
  EXPECT_GE(r.value().mesh.block(CellType::Hex).size(), 60u);  // measured: 90 of 188 cells
  EXPECT_LE(r.value().boundary_stats.simplify_restarts, r.value().boundary_stats.simplify_bound);
}

}  // namespace
}  // namespace hexgap
