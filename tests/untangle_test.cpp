// L-BFGS (solvers/lbfgs.h) and the map's foldover-free refinement
// (parameterization/untangle.h), checked against analytic minima, central
// differences and exact orientation.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "algorithms/parameterization/param_measures.h"
#include "algorithms/parameterization/untangle.h"
#include "algorithms/solvers/lbfgs.h"
#include "kernel/predicates.h"
#include "tests/test_util.h"

using namespace hexgap;

namespace {

// A box of tets, its map's unknowns one per vertex and coordinate; boundary
// vertices constant. The map is the identity (hex edge 1, the axes as
// targets) until a test moves it.
struct BoxMap {
  TetMesh mesh;
  std::vector<std::array<Vec3, 4>> gradients;
  std::vector<double> volumes;
  std::vector<Frame> targets;
  std::vector<Index> unknown_of;  // per vertex: its first unknown (3 in a row), kNone on the boundary
  std::vector<double> x;
  std::vector<TetMapTerms> terms;
  MapUntangleProblem problem;  // reads `terms`: a BoxMap is never copied

  BoxMap(const BoxMap&) = delete;
  BoxMap& operator=(const BoxMap&) = delete;
  explicit BoxMap(int n) : mesh(test::box_tets(n)) {
    const std::size_t nt = mesh.tets.size();
    gradients.resize(nt);
    volumes.resize(nt);
    targets.assign(nt, Frame{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}});
    for (std::size_t t = 0; t < nt; ++t) tet_gradients(mesh, static_cast<Index>(t), gradients[t], volumes[t]);
    unknown_of.assign(mesh.points.size(), kNone);
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const Vec3 p = mesh.points[v];
      const bool inside = p.x > 0 && p.x < n && p.y > 0 && p.y < n && p.z > 0 && p.z < n;
      if (!inside) continue;
      unknown_of[v] = static_cast<Index>(x.size());
      for (double c : {p.x, p.y, p.z}) x.push_back(c);
    }
    terms.resize(nt);
    problem = MapUntangleProblem{1.0, &gradients, &volumes, &targets, [this](Index t) { return terms[t]; }};
    for (std::size_t t = 0; t < nt; ++t)
      for (int c = 0; c < 4; ++c) {
        const Index v = mesh.tets[t][c];
        for (int k = 0; k < 3; ++k) {
          MapTerm& m = terms[t][c][k];
          if (unknown_of[v] != kNone) {
            m.var = unknown_of[v] + k;
          } else {
            const Vec3 p = mesh.points[v];
            m.constant = k == 0 ? p.x : k == 1 ? p.y : p.z;
          }
        }
      }
  }

  Vec3 value(Index v) const {
    if (unknown_of[v] == kNone) return mesh.points[v];
    return {x[unknown_of[v]], x[unknown_of[v] + 1], x[unknown_of[v] + 2]};
  }
  // Tets whose (u,v,w) are not positively oriented, decided exactly.
  std::size_t inverted() const {
    std::size_t n = 0;
    for (const auto& t : mesh.tets)
      if (orient3d(value(t[0]), value(t[1]), value(t[2]), value(t[3])) != Sign::Positive) ++n;
    return n;
  }
};

}  // namespace

TEST(Lbfgs, ReachesTheMinimumOfAQuadraticAndOfRosenbrock) {
  // sum a_i (x_i - c_i)^2: the minimum is c.
  const std::vector<double> a{1, 10, 100, 0.5}, c{1, -2, 3, 0.25};
  auto quadratic = [&](const std::vector<double>& z, std::vector<double>* g) {
    double e = 0;
    if (g) g->assign(z.size(), 0);
    for (std::size_t i = 0; i < z.size(); ++i) {
      e += a[i] * (z[i] - c[i]) * (z[i] - c[i]);
      if (g) (*g)[i] = 2 * a[i] * (z[i] - c[i]);
    }
    return e;
  };
  std::vector<double> x(4, 0.0);
  LbfgsOptions o;
  o.max_iterations = 200;
  o.relative_tolerance = 0;
  const LbfgsResult r = minimise_lbfgs(quadratic, x, o);
  EXPECT_LE(r.energy_after, r.energy_before);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], c[i], 1e-6);

  // Rosenbrock's valley, minimum at (1, 1).
  auto rosenbrock = [](const std::vector<double>& z, std::vector<double>* g) {
    const double p = 1 - z[0], q = z[1] - z[0] * z[0];
    if (g) *g = {-2 * p - 400 * z[0] * q, 200 * q};
    return p * p + 100 * q * q;
  };
  std::vector<double> y{-1.2, 1.0};
  o.max_iterations = 1000;
  minimise_lbfgs(rosenbrock, y, o);
  EXPECT_NEAR(y[0], 1, 1e-5);
  EXPECT_NEAR(y[1], 1, 1e-5);
}

TEST(Untangle, GradientMatchesCentralDifferences) {
  BoxMap b(3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shake(-0.6, 0.6);
  for (double& v : b.x) v += shake(rng);  // some tets inverted, some not
  for (double eps : {1.0, 0.05})
    for (double align : {0.0, 0.3}) {
      std::vector<double> g;
      untangle_energy(b.problem, b.x, eps, align, &g);
      for (std::size_t i = 0; i < b.x.size(); ++i) {
        const double step = 1e-6;
        std::vector<double> plus = b.x, minus = b.x;
        plus[i] += step;
        minus[i] -= step;
        const double numeric =
            (untangle_energy(b.problem, plus, eps, align) - untangle_energy(b.problem, minus, eps, align)) / (2 * step);
        EXPECT_NEAR(g[i], numeric, 1e-5 * (1 + std::fabs(numeric))) << "unknown " << i << " eps " << eps;
      }
    }
}

TEST(Untangle, FoldedInteriorBecomesPositiveAndTheBoundaryStays) {
  BoxMap b(4);
  // One inner vertex pushed two cells through its neighbours: its star folds.
  const Index v = b.unknown_of[b.mesh.points.size() / 2] != kNone
                      ? static_cast<Index>(b.mesh.points.size() / 2)
                      : static_cast<Index>(
                            std::find_if(b.unknown_of.begin(), b.unknown_of.end(), [](Index u) { return u != kNone; }) -
                            b.unknown_of.begin());
  b.x[b.unknown_of[v]] += 2.0;
  b.x[b.unknown_of[v] + 1] -= 1.5;
  const std::size_t before = b.inverted();
  ASSERT_GT(before, 0u);
  const std::vector<double> start = b.x;

  MapUntangleOptions o;
  MapUntangleStats st;
  untangle_map(b.problem, b.x, o, &st);
  EXPECT_EQ(b.inverted(), 0u);
  EXPECT_EQ(st.inverted_after, 0u);
  EXPECT_GT(st.inverted_before, 0u);
  EXPECT_GT(st.region_tets, 0u);
  // The boundary is constant by the problem's form; the result repeats with
  // one thread.
  std::vector<double> one = start;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    untangle_map(b.problem, one, o);
  }
  EXPECT_EQ(one, b.x);
}

TEST(Untangle, AMapWithNoInvertedTetIsLeftAsItIs) {
  BoxMap b(3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> shake(-0.1, 0.1);
  for (double& v : b.x) v += shake(rng);
  ASSERT_EQ(b.inverted(), 0u);
  const std::vector<double> start = b.x;
  MapUntangleStats st;
  untangle_map(b.problem, b.x, MapUntangleOptions{}, &st);
  EXPECT_EQ(b.x, start);
  EXPECT_EQ(st.rounds, 0);
}
