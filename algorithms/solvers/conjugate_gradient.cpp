#include "algorithms/solvers/conjugate_gradient.h"

#include <Eigen/IterativeLinearSolvers>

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
