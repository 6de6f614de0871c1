#include "algorithms/solvers/conjugate_gradient.h"

#include <Eigen/IterativeLinearSolvers>

#include <cmath>

#include "algorithms/solvers/aggregation_multigrid.h"

namespace hexgap {

namespace {
template <class Solver>
ConjugateGradientResult run(Solver& cg, const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                            const Eigen::VectorXd& guess, double tolerance, long max_iterations) {
  cg.setTolerance(tolerance);
  cg.setMaxIterations(static_cast<Eigen::Index>(max_iterations));
  cg.compute(A);
  ConjugateGradientResult out;
  out.x = guess;
  if (cg.info() == Eigen::Success) out.x = cg.solveWithGuess(b, guess);
  out.iterations = static_cast<std::size_t>(cg.iterations());
  out.converged = cg.info() == Eigen::Success;
  return out;
}

// Preconditioned conjugate gradients with one multigrid V-cycle as the
// preconditioner; the stopping rule is Eigen's (|r| <= tolerance |b|).
ConjugateGradientResult run_multigrid(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                                      const Eigen::VectorXd& guess, double tolerance, long max_iterations) {
  ConjugateGradientResult out;
  out.x = guess;
  const double b_norm = b.norm();
  if (b_norm == 0) {
    out.x.setZero();
    out.converged = true;
    return out;
  }
  Eigen::VectorXd x = guess;
  const double threshold = tolerance * b_norm;
  if ((b - A * x).norm() <= threshold) {  // the guess already solves it: no hierarchy built
    out.converged = true;
    return out;
  }
  const AggregationMultigrid multigrid(A);
  // The products use the hierarchy's own row-major copy of A, whose rows
  // run on every core (OpenMP): no third copy of the matrix.
  const AggregationMultigrid::RowMatrix& M = multigrid.finest();
  Eigen::VectorXd r = b - M * x;
  Eigen::VectorXd z = multigrid.apply(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (long it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd q = M * p;
    const double pq = p.dot(q);
    if (!(pq > 0) || !std::isfinite(pq)) break;  // A or the V-cycle not positive definite in floating point
    const double alpha = rz / pq;
    x += alpha * p;
    r -= alpha * q;
    out.iterations = static_cast<std::size_t>(it + 1);
    if (r.norm() <= threshold) {
      out.converged = true;
      break;
    }
    z = multigrid.apply(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  out.x = std::move(x);
  return out;
}
}  // namespace

ConjugateGradientResult solve_conjugate_gradient(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                                                 const Eigen::VectorXd& guess, double tolerance, long max_iterations,
                                                 Preconditioner preconditioner) {
  // A non-finite right-hand side would only iterate to the cap (measured:
  // 45 s under ASan in the igm fuzz target); the guess comes back unsolved.
  if (!b.allFinite()) {
    ConjugateGradientResult out;
    out.x = guess;
    return out;
  }
  if (preconditioner == Preconditioner::Multigrid) return run_multigrid(A, b, guess, tolerance, max_iterations);
  if (preconditioner == Preconditioner::Diagonal) {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::DiagonalPreconditioner<double>>
        cg;
    return run(cg, A, b, guess, tolerance, max_iterations);
  }
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>
      cg;
  return run(cg, A, b, guess, tolerance, max_iterations);
}

}  // namespace hexgap
