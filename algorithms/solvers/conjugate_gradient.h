// The one sparse SPD solve of the pipeline's floating-point stages (frame
// field, integer-grid map, PGP3D): conjugate gradients preconditioned by an
// incomplete Cholesky factor in natural order, by the diagonal (Jacobi), or
// by one aggregation multigrid V-cycle (aggregation_multigrid.h; the map's
// fits, decision 022).
// Eigen's default AMD ordering of the factor took over 9 minutes on a 2M-tet
// mesh (perf: minimum_degree_ordering); in natural order its factorisation
// was still running after 25 minutes there (gdb), while at 200k-400k tets the
// diagonal is as fast or faster. A construction: nothing it returns decides
// topology.
#pragma once
#include <Eigen/Sparse>

#include <cstddef>

namespace hexgap {

struct ConjugateGradientResult {
  Eigen::VectorXd
      x;  // `guess` when the factorisation failed or b is not finite; may be non-finite (the caller picks its fallback)
  std::size_t iterations = 0;
  bool converged = false;  // false: the factorisation failed or the iteration cap stopped it
};

// Solves A x = b (A symmetric positive definite, both triangles stored)
// from `guess`, to the relative residual `tolerance`, in at most
// `max_iterations` iterations: a cap, not a promise of convergence.
enum class Preconditioner { IncompleteCholesky, Diagonal, Multigrid };

ConjugateGradientResult solve_conjugate_gradient(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                                                 const Eigen::VectorXd& guess, double tolerance, long max_iterations,
                                                 Preconditioner preconditioner = Preconditioner::IncompleteCholesky);

}  // namespace hexgap
