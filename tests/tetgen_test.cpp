// algorithms/tetrahedralize and robust/contained_process: TetGen on the
// built-in part (oracle: analytic volume, exact positivity, the boundary equal
// to the input), and containment of crashes, hangs and memory blow-ups.
#include <sys/mman.h>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <unordered_set>

#include "algorithms/models/builtin_part.h"
#include "algorithms/tetrahedralize/tetgen_contained.h"
#include "kernel/exact_volume.h"
#include "kernel/face_key.h"
#include "kernel/predicates.h"
#include "robust/surface_checks.h"
#include "robust/tet_mesh_checks.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

TEST(BuiltinPart, IsAValidSolidWithTheAnalyticVolume) {
  BlockWithHole params;
  PolySurface s = make_block_with_hole(params);
  auto r = check_and_normalise_surface(s, "builtin");
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_FALSE(r.value().reoriented);
  EXPECT_EQ(r.value().euler_characteristic, 0);  // genus 1: the through hole
  EXPECT_NEAR(enclosed_volume(s.points, triangulate(s)), block_with_hole_volume(params), 1e-12);
}

TEST(Tetgen, BuiltinPartIsTetrahedralizedExactlyWithinItsBoundary) {
  BlockWithHole params;
  PolySurface s = make_block_with_hole(params);
  TetgenOptions o;
  o.max_edge = 0.3;
  auto r = tetrahedralize_surface(s, o);
  ASSERT_TRUE(r.ok()) << r.error_message();
  TetMesh m = r.value().mesh;
  for (const auto& t : m.tets)
    ASSERT_EQ(orient3d(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), Sign::Positive);
  auto check = check_and_normalise_tet_mesh(m, "tetgen output");
  ASSERT_TRUE(check.ok()) << check.error_message();
  EXPECT_NEAR(tet_mesh_volume(m) / block_with_hole_volume(params), 1.0, 1e-9);
  // Boundary triangles = input triangles, as vertex sets.
  std::unordered_set<FaceKey, FaceKeyHash> input;
  for (const Facet& f : s.facets) input.insert(make_key(f.v, 3));
  auto boundary = tet_boundary_triangles(m);
  EXPECT_EQ(boundary.size(), s.facets.size());
  for (const auto& t : boundary) EXPECT_TRUE(input.count(make_key(t)));
  // Size control: a smaller edge gives more tets (the boundary stays fixed by -Y,
  // so only the interior refines).
  o.max_edge = 0.15;
  auto finer = tetrahedralize_surface(s, o);
  ASSERT_TRUE(finer.ok());
  EXPECT_GT(finer.value().mesh.tets.size(), 3 * m.tets.size() / 2);
}

TEST(Tetgen, ExtremeUnitsAreNormalisedExactly) {
  // The same part in units of 1e-200 and 1e200: TetGen sees a normalised copy
  // (power-of-two scaling, exact), the result comes back in the input's units.
  for (double unit : {std::ldexp(1.0, -660), std::ldexp(1.0, 660)}) {
    PolySurface s = make_block_with_hole(BlockWithHole{2.0, 1.25, 1.5, 0.6, 16});
    for (Vec3& p : s.points) p = unit * p;
    TetgenOptions o;
    o.max_edge = 0.5 * unit;
    auto r = tetrahedralize_surface(s, o);
    ASSERT_TRUE(r.ok()) << r.error_message();
    TetMesh m = r.value().mesh;
    EXPECT_TRUE(check_and_normalise_tet_mesh(m, "scaled").ok());
    EXPECT_GT(m.tets.size(), 100u);
  }
}

TEST(Tetgen, CavitiesInsideInnerShellsStayEmpty) {
  // A 3x3x3 cube with a 1x1x1 cube cavity (inner shell oriented inwards):
  // TetGen fills both regions; the material test keeps the 26 units of solid.
  PolySurface outer = test::unit_cube_quads(), inner = test::unit_cube_quads();
  PolySurface s = outer;
  for (Vec3& p : s.points) p = 3.0 * p;
  const Index base = static_cast<Index>(s.points.size());
  for (const Vec3& p : inner.points) s.points.push_back(p + Vec3{1, 1, 1});
  for (Facet f : inner.facets)
    s.facets.push_back(Facet::quad(f.v[3] + base, f.v[2] + base, f.v[1] + base, f.v[0] + base));
  TetgenOptions o;
  o.max_edge = 0.5;
  auto r = tetrahedralize_surface(s, o);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_NEAR(tet_mesh_volume(r.value().mesh), 26.0, 1e-12);
  // With the inner shell oriented outwards, the surface is inconsistent.
  PolySurface bad = outer;
  for (Vec3& p : bad.points) p = 3.0 * p;
  for (const Vec3& p : inner.points) bad.points.push_back(p + Vec3{1, 1, 1});
  for (Facet f : inner.facets)
    bad.facets.push_back(Facet::quad(f.v[0] + base, f.v[1] + base, f.v[2] + base, f.v[3] + base));
  // Closed, manifold, not self-intersecting, positive volume (27 + 1): the
  // local checks pass, but the region between the shells is inside the outer
  // shell and outside the inner one. The material test refuses it clearly.
  PolySurface copy = bad;
  ASSERT_TRUE(check_and_normalise_surface(copy, "nested").ok());
  auto both = tetrahedralize_surface(copy, o);
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message.find("does not bound a solid consistently"), std::string::npos)
      << both.error().message;
}

// The material test splits TetGen's tets by the input facets itself: a
// mesh of two cubes side by side (the 5-tet split of each, conforming on
// the shared face), given as one list of tets with meaningless region
// numbers, keeps exactly the cube the surface bounds. Oracle: the analytic volume and a hand count.
TEST(Tetgen, MaterialRegionsComeFromTheFacetsNotFromTetgenNumbers) {
  PolySurface cube = test::unit_cube_quads();
  TetMesh m;
  m.points = cube.points;
  for (const Vec3& p : cube.points) m.points.push_back(p + Vec3{1, 0, 0});  // the second cube, outside
  // Corners by (x, y, z) bits; the 5-tet split, each tet made positive.
  auto corner = [&](int base, int x, int y, int z) {
    // The second cube is the first mirrored in x = 1, so the two split the
    // shared face along the same diagonal.
    const Vec3 want{static_cast<double>(base ? 2 - x : x), static_cast<double>(y), static_cast<double>(z)};
    for (Index i = 0; i < static_cast<Index>(m.points.size()); ++i)
      if (same_coordinates(m.points[i], want)) return i;
    return kNone;
  };
  const int split[5][4][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                              {{1, 1, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}},
                              {{1, 0, 1}, {1, 0, 0}, {0, 0, 1}, {1, 1, 1}},
                              {{0, 1, 1}, {0, 0, 1}, {0, 1, 0}, {1, 1, 1}},
                              {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}};
  for (int base = 0; base < 2; ++base)
    for (const auto& t : split) {
      std::array<Index, 4> q{};
      for (int k = 0; k < 4; ++k) q[k] = corner(base, t[k][0], t[k][1], t[k][2]);
      if (orient3d(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]) == Sign::Negative)
        std::swap(q[0], q[1]);
      m.tets.push_back(q);
      m.tet_refs.push_back(base == 0 ? 0 : 7);  // TetGen's numbers: ignored
    }
  // The second cube shares the first one's face x = 1, which is a facet of
  // the surface: the cubes are two regions, and only the first is material.
  for (int refs : {0, 1}) {
    TetMesh copy = m;
    if (refs) std::fill(copy.tet_refs.begin(), copy.tet_refs.end(), 0);  // one number for both: still two regions
    auto kept = keep_material_regions(copy, cube);
    ASSERT_TRUE(kept.ok()) << kept.error_message();
    EXPECT_EQ(kept.value().tets.size(), 5u);
    EXPECT_NEAR(tet_mesh_volume(kept.value()), 1.0, 1e-15);
  }
  // A face of three tets (a tet listed twice) is an error, not a crash.
  TetMesh twice = m;
  twice.tets.push_back(m.tets[0]);
  twice.tet_refs.push_back(0);
  auto bad = keep_material_regions(twice, cube);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("more than two tets"), std::string::npos) << bad.error().message;
}

TEST(Tetgen, QuadSurfaceComesBackAsTwoTrianglesPerQuad) {
  PolySurface cube = test::unit_cube_quads();
  TetgenOptions o;
  o.max_edge = 0.5;
  auto r = tetrahedralize_surface(cube, o);
  ASSERT_TRUE(r.ok()) << r.error_message();
  EXPECT_EQ(tet_boundary_triangles(r.value().mesh).size(), 12u);
  EXPECT_NEAR(tet_mesh_volume(r.value().mesh), 1.0, 1e-12);
}

TEST(Containment, CrashingChildBecomesAnError) {
  ContainmentLimits lim;
  auto r = run_contained(
      [](std::string&) -> std::string {
        std::raise(SIGSEGV);
        return "";
      },
      lim, "test job");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("crashed (signal 11"), std::string::npos) << r.error().message;
  auto a = run_contained([](std::string&) -> std::string { std::abort(); }, lim, "test job");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("signal 6"), std::string::npos) << a.error().message;
}

// What a failing child prints (TetGen's assertion texts) never reaches the
// caller's terminal: the error message carries its last line instead.
TEST(Containment, ChildMessagesGoIntoTheErrorNotTheTerminal) {
  ContainmentLimits lim;
  testing::internal::CaptureStderr();
  auto r = run_contained(
      [](std::string&) -> std::string {
        std::fprintf(stdout, "some progress\n");
        std::fflush(stdout);
        std::fprintf(stderr, "tetgen.cxx:24475: Assertion `rd != 0' failed.\n");
        std::fflush(nullptr);
        std::abort();
      },
      lim, "test job");
  const std::string printed = testing::internal::GetCapturedStderr();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("signal 6"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("its last message: \"tetgen.cxx:24475: Assertion `rd != 0' failed.\""),
            std::string::npos)
      << r.error().message;
  EXPECT_EQ(printed, "");
  // A child that succeeds after printing returns its result alone.
  auto ok = run_contained(
      [](std::string& out) -> std::string {
        std::fprintf(stderr, "chatter\n");
        out = "result";
        return "";
      },
      lim, "test job");
  ASSERT_TRUE(ok.ok()) << ok.error_message();
  EXPECT_EQ(ok.value(), "result");
}

TEST(Containment, HangingChildIsStoppedAtTheTimeLimit) {
  ContainmentLimits lim;
  lim.seconds = 0.5;
  auto r = run_contained(
      [](std::string&) -> std::string {
        for (;;) {}
      },
      lim, "test job");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("time limit"), std::string::npos) << r.error().message;
}

// A child job that allocates and touches `bytes`, and returns one of them.
ContainedJob allocating(std::size_t bytes) {
  return [bytes](std::string& out) -> std::string {
    std::vector<char> block(bytes, 1);
    out.assign(1, block[12345]);
    return "";
  };
}

TEST(Containment, MemoryLimitTurnsABlowUpIntoAnError) {
  ContainmentLimits lim;
  lim.memory_bytes = 256ull << 20;
  auto r = run_contained(allocating(1ull << 30), lim, "test job");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("out of memory"), std::string::npos) << r.error().message;
}

// The limit counts from what the child inherits: a parent that has mapped
// more than the limit (a 10M-tet run holds 13 GB) must still leave its child
// the limit to allocate in.
TEST(Containment, MemoryLimitCountsFromTheParentsAddressSpace) {
  const std::size_t reserved = 1ull << 30;
  void* held = ::mmap(nullptr, reserved, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(held, MAP_FAILED);
  ContainmentLimits lim;
  lim.memory_bytes = 256ull << 20;
  auto within = run_contained(allocating(64ull << 20), lim, "test job");
  auto beyond = run_contained(allocating(512ull << 20), lim, "test job");
  ::munmap(held, reserved);
  ASSERT_TRUE(within.ok()) << within.error_message();
  EXPECT_EQ(within.value(), std::string(1, char(1)));
  ASSERT_FALSE(beyond.ok());
  EXPECT_NE(beyond.error().message.find("out of memory"), std::string::npos) << beyond.error().message;
}

TEST(Containment, LargeResultsArriveIntact) {
  ContainmentLimits lim;
  auto r = run_contained(
      [](std::string& out) -> std::string {
        out.resize(5 << 20);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<char>(i * 7);
        return "";
      },
      lim, "test job");
  ASSERT_TRUE(r.ok()) << r.error_message();
  ASSERT_EQ(r.value().size(), 5u << 20);
  EXPECT_EQ(r.value()[1234567], static_cast<char>(1234567 * 7));
}

TEST(Containment, TetgenOnASelfIntersectingSurfaceNeverCrashesTheCaller) {
  // Two overlapping cubes as one surface: invalid input that the exact checks
  // reject. Handed to TetGen anyway (bypassing the checks), it must come back
  // as a result or an Error, never as a crash of this process.
  PolySurface s = test::unit_cube_triangles();
  PolySurface b = test::unit_cube_triangles();
  Index base = static_cast<Index>(s.points.size());
  for (Vec3 p : b.points) s.points.push_back(p + Vec3{0.5, 0.25, 0.125});
  for (Facet f : b.facets) s.facets.push_back(Facet::triangle(f.v[0] + base, f.v[1] + base, f.v[2] + base));
  PolySurface copy = s;
  EXPECT_FALSE(check_and_normalise_surface(copy, "overlap").ok());
  ContainmentLimits lim;
  lim.seconds = 60;
  for (const char* sw : {"pYQ", "pQq1.2a0.001", "pYQd"}) {
    auto r = run_tetgen_contained(s, sw, lim);
    // Debian's TetGen 1.5 segfaults on this input with -pY (measured): the
    // crash must arrive here as an Error naming TetGen.
    ASSERT_FALSE(r.ok()) << "TetGen -" << sw << " accepted a self-intersecting surface";
    EXPECT_NE(r.error().message.find("TetGen (-"), std::string::npos) << r.error().message;
    RecordProperty(std::string("tetgen_") + sw, r.error().message);
  }
  // And the checked entry point refuses or verifies, never returns unchecked output.
  TetgenOptions o;
  auto checked = tetrahedralize_surface(s, o);
  if (checked.ok()) {
    TetMesh m = checked.value().mesh;
    EXPECT_FALSE(check_and_normalise_tet_mesh(m, "overlap").ok());
  }
}

}  // namespace
}  // namespace hexgap
