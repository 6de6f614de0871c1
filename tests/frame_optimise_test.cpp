// L-BFGS on the frames (frame_optimise.h) and the closed form it stands on:
// the coefficients against the quadrature, their rotation Jacobian against
// central differences, an analytic optimum (frames between two fixed ones
// turn evenly), the constraints kept, the same result on one and two threads,
// and the field's energy against the sweeps' on a real part.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/frame_field/frame_optimise.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "tests/pipeline_expect.h"
#include "tests/test_util.h"

namespace hexgap {
namespace {

Vec3 rotated(Vec3 v, Vec3 w) {
  const double t = norm(w);
  if (t == 0) return v;
  const Vec3 k = (1 / t) * w;
  return std::cos(t) * v + std::sin(t) * cross(k, v) + ((1 - std::cos(t)) * dot(k, v)) * k;
}

Frame rotated(const Frame& f, Vec3 w) { return {rotated(f[0], w), rotated(f[1], w), rotated(f[2], w)}; }

const Frame kIdentity{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

Frame random_frame(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3 w{u(rng), u(rng), u(rng)};
  w = (max_angle * u(rng) / std::max(norm(w), 1e-12)) * w;
  return rotated(kIdentity, w);
}

double sh_distance(const SH9& a, const SH9& b) {
  double s = 0;
  for (int k = 0; k < 9; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

TEST(FrameBasis, ClosedFormCoefficientsMatchTheQuadrature) {
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    const Frame f = random_frame(rng, M_PI);
    EXPECT_LT(sh_distance(sh_of_unit_frame(f), sh_of_frame(f)), 1e-12);
  }
}

TEST(FrameBasis, RotationJacobianMatchesCentralDifferences) {
  std::mt19937 rng(11);
  const double eps = 1e-6;
  for (int i = 0; i < 20; ++i) {
    const Frame f = random_frame(rng, M_PI);
    std::array<SH9, 3> jac{};
    sh_of_unit_frame(f, &jac);
    for (int c = 0; c < 3; ++c) {
      Vec3 w{0, 0, 0};
      (c == 0 ? w.x : c == 1 ? w.y : w.z) = eps;
      const SH9 plus = sh_of_unit_frame(rotated(f, w)), minus = sh_of_unit_frame(rotated(f, -1.0 * w));
      for (int k = 0; k < 9; ++k) EXPECT_NEAR(jac[c][k], (plus[k] - minus[k]) / (2 * eps), 1e-7);
    }
  }
}

// A path 0 - 1 - ... - n+1 whose ends are fixed at the identity and at the
// rotation by theta about z: the smoothest frames in between turn about z by
// theta / (n + 1) per edge (every edge's angle equal, the energy convex in
// each below 22.5 degrees).
TEST(FrameOptimise, FramesBetweenTwoFixedOnesTurnEvenly) {
  const int n = 6;
  const double theta = 30 * M_PI / 180;
  FrameOptimiseProblem p;
  p.neighbours.resize(n + 2);
  for (int v = 0; v + 1 < n + 2; ++v) {
    p.neighbours[v].push_back(v + 1);
    p.neighbours[v + 1].push_back(v);
  }
  p.freedom.assign(n + 2, FrameFreedom::Free);
  p.freedom[0] = p.freedom[n + 1] = FrameFreedom::Fixed;
  p.axis.assign(n + 2, Vec3{0, 0, 0});
  std::vector<SH9> fixed(n + 2);
  fixed[0] = sh_of_frame(kIdentity);
  fixed[n + 1] = sh_of_frame(rotated(kIdentity, Vec3{0, 0, theta}));
  std::mt19937 rng(3);
  std::vector<Frame> frames(n + 2, kIdentity);
  for (int v = 1; v <= n; ++v) frames[v] = random_frame(rng, 0.1);  // tilted off z too
  const FrameOptimiseStats st = optimise_frames(p, fixed, frames, 5000, 1e-14);
  EXPECT_LT(st.energy_after, st.energy_before);
  for (int v = 1; v <= n; ++v) {
    const double expected = theta * v / (n + 1);
    EXPECT_NEAR(std::atan2(frames[v][0].y, frames[v][0].x), expected, 1e-4) << v;
    EXPECT_NEAR(frames[v][2].z, 1.0, 1e-7) << v;  // no tilt left
  }
}

// Random frames on a random graph: every AboutAxis vertex keeps an axis
// exactly along its direction, Fixed ones do not move, the energy does not
// rise, and one and two threads give the same frames.
TEST(FrameOptimise, KeepsItsConstraintsAndIsTheSameOnAnyThreadCount) {
  const std::size_t nv = 3000;
  std::mt19937 rng(5);
  FrameOptimiseProblem p;
  p.neighbours.resize(nv);
  std::uniform_int_distribution<std::size_t> pick(0, nv - 1);
  for (std::size_t v = 1; v < nv; ++v) {  // a random tree plus random chords
    const std::size_t u = pick(rng) % v;
    p.neighbours[v].push_back(static_cast<Index>(u));
    p.neighbours[u].push_back(static_cast<Index>(v));
  }
  for (int e = 0; e < 3000; ++e) {
    const std::size_t a = pick(rng), b = pick(rng);
    if (a == b) continue;
    p.neighbours[a].push_back(static_cast<Index>(b));
    p.neighbours[b].push_back(static_cast<Index>(a));
  }
  p.freedom.resize(nv);
  p.axis.assign(nv, Vec3{0, 0, 0});
  std::vector<Frame> start(nv);
  std::vector<SH9> fixed(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    start[v] = random_frame(rng, 0.6);
    p.freedom[v] = v % 5 == 0 ? FrameFreedom::Fixed : v % 5 == 1 ? FrameFreedom::AboutAxis : FrameFreedom::Free;
    if (p.freedom[v] == FrameFreedom::AboutAxis) p.axis[v] = start[v][1];
    fixed[v] = sh_of_frame(start[v]);
  }
  std::vector<std::vector<Frame>> results;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<Frame> frames = start;
    const FrameOptimiseStats st = optimise_frames(p, fixed, frames, 200, 1e-9);
    EXPECT_LT(st.energy_after, st.energy_before);
    EXPECT_GT(st.iterations, 0u);
    results.push_back(frames);
  }
  for (std::size_t v = 0; v < nv; ++v) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(results[0][v][k].x, results[1][v][k].x);
      EXPECT_EQ(results[0][v][k].y, results[1][v][k].y);
      EXPECT_EQ(results[0][v][k].z, results[1][v][k].z);
    }
    const Frame& f = results[0][v];
    if (p.freedom[v] == FrameFreedom::Fixed) {
      EXPECT_EQ(f[0].x, start[v][0].x);
    }
    if (p.freedom[v] == FrameFreedom::AboutAxis) {
      double best = 0;
      for (const Vec3& a : f) best = std::max(best, std::fabs(dot(a, p.axis[v])));
      EXPECT_NEAR(best, 1.0, 1e-12);
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(norm(f[k]), 1.0, 1e-12);
    EXPECT_NEAR(dot(cross(f[0], f[1]), f[2]), 1.0, 1e-12);
  }
}

// On the built-in part, L-BFGS ends below the projected field and below the
// sweeps, and the boundary constraints still hold.
TEST(FrameField, LbfgsEndsBelowTheSweeps) {
  MeshOptions o = test::plain_options();
  o.param_source = MeshOptions::ParamSource::None;
  auto run = mesh_surface(make_block_with_hole(), "part", o, nullptr);
  ASSERT_TRUE(run.ok());
  const TetMesh m = tet_mesh_from_cells(run.value().mesh);
  FrameFieldOptions linear, sweeps, lbfgs;
  sweeps.nonlinear = true;
  lbfgs.lbfgs_iterations = 1000;
  const FrameField a = compute_frame_field(m, linear), b = compute_frame_field(m, sweeps),
                   c = compute_frame_field(m, lbfgs);
  EXPECT_GT(c.lbfgs_iterations_done, 0u);
  EXPECT_LT(c.energy, a.energy);
  EXPECT_LE(c.energy, b.energy);
  EXPECT_LE(c.relaxed_energy, c.energy);
  EXPECT_EQ(c.feature_vertices, a.feature_vertices);
}

}  // namespace
}  // namespace hexgap
