// Shared group: every model of ../shared/data/models. Surfaces go through the
// exact input checks and TetGen (every tet positive, boundary = input, volume
// equal to the surface's within 1e-9 relative); tet meshes are read with their
// feature tags and checked; the deliberately cracked mesh is rejected.
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>

#include "algorithms/fill/tetgen_fill.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "kernel/exact_volume.h"
#include "kernel/predicates.h"
#include "kernel/quality.h"
#include "robust/cell_mesh_checks.h"
#include "robust/hausdorff.h"
#include "robust/reference/cgal_self_intersections.h"
#include "robust/self_intersection.h"
#include "robust/surface_checks.h"
#include "robust/surface_topology.h"
#include "robust/tet_mesh_checks.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

namespace hexgap {
namespace {

std::vector<std::string> models_with(const std::string& dir, bool surfaces) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string name = e->d_name, path = dir + "/" + name;
      if (surfaces ? io::is_surface_format(path) : io::is_volume_format(path)) out.push_back(name);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SharedModels, EverySurfaceIsTetrahedralizedExactly) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto names = models_with(dir, true);
  ASSERT_GE(names.size(), 10u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    auto s = io::read_surface(dir + "/" + name);
    ASSERT_TRUE(s.ok()) << s.error_message();
    PolySurface surface = std::move(s).value();
    auto check = check_and_normalise_surface(surface, name);
    ASSERT_TRUE(check.ok()) << check.error_message();
    const double volume = enclosed_volume(surface.points, triangulate(surface));
    BoundingBox box;
    for (const Vec3& p : surface.points) box.add(p);
    TetgenOptions o;
    o.max_edge = box.diagonal() / 25;
    auto tg = tetrahedralize_surface(surface, o);
    ASSERT_TRUE(tg.ok()) << tg.error_message();
    TetMesh m = tg.value().mesh;
    for (const auto& t : m.tets)
      ASSERT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
    auto tc = check_and_normalise_tet_mesh(m, name);
    ASSERT_TRUE(tc.ok()) << tc.error_message();
    EXPECT_EQ(tc.value().boundary_triangles, surface.facets.size());
    EXPECT_NEAR(tet_mesh_volume(m) / volume, 1.0, 1e-9);
  }
}

TEST(SharedModels, EveryTetMeshIsReadWithTagsAndChecked) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto names = models_with(dir, false);
  ASSERT_GE(names.size(), 10u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    auto r = io::read_tet_mesh(dir + "/" + name);
    ASSERT_TRUE(r.ok()) << r.error_message();
    TetMesh m = std::move(r).value();
    const bool hexme_vtk = name.rfind("hexme_", 0) == 0 && io::extension_of(name) == ".vtk";
    if (hexme_vtk) {
      // gmsh's HexMe exports tag CAD surfaces, curves and corners.
      EXPECT_FALSE(m.tags.triangles.empty());
      EXPECT_FALSE(m.tags.edges.empty());
      EXPECT_FALSE(m.tags.corners.empty());
      EXPECT_GT(*std::min_element(m.tags.triangle_refs.begin(), m.tags.triangle_refs.end()), 0);
    }
    auto c = check_and_normalise_tet_mesh(m, name);
    if (name.rfind("defect_", 0) == 0) {
      ASSERT_FALSE(c.ok()) << "the cracked mesh was accepted";
      EXPECT_NE(c.error().message.find("identical coordinates"), std::string::npos) << c.error().message;
    } else {
      ASSERT_TRUE(c.ok()) << c.error_message();
      EXPECT_GT(tet_mesh_volume(m), 0);
    }
  }
}

// Every shared model: surfaces as given, tet meshes by their boundary, intact
// and with random vertex moves; hexgap's pairs equal CGAL's exactly. CGAL's
// Surface_mesh needs a manifold surface: a model whose boundary is not one
// (the cracked defect file) is compared with the brute force instead.
TEST(SelfIntersection, EverySharedModelAgreesWithCgal) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  std::size_t models = 0, intersecting = 0;
  for (bool surfaces : {true, false})
    for (const std::string& name : models_with(dir, surfaces)) {
      SCOPED_TRACE(name);
      PolySurface base;
      if (surfaces) {
        auto r = io::read_surface(dir + "/" + name);
        ASSERT_TRUE(r.ok()) << r.error_message();
        base = std::move(r).value();
      } else {
        auto r = io::read_tet_mesh(dir + "/" + name);
        ASSERT_TRUE(r.ok()) << r.error_message();
        base = test::boundary_surface(r.value());
      }
      ++models;
      if (!analyse_surface_topology(base, 0).manifold()) {
        EXPECT_EQ(name.rfind("defect_", 0), 0u) << "only the defect file is expected to be non-manifold";
        EXPECT_EQ(intersecting_facet_pairs(base), intersecting_facet_pairs_brute_force(base));
        continue;
      }
      EXPECT_EQ(test::pairs_only(intersecting_facet_pairs(base)), reference::cgal_intersecting_facet_pairs(base));
      for (unsigned seed = 1; seed <= 2; ++seed) {
        PolySurface s = test::perturbed(base, seed, 200, 0.01);
        auto ours = test::pairs_only(intersecting_facet_pairs(s));
        EXPECT_EQ(ours, reference::cgal_intersecting_facet_pairs(s)) << seed;
        intersecting += ours.size();
      }
    }
  EXPECT_GE(models, 25u);
  EXPECT_GT(intersecting, 1000u);  // the moves really create intersections
}

// The real, imperfect PGP parameterizations of shared/data/params, meshed
// with the command line's defaults (recombined fill, push): every output
// valid (exact validator, hybrid interfaces allowed), its boundary re-proven
// within the Hausdorff bound, and at least what the reference implementation
// made of the same map (its README: notch 90.9% of the volume in hexes with
// quads on the boundary, hand 10.8%, octopus 0% with 1.2% of the volume lost).
// The notch's quads cross the map's seams: 44% of its interior faces carry a
// grid map other than the identity.
TEST(SharedParams, PgpParameterizationsMeshAtLeastAsTheReferenceDoes) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  const std::string params = dir + "/../params";
  struct Case {
    const char* name;
    double min_hex_share;        // the reference's share of the volume in hexes
    double min_quad_area_share;  // of the output boundary's area in quads (the floor for the notch)
  };
  for (const Case& c :
       {Case{"hexme_s07u_notch", 0.909, 0.85}, Case{"hand_tet", 0.108, 0.0}, Case{"octopus_low_tet", 0.0, 0.0}}) {
    SCOPED_TRACE(c.name);
    const std::string tmp = test::temp_dir();
    for (const char* ext : {".mesh", ".uvw.txt"}) {
      std::string cmd =
          std::string("xz -dc '") + params + "/" + c.name + "_pgp" + ext + ".xz' > '" + tmp + "/m" + ext + "'";
      ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
    auto tets = io::read_tet_mesh(tmp + "/m.mesh");
    ASSERT_TRUE(tets.ok()) << tets.error_message();
    auto p = io::read_parameterization(tmp + "/m.uvw.txt", static_cast<long long>(tets.value().tets.size()));
    ASSERT_TRUE(p.ok()) << p.error_message();
    const MeshOptions o;  // the command line's defaults
    auto run = mesh_tet_mesh(tets.value(), c.name, o, &p.value(), nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    const MeshRun& r = run.value();
    ValidationOptions vo;
    vo.allow_hybrid = true;
    CellMeshValidation v = validate_cell_mesh(r.mesh, vo);
    for (const auto& chk : v.checks)
      EXPECT_TRUE(chk.passed) << chk.id << ": " << (chk.examples.empty() ? "" : chk.examples[0]);
    // The cells fill the output's boundary; that boundary is the input's or
    // certified within the Hausdorff bound of it (re-proven here).
    EXPECT_NEAR(r.output_volume / r.boundary_volume, 1.0, 1e-9);
    PolySurface input;
    input.points = tets.value().points;
    for (const auto& t : tet_boundary_triangles(tets.value()))
      input.facets.push_back(Facet::triangle(t[0], t[1], t[2]));
    if (r.boundary_stats.used) {
      EXPECT_TRUE(certify_hausdorff(v.boundary, input, r.hausdorff_used).certified);
      EXPECT_NEAR(r.boundary_volume / r.input_volume, 1.0, 1e-2);
    } else {
      EXPECT_NEAR(r.output_volume / r.input_volume, 1.0, 1e-9);
    }
    EXPECT_GE(test::hex_volume_share(v), c.min_hex_share);
    EXPECT_GE(v.boundary_quad_area_share(), c.min_quad_area_share);
    if (c.min_quad_area_share > 0) {
      EXPECT_TRUE(r.boundary_stats.used) << r.boundary_stats.fallback;
      EXPECT_GT(r.transitions.translation + r.transitions.rotation, r.transitions.identity / 2);
    }
  }
}

// The frame-field pipeline end to end on a feature-tagged HexMe model: its
// CAD curves are followed (tagged feature vertices), the output is valid, and
// most of the volume is in hexes (measured 2026-12-12: 86.4% with the quad-dominant boundary).
TEST(SharedFrameField, TaggedHexMeNotchMeshesEndToEnd) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto tets = io::read_tet_mesh(dir + "/hexme_s07c_notch.vtk");
  ASSERT_TRUE(tets.ok()) << tets.error_message();
  ASSERT_FALSE(tets.value().tags.edges.empty());
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::FrameField;
  o.hex_size = test::coarse_hex_size(tets.value().points);
  auto run = mesh_tet_mesh(tets.value(), "notch", o, nullptr, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  EXPECT_GT(run.value().frame_stats.tagged_feature_vertices + run.value().frame_stats.feature_vertices, 0u);
  const CellMeshValidation v = test::expect_valid_with_volume_kept(run.value());
  EXPECT_GE(test::hex_volume_share(v), 0.5);
  // Its tagged CAD curves (18) are mostly followed by hex edges (measured
  // 10 curves, 79% of the length); the measure's own box test is exact.
  const FeatureAlignment& f = run.value().feature_alignment;
  EXPECT_TRUE(f.tagged);
  EXPECT_GE(f.curves, 10u);
  EXPECT_GE(f.length_followed, 0.5 * f.length);
}

// The frame-field pipeline on fandisk with a hex edge of 3% of the diagonal
// (the former default): valid, and most of the volume in hexes. Measured 2026-12-13:
// 67.7% (57.6% when section 4 kept one sheet per key); the bound leaves
// room for small changes of the field.
TEST(SharedFrameField, FandiskMeshesEndToEndWithMostVolumeInHexes) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto s = io::read_surface(dir + "/fandisk.off");
  ASSERT_TRUE(s.ok()) << s.error_message();
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::FrameField;
  o.hex_size = test::coarse_hex_size(s.value().points);
  auto run = mesh_surface(s.value(), "fandisk", o, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  const CellMeshValidation v = test::expect_valid_with_volume_kept(run.value());
  EXPECT_GE(test::hex_volume_share(v), 0.6);
}

// §6.1 on the CAD-like shared models: the void recombined, the output
// valid with its volume, more of it in hexes than the TetGen fill gives
// (measured 2026-12-13: fandisk 67.8% -> 73.6%, the notch 88.3% -> 93.1%),
// and the recombined hexes are those with ref 3.
TEST(SharedRecombine, FandiskAndTheNotchGainHexesAndStayValid) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::FrameField;
  o.fill = MeshOptions::Fill::Recombine;
  auto check = [&](const Result<MeshRun>& run, double at_least) {
    ASSERT_TRUE(run.ok()) << run.error_message();
    const MeshRun& r = run.value();
    const CellMeshValidation v = test::expect_valid_with_volume_kept(r);
    EXPECT_GE(test::hex_volume_share(v), at_least);
    EXPECT_GT(r.recombination.hexes, 0u);
    EXPECT_EQ(r.recombination.lattice_points_used, r.recombination.lattice_points);  // none leaked out of the void
    EXPECT_EQ(test::recombined_hex_count(r.mesh), r.recombination.hexes);
  };
  auto s = io::read_surface(dir + "/fandisk.off");
  ASSERT_TRUE(s.ok()) << s.error_message();
  // The paper's 75.5% for fandisk (CubeCover, TetGen fill); measured 76.7%
  // at 3% of the diagonal.
  o.hex_size = test::coarse_hex_size(s.value().points);
  check(mesh_surface(s.value(), "fandisk", o, nullptr), 0.75);
  auto tets = io::read_tet_mesh(dir + "/hexme_s07c_notch.vtk");
  ASSERT_TRUE(tets.ok()) << tets.error_message();
  const double fandisk_size = o.hex_size;
  o.hex_size = test::coarse_hex_size(tets.value().points);
  check(mesh_tet_mesh(tets.value(), "notch", o, nullptr, nullptr), 0.90);
  o.hex_size = fandisk_size;
  // With --conforming the recombined hexes get pyramids too (measured 76.3%,
  // 68 recombined hexes kept); a hybrid quad is left only without a safe pyramid.
  o.conforming = true;
  auto conforming = mesh_surface(s.value(), "fandisk", o, nullptr);
  check(conforming, 0.74);
  ASSERT_TRUE(conforming.ok());
  EXPECT_LE(conforming.value().hybrid_interfaces, 10u);
}

// The global-frame map (one frame, the boundary's): no seam and no singular
// edge, so it beats the frame field (measured 2026-12-13 at 3%: fandisk with
// 30-degree patches on integers 82.9% against 76.7%; with 35-degree patches
// inset by a quarter cell, fertility 53.7% against 20.7% and bone 59.0%
// against 20.9%), stays valid, and every hex has its corners' scaled
// Jacobians >= 0.5 (kernel/quality.h's measure, the validator's).
TEST(SharedGlobalFrame, FandiskFertilityAndBoneBeatTheFrameField) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::Global;
  o.fill = MeshOptions::Fill::Recombine;
  // With the push (the default); measured: fandisk 84.4%, fertility 60.0%,
  // bone 69.9% (without it: 82.9, 53.7, 59.0%).
  for (const auto& [name, angle, inset, at_least] :
       {std::tuple{"fandisk.off", 30.0, 0.0, 0.82}, std::tuple{"fertility.off", 35.0, 0.25, 0.56},
        std::tuple{"bone.obj", 35.0, 0.25, 0.64}}) {
    SCOPED_TRACE(name);
    auto s = io::read_surface(dir + "/" + name);
    ASSERT_TRUE(s.ok()) << s.error_message();
    o.patch_angle_degrees = angle;
    o.patch_inset = inset;
    o.hex_size = test::coarse_hex_size(s.value().points);
    auto run = mesh_surface(s.value(), name, o, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    EXPECT_EQ(run.value().frame_stats.singular_edges, 0u);
    EXPECT_GT(run.value().hex_stats.pushed_points, 0u);
    const CellMeshValidation v = test::expect_valid_with_volume_kept(run.value());
    EXPECT_GE(test::hex_volume_share(v), at_least);
    // The hex quality: every kept hex at least 0.5, the median at
    // least 0.95 (the push's budget keeps 60% of the hexes at 0.95 or more).
    const CellMesh& m = run.value().mesh;
    std::vector<double> sj;
    for (std::size_t i = 0; i < m.block(CellType::Hex).size(); ++i) sj.push_back(scaled_jacobian(m, CellType::Hex, i));
    ASSERT_FALSE(sj.empty());
    std::sort(sj.begin(), sj.end());
    EXPECT_GE(sj.front(), 0.5);
    EXPECT_GE(sj[sj.size() / 2], 0.95);
  }
}

// --param global with boundary patches within `angle` degrees of an axis,
// `inset` cells beyond their integers.
MeshOptions global_frame_options(double angle, double inset) {
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::Global;
  o.patch_angle_degrees = angle;
  o.patch_inset = inset;
  return o;
}

// The push on the bone at 3%: more of the volume in hexes than without it,
// the volume kept, and the output's boundary still the input's (no boundary
// quad, only hybrid ones).
TEST(SharedGlobalFrame, ThePushFillsPartOfTheLayerTheInsetLeaves) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto s = io::read_surface(dir + "/bone.obj");
  ASSERT_TRUE(s.ok()) << s.error_message();
  MeshOptions o = global_frame_options(40, 0.25);
  o.hex_size = test::coarse_hex_size(s.value().points);
  o.push_min_scaled_jacobian = std::nan("");
  auto plain = mesh_surface(s.value(), "bone", o, nullptr);
  o.push_min_scaled_jacobian = 0.95;
  auto pushed = mesh_surface(s.value(), "bone", o, nullptr);
  ASSERT_TRUE(plain.ok() && pushed.ok());
  const CellMeshValidation a = test::expect_valid_with_volume_kept(plain.value());
  const CellMeshValidation b = test::expect_valid_with_volume_kept(pushed.value());
  EXPECT_EQ(pushed.value().hex_stats.push_retracted, false);
  // Measured: 60.9% -> 70.4%.
  EXPECT_GE(test::hex_volume_share(b), test::hex_volume_share(a) + 0.04);
  for (int ref : pushed.value().mesh.quad_refs) EXPECT_EQ(ref, kHybridInterfaceRef);
}

// HexMe i14c with its kept map (global frame, 35 degrees, inset 0.25): on
// its pushed void TetGen once numbered some tets region 0, touching no
// input facet, and the fill failed (the push given up: 82.0%).
// With the regions found from the facets the fill succeeds after the push
// (measured 89.6%).
TEST(SharedGlobalFrame, HexMeI14cFillsAfterThePush) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto tets = io::read_tet_mesh(dir + "/hexme_i14c_s7.vtk");
  ASSERT_TRUE(tets.ok()) << tets.error_message();
  MeshOptions o = global_frame_options(35, 0.25);
  o.hex_size = test::coarse_hex_size(tets.value().points);
  o.fill = MeshOptions::Fill::Recombine;
  auto run = mesh_tet_mesh(tets.value(), "i14c", o, nullptr, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  EXPECT_FALSE(run.value().hex_stats.push_retracted);
  EXPECT_GT(run.value().hex_stats.pushed_points, 0u);
  EXPECT_GE(test::hex_volume_share(test::expect_valid_with_volume_kept(run.value())), 0.88);
}

// HexMe i01c at the default hex edge with the global frame (30 degrees)
// and the Hausdorff bound at 0.1% of the diagonal (the default's floor): the
// fill's tets flat to rounding against extracted hexes send those hexes back
// to the void (measured: 23 hexes given back, no flat tet left, 92.7% of the
// volume in hexes). Oracle: the validator's shape measure on the output.
TEST(SharedFill, FlatTetsAtHexCornersGiveTheirHexesBack) {
  HEXGAP_SHARED_MODELS_OR_SKIP(dir);
  auto tets = io::read_tet_mesh(dir + "/hexme_i01c_m1.vtk");
  ASSERT_TRUE(tets.ok()) << tets.error_message();
  MeshOptions o = global_frame_options(30, 0);
  o.fill = MeshOptions::Fill::Recombine;
  BoundingBox box;
  for (const Vec3& p : tets.value().points) box.add(p);
  o.hausdorff = kDefaultHausdorff * box.diagonal();
  auto run = mesh_tet_mesh(tets.value(), "i01c", o, nullptr, nullptr);
  ASSERT_TRUE(run.ok()) << run.error_message();
  EXPECT_GT(run.value().hex_stats.dropped_for_flat_tets, 0u);
  const CellMesh& m = run.value().mesh;
  std::size_t flat = 0;
  for (std::size_t t = 0; t < m.block(CellType::Tet).size(); ++t) flat += scaled_jacobian(m, CellType::Tet, t) < 1e-6;
  const double share = test::hex_volume_share(test::expect_valid_with_volume_kept(run.value()));
  std::printf("i01c: %zu hexes given back, %zu flat tets left, %.1f%% of the volume in hexes\n",
              run.value().hex_stats.dropped_for_flat_tets, flat, 100 * share);
  EXPECT_LE(flat, 2u);
  EXPECT_GE(share, 0.90);
}

}  // namespace
}  // namespace hexgap
