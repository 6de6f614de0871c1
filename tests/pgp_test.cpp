// PGP3D (algorithms/parameterization/pgp.h): an analytic box, exact grid-map
// transitions checked by brute force, the curl correction against an
// analytic map, and end to end runs checked by the validator.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "algorithms/boundary/restrict.h"
#include "algorithms/frame_field/frame_field.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/parameterization/frame_aligned.h"
#include "algorithms/parameterization/pgp.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "robust/cell_mesh_checks.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

using test::box_tets;
using test::expect_valid_with_volume_kept;

Vec3 rotated(Vec3 p) {
  // A fixed rotation (about a skew axis), to keep the box off the axes.
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec3 a = (1.0 / 3) * Vec3{1, 2, 2};
  return c * p + s * cross(a, p) + (1 - c) * dot(a, p) * a;
}

TEST(Pgp, BoxWithWholeCellsIsAllHexes) {
  for (bool rotate : {false, true})
    for (auto source : {MeshOptions::ParamSource::Pgp, MeshOptions::ParamSource::PgpNoCurl}) {
      SCOPED_TRACE(rotate);
      const int n = 4;
      TetMesh m = box_tets(n);
      if (rotate)
        for (Vec3& p : m.points) p = rotated(p);
      MeshOptions o = test::plain_options();
      o.param_source = source;
      o.hex_size = 1;
      auto run = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
      ASSERT_TRUE(run.ok()) << run.error_message();
      EXPECT_EQ(run.value().frame_stats.invalid_tets, 0u);
      EXPECT_EQ(run.value().mesh.block(CellType::Hex).size(), static_cast<std::size_t>(n * n * n));
      EXPECT_EQ(run.value().mesh.block(CellType::Tet).size(), 0u);
      expect_valid_with_volume_kept(run.value());
      EXPECT_NEAR(run.value().output_volume, n * n * n, 1e-9 * n * n * n);
    }
}

// Whole cells of a size the box does not divide: the fixed boundary phases
// make PGP fit 4 cells of 1 across a side of 4 for h = 1.1 (and 0.9).
TEST(Pgp, BoxFitsWholeCellsForAnOddSize) {
  TetMesh m = box_tets(8);
  for (Vec3& p : m.points) p = 0.5 * p;
  for (double h : {1.1, 0.9}) {
    SCOPED_TRACE(h);
    MeshOptions o = test::plain_options();
    o.param_source = MeshOptions::ParamSource::Pgp;
    o.hex_size = h;
    auto run = mesh_tet_mesh(m, "box", o, nullptr, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    EXPECT_EQ(run.value().mesh.block(CellType::Hex).size(), 64u);
    EXPECT_EQ(run.value().mesh.block(CellType::Tet).size(), 0u);
    expect_valid_with_volume_kept(run.value());
    EXPECT_NEAR(run.value().output_volume, 64, 1e-9 * 64);
  }
}

// The correction follows its map, not the frames: on a box of side 4 with
// the axis frames and a hex edge of 1, a map with cells of 0.8 makes PGP fit
// five whole cells a side (125 hexes); the frames alone fit four (64).
TEST(Pgp, CorrectionFollowsItsMapsCellSize) {
  TetMesh m = box_tets(8);
  for (Vec3& p : m.points) p = 0.5 * p;
  const FrameField field = compute_frame_field(m);
  const Parameterization guide = test::parameterization_of(m, [](Vec3 p) {
    return UVW{1.25 * p.x, 1.25 * p.y, 1.25 * p.z};
  });
  for (bool curl : {true, false}) {
    SCOPED_TRACE(curl);
    PgpOptions po;
    po.curl_correction = curl;
    po.guide = &guide;
    PgpStats st;
    const Parameterization p = pgp_parameterization(m, field, 1.0, po, &st);
    EXPECT_EQ(st.guided_axes_share, curl ? 1.0 : 0.0);
    auto run = mesh_tet_mesh(m, "box", test::plain_options(), &p, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    EXPECT_EQ(run.value().mesh.block(CellType::Hex).size(), curl ? 125u : 64u);
    EXPECT_EQ(run.value().mesh.block(CellType::Tet).size(), 0u);
    expect_valid_with_volume_kept(run.value());
  }
}

TetMesh part_tets() {
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::None;
  auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  EXPECT_TRUE(run.ok());
  return tet_mesh_from_cells(run.value().mesh);
}

// Across every face between two tets, the corner values of one side are an
// exact (tolerance 0) signed permutation plus integer shift of the other's:
// the phases are dyadic, so the later stages see exact grid maps.
TEST(Pgp, TransitionsAreExactGridMaps) {
  const TetMesh m = part_tets();
  const FrameField field = compute_frame_field(m);
  const auto nb = tet_face_neighbors(m);
  for (bool curl : {true, false}) {
    SCOPED_TRACE(curl);
    PgpOptions po;
    po.curl_correction = curl;
    PgpStats st;
    const Parameterization p = pgp_parameterization(m, field, 0.15, po, &st);
    std::size_t faces = 0, identity_faces = 0, grid_faces = 0;
    for (Index t = 0; t < static_cast<Index>(m.tets.size()); ++t)
      for (int f = 0; f < 4; ++f) {
        const Index n = nb[t][f];
        if (n == kNone || n < t) continue;
        int g = 0;
        const auto pairs = test::face_value_pairs(m, p, t, f, n, &g);
        bool identity = true;
        for (const auto& pr : pairs) identity = identity && pr.first == pr.second;
        const bool grid = test::is_grid_map(pairs, 0.0);
        if (p.facet_valid[t][f] && p.facet_valid[n][g]) {
          EXPECT_TRUE(grid) << "tets " << t << " and " << n;
        }
        ++faces;
        identity_faces += identity ? 1 : 0;
        grid_faces += grid ? 1 : 0;
      }
    // Faces left cut (a phase slip, or a tet whose matchings do not
    // compose) are flagged invalid on both sides; every other face is an
    // exact grid map, most of them the identity.
    EXPECT_GE(grid_faces + st.cut_faces, faces);
    EXPECT_GT(identity_faces, faces * 3 / 4);
    if (curl)
      EXPECT_GT(st.guided_axes_share, 0.5);  // most axes follow the integer-grid map
    else
      EXPECT_EQ(st.curl_rms_after, st.curl_rms_before);
    EXPECT_GT(st.fixed_phases, 0u);
    EXPECT_LT(st.invalid_tets, m.tets.size() / 2);
  }
}

TEST(Pgp, CurvedPartEndToEndIsValid) {
  for (auto source : {MeshOptions::ParamSource::Pgp, MeshOptions::ParamSource::PgpNoCurl}) {
    MeshOptions o = test::plain_options();
    o.param_source = source;
    o.hex_size = test::coarse_hex_size(make_block_with_hole().points);
    auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    expect_valid_with_volume_kept(run.value());
    EXPECT_GT(run.value().mesh.block(CellType::Hex).size(), 0u);
    EXPECT_EQ(run.value().frame_stats.method, source == MeshOptions::ParamSource::Pgp ? "pgp" : "pgp-nocurl");
  }
}

// Frames nobody chose: random rotations per vertex, some axes scaled to
// zero or NaN. Whatever PGP makes of them, the pipeline's output is valid
// and keeps the volume (the guarantee does not depend on the field).
TEST(Pgp, RandomFramesStillGiveValidMeshes) {
  const TetMesh m = part_tets();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(0, 1);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE(trial);
    FrameField field = compute_frame_field(m);
    for (Frame& f : field.vertex_frames) {
      if (unit(rng) > 0.3) continue;
      const double a = angle(rng), b = angle(rng), c = angle(rng);
      const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
                   sc = std::sin(c);
      f = Frame{Vec3{ca * cb, sa * cb, -sb}, Vec3{ca * sb * sc - sa * cc, sa * sb * sc + ca * cc, cb * sc},
                Vec3{ca * sb * cc + sa * sc, sa * sb * cc - ca * sc, cb * cc}};
      if (trial == 2 && unit(rng) < 0.1) f[0] = Vec3{std::nan(""), 0, 0};
      if (trial == 2 && unit(rng) < 0.1) f[1] = Vec3{0, 0, 0};
    }
    PgpOptions po;
    po.curl_correction = trial != 1;
    const Parameterization p = pgp_parameterization(m, field, 0.2, po);
    MeshOptions o = test::plain_options();
    auto run = mesh_tet_mesh(m, "part", o, &p, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    expect_valid_with_volume_kept(run.value());
  }
}

}  // namespace
}  // namespace hexgap
