// §4-§6 from a given parameterization: analytic cases with exact expected
// counts, and perturbed parameterizations that must still give valid meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/pipeline/mesh_pipeline.h"
#include "robust/cell_mesh_checks.h"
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
  EXPECT_NEAR(r.output_volume, volume, 1e-9 * volume);
  EXPECT_LE(std::fabs(v.total_volume - volume), r.interface_warp_volume + 1e-9 * volume);
}

TEST(HexPipeline, AxisAlignedBoxGivesEveryInteriorCell) {
  const int n = 5;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m);
  auto r = mesh_tet_mesh(m, "box", MeshOptions{}, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  // Hexes touching the boundary are dropped (no quad boundary yet): (n-2)^3.
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  expect_valid(r.value(), n * n * n);
  EXPECT_EQ(r.value().hybrid_interfaces, 54u);  // the 3x3x3 block's faces
}

TEST(HexPipeline, ConformingPyramidsRemoveEveryHybridInterface) {
  const int n = 5;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m);
  MeshOptions o;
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
  auto r = mesh_tet_mesh(m, "flipped", MeshOptions{}, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  expect_valid(r.value(), n * n * n);
  bool flipped = false, reordered = false;
  for (const auto& note : r.value().notes) {
    flipped = flipped || note.find("all were flipped") != std::string::npos;
    reordered = reordered || note.find("re-ordered") != std::string::npos;
  }
  EXPECT_TRUE(flipped);
  EXPECT_TRUE(reordered);
}

TEST(HexPipeline, HalfCellShiftGivesTheShiftedLattice) {
  const int n = 4;
  TetMesh m = box_tets(n);
  Parameterization p = identity(m, 1.0, {0.5, 0.5, 0.5});  // integer points at half-integers of the box
  auto r = mesh_tet_mesh(m, "box", MeshOptions{}, &p, nullptr);
  ASSERT_TRUE(r.ok()) << r.error_message();
  // Lattice points at 0.5 .. 3.5: 4 per axis, 3 cells per axis, none touching the boundary.
  EXPECT_EQ(r.value().mesh.block(CellType::Hex).size(), 27u);
  expect_valid(r.value(), n * n * n);
}

TEST(HexPipeline, RotatedParameterizationGivesValidHexesInside) {
  const int n = 6;
  TetMesh m = box_tets(n);
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  Parameterization p =
      test::parameterization_of(m, [&](Vec3 x) { return UVW{c * x.x - s * x.y + 0.1, s * x.x + c * x.y + 0.2, x.z + 0.3}; });
  auto r = mesh_tet_mesh(m, "rotated", MeshOptions{}, &p, nullptr);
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
    std::normal_distribution<double> noise(0.0, 0.05 * trial);
    std::uniform_int_distribution<std::size_t> pick(0, p.size() - 1);
    for (auto& c : p.corners)
      for (auto& q : c)
        for (double& x : q) x += noise(rng);
    for (int k = 0; k < 10; ++k) {
      auto& c = p.corners[pick(rng)];
      switch (k % 5) {
        case 0: c[0][0] = std::nan(""); break;
        case 1: std::swap(c[0], c[1]); break;                  // inverted tet
        case 2: for (auto& q : c) for (double& x : q) x = std::round(x); break;  // snapped exactly
        case 3: c[2][1] = 1e300; break;
        default: p.facet_valid[pick(rng)][k % 4] = 0;
      }
    }
    auto r = mesh_tet_mesh(m, "perturbed", MeshOptions{}, &p, nullptr);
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
    MeshOptions o;
    o.conforming = trial % 2 == 1;  // every other trial with pyramids
    auto r = mesh_tet_mesh(m, "noisy", o, &p, nullptr);
    ASSERT_TRUE(r.ok()) << r.error_message();
    expect_valid(r.value(), n * n * n);
    total_hexes += r.value().mesh.block(CellType::Hex).size();

  }
  EXPECT_GT(total_hexes, 64u);
}

}  // namespace
}  // namespace hexgap
