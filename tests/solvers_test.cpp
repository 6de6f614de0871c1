// The sparse solvers against independent answers: Eigen's direct LDLT
// factorisation of the same system, and the V-cycle's own algebra
// (symmetric, positive), on 3D grid Laplacians like the map's fits.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/SparseCholesky>

#include <array>
#include <random>
#include <vector>

#include "algorithms/solvers/aggregation_multigrid.h"
#include "algorithms/solvers/conjugate_gradient.h"
#include "algorithms/solvers/row_assembly.h"

namespace hexgap {
namespace {

// Which neighbours a grid node is coupled to: the six across its faces (the
// 7-point Laplacian) or all 26 around it.
enum class Stencil { Faces, AllNeighbours };

// The unit-weight Laplacian of an n^3 grid with one face held (a Dirichlet
// layer, as a boundary patch fixes a level) and, when `patch` is set, one
// extra unknown tied to every node of the opposite face: the dense row a
// free patch level makes in the integer-grid map.
Eigen::SparseMatrix<double> grid_laplacian(int n, bool patch, Stencil stencil = Stencil::Faces) {
  const int N = n * n * n + (patch ? 1 : 0);
  auto id = [n](int i, int j, int k) { return (i * n + j) * n + k; };
  // Each coupling once, from the node it steps forward from.
  std::vector<std::array<int, 3>> steps = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (stencil == Stencil::AllNeighbours) {
    steps.clear();
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk)
          if (std::array<int, 3>{di, dj, dk} > std::array<int, 3>{0, 0, 0}) steps.push_back({di, dj, dk});
  }
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int r = id(i, j, k);
        double diagonal = k == 0 ? 1.0 : 0.0;  // the held face
        for (const auto& s : steps) {
          const int a = i + s[0], b = j + s[1], c = k + s[2];
          if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) continue;
          const int q = id(a, b, c);
          trip.emplace_back(r, q, -1.0);
          trip.emplace_back(q, r, -1.0);
          trip.emplace_back(q, q, 1.0);
          diagonal += 1.0;
        }
        if (patch && k == n - 1) {  // tied to the patch unknown with weight 1
          trip.emplace_back(r, N - 1, -1.0);
          trip.emplace_back(N - 1, r, -1.0);
          trip.emplace_back(N - 1, N - 1, 1.0);
          diagonal += 1.0;
        }
        trip.emplace_back(r, r, diagonal);
      }
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(trip.begin(), trip.end());
  return A;
}

// `copies` uncoupled copies of A, interleaved: unknown copies * r + h is row r of copy h.
Eigen::SparseMatrix<double> interleaved(const Eigen::SparseMatrix<double>& A, int copies) {
  std::vector<Eigen::Triplet<double>> trip;
  for (Eigen::Index col = 0; col < A.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
      for (int h = 0; h < copies; ++h) trip.emplace_back(copies * it.row() + h, copies * it.col() + h, it.value());
  Eigen::SparseMatrix<double> out(copies * A.rows(), copies * A.cols());
  out.setFromTriplets(trip.begin(), trip.end());
  return out;
}

Eigen::VectorXd random_vector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

TEST(AggregationMultigrid, PreconditionedConjugateGradientsMatchADirectSolve) {
  for (const bool patch : {false, true}) {
    const Eigen::SparseMatrix<double> A = grid_laplacian(24, patch);
    const Eigen::VectorXd b = random_vector(A.rows(), 3);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(A);
    ASSERT_EQ(direct.info(), Eigen::Success);
    const Eigen::VectorXd exact = direct.solve(b);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(A.rows());
    const ConjugateGradientResult mg = solve_conjugate_gradient(A, b, zero, 1e-10, 500, Preconditioner::Multigrid);
    const ConjugateGradientResult diagonal =
        solve_conjugate_gradient(A, b, zero, 1e-10, 5000, Preconditioner::Diagonal);
    ASSERT_TRUE(mg.converged) << "patch " << patch;
    ASSERT_TRUE(diagonal.converged);
    EXPECT_LT((mg.x - exact).norm(), 1e-7 * exact.norm()) << "patch " << patch;
    // The point of the hierarchy: far fewer iterations than the diagonal.
    EXPECT_LT(4 * mg.iterations, diagonal.iterations) << mg.iterations << " against " << diagonal.iterations;
  }
}

// Conjugate gradients need a symmetric positive definite preconditioner:
// u . M v = v . M u and v . M v > 0.
TEST(AggregationMultigrid, OneVCycleIsSymmetricAndPositive) {
  const Eigen::SparseMatrix<double> A = grid_laplacian(16, true);
  const AggregationMultigrid M(A);
  EXPECT_GE(M.levels(), 2u);
  EXPECT_GT(M.operator_complexity(), 1.0);
  EXPECT_LT(M.operator_complexity(), 1.5);  // plain aggregation keeps the coarse levels sparse
  for (unsigned seed = 0; seed < 4; ++seed) {
    const Eigen::VectorXd u = random_vector(A.rows(), 10 + seed), v = random_vector(A.rows(), 20 + seed);
    const double uMv = u.dot(M.apply(v)), vMu = v.dot(M.apply(u));
    EXPECT_NEAR(uMv, vMu, 1e-10 * (std::fabs(uMv) + std::fabs(vMu)));
    EXPECT_GT(v.dot(M.apply(v)), 0);
  }
}

// The frame field's system: nine interleaved, uncoupled copies (one per
// spherical-harmonic coefficient) of a unit-weight graph Laplacian whose
// nodes have 26 neighbours, one face held. Each coupling is -1 against a
// diagonal of about 26, below the old strength of 0.08: nothing aggregated
// there (operator complexity 2.17 on a 400k-tet mesh). Now the hierarchy
// coarsens, stays sparse, and saves most of the diagonal's iterations.
TEST(AggregationMultigrid, CoarsensNineInterleavedUnitWeightLaplacians) {
  const Eigen::SparseMatrix<double> A = interleaved(grid_laplacian(12, false, Stencil::AllNeighbours), 9);
  const Eigen::Index N = A.rows();
  const AggregationMultigrid M(A);
  EXPECT_GE(M.levels(), 2u);
  EXPECT_LT(M.operator_complexity(), 1.3);
  const Eigen::VectorXd b = random_vector(N, 7);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(N);
  const ConjugateGradientResult mg = solve_conjugate_gradient(A, b, zero, 1e-10, 500, Preconditioner::Multigrid);
  const ConjugateGradientResult diagonal = solve_conjugate_gradient(A, b, zero, 1e-10, 5000, Preconditioner::Diagonal);
  ASSERT_TRUE(mg.converged && diagonal.converged);
  EXPECT_LT((A * mg.x - b).norm(), 1e-9 * b.norm());
  EXPECT_LT(3 * mg.iterations, diagonal.iterations) << mg.iterations << " against " << diagonal.iterations;
}

// A system at most the coarsest size is one direct factorisation: one
// iteration solves it; an empty one is nothing to do.
TEST(AggregationMultigrid, SmallAndEmptySystems) {
  const Eigen::SparseMatrix<double> A = grid_laplacian(6, false);
  const Eigen::VectorXd b = random_vector(A.rows(), 5);
  const ConjugateGradientResult cg =
      solve_conjugate_gradient(A, b, Eigen::VectorXd::Zero(A.rows()), 1e-10, 50, Preconditioner::Multigrid);
  EXPECT_TRUE(cg.converged);
  EXPECT_LE(cg.iterations, 2u);
  const AggregationMultigrid empty{Eigen::SparseMatrix<double>()};
  EXPECT_EQ(empty.levels(), 0u);
  EXPECT_EQ(empty.apply(Eigen::VectorXd()).size(), 0);
}

// Rows assembled on their own sum each entry's contributions in the row's
// order: the same matrix as Eigen's setFromTriplets over those contributions
// (which sums duplicates in insertion order), bit for bit, on one thread as
// on every core; a row with no contribution is an empty column.
TEST(RowAssembly, MatchesTripletsSummedInOrder) {
  const Eigen::Index n = 3000;
  std::vector<std::vector<std::pair<Eigen::Index, double>>> rows(n);
  std::mt19937 random(7);
  std::uniform_int_distribution<Eigen::Index> column(0, n - 1);
  std::uniform_real_distribution<double> value(-1, 1);
  for (Eigen::Index v = 0; v < n; ++v) {
    if (v % 97 == 0) continue;  // empty rows
    for (int k = 0; k < 40; ++k) rows[v].push_back({k % 3 == 0 ? v : column(random) % 50 + v / 2, value(random)});
  }
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index v = 0; v < n; ++v)
    for (const auto& [col, x] : rows[v]) triplets.emplace_back(col, v, x);  // column v holds row v
  Eigen::SparseMatrix<double> expected(n, n);
  expected.setFromTriplets(triplets.begin(), triplets.end());
  const auto visit = [&](Eigen::Index v, auto&& add) {
    for (const auto& [col, x] : rows[v]) add(col, x);
  };
  const Eigen::SparseMatrix<double> every_core = assemble_rows(n, visit);
  const Eigen::SparseMatrix<double> one_thread = [&] {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    return assemble_rows(n, visit);
  }();
  for (const Eigen::SparseMatrix<double>* m : {&every_core, &one_thread}) {
    ASSERT_TRUE(m->isCompressed());
    ASSERT_EQ(m->nonZeros(), expected.nonZeros());
    for (Eigen::Index j = 0; j <= n; ++j) ASSERT_EQ(m->outerIndexPtr()[j], expected.outerIndexPtr()[j]) << j;
    for (Eigen::Index k = 0; k < expected.nonZeros(); ++k) {
      ASSERT_EQ(m->innerIndexPtr()[k], expected.innerIndexPtr()[k]) << k;
      ASSERT_EQ(m->valuePtr()[k], expected.valuePtr()[k]) << k;  // the same sums, in the same order
    }
  }
  EXPECT_EQ(assemble_rows(0, visit).nonZeros(), 0);
}

}  // namespace
}  // namespace hexgap
