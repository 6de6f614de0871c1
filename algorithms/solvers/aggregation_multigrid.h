// Aggregation algebraic multigrid as a preconditioner for conjugate
// gradients on the pipeline's Laplacian-like systems (the integer-grid
// map's fits). Preconditioned by the diagonal or by an incomplete factor,
// conjugate gradients need more iterations as the mesh grows (the map's fits
// on 2M tets stopped at their 2,000-iteration cap); a V-cycle keeps the
// count nearly flat.
//
// The hierarchy: nodes grouped into aggregates along strong connections
// (|a_ij| >= theta sqrt(a_ii a_jj)), the piecewise-constant prolongator P
// (each node takes its aggregate's value) and the Galerkin product P^T A P
// for the next level (summed aggregate by aggregate into exactly sized
// rows: Eigen's sparse products held three to four copies of the finest
// matrix), down to a system small enough to factor directly.
// Plain, not smoothed, aggregation: smoothing P by a Jacobi step (Vanek,
// Mandel and Brezina) cut the iterations but made the coarse levels four
// times as dense as the finest, and the set-up took 58 s of a 70-s fit on
// 2M tets against 5 s here. Rows with far more entries than the mean (a
// boundary patch's level that thousands of corners share) are aggregates of
// their own. One V-cycle (damped Jacobi before and after, the same number of
// sweeps, an exact coarsest solve) is symmetric positive definite when A is,
// so conjugate gradients may use it.
// A construction: nothing it returns decides topology.
#pragma once
#include <Eigen/Sparse>

#include <cstddef>
#include <memory>
#include <vector>

namespace hexgap {

struct MultigridOptions {
  // theta: a connection weaker than this is not followed by the
  // aggregation. At 0.08 the frame field's couplings (-1 against a diagonal
  // of the vertex's degree, about 15) were all weak: operator complexity
  // 2.17, where 0.03 gives 1.05 and the map's fits keep their time.
  double strength = 0.03;
  int smoothing_sweeps = 2;      // damped Jacobi sweeps before and after each coarse correction
  Eigen::Index coarsest = 2000;  // a level at most this large is factored directly
  int max_levels = 20;
};

class AggregationMultigrid {
 public:
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  // A: symmetric positive definite, both triangles stored.
  explicit AggregationMultigrid(const Eigen::SparseMatrix<double>& A, const MultigridOptions& options = {});
  ~AggregationMultigrid();
  AggregationMultigrid(const AggregationMultigrid&) = delete;
  AggregationMultigrid& operator=(const AggregationMultigrid&) = delete;

  // z = one V-cycle applied to r, from zero.
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const;

  std::size_t levels() const { return levels_.size(); }
  // The finest level's matrix: A, row-major (its products run on every core).
  const RowMatrix& finest() const { return levels_.front().A; }
  // Total nonzeros of every level's matrix over the finest one's.
  double operator_complexity() const;

 private:
  struct Level {
    RowMatrix A;
    Eigen::VectorXd jacobi;  // the damped inverse diagonal, omega / a_ii
    // Each node's aggregate on the next coarser level (empty on the
    // coarsest): P and P^T applied by it, never stored as matrices.
    std::vector<int> aggregate_of;
    Eigen::Index coarse_size = 0;
  };
  struct CoarseSolver;
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  // `sweeps` damped Jacobi sweeps on x; from zero: x is set, not read.
  static void smooth(const Level& level, const Eigen::VectorXd& b, Eigen::VectorXd& x, int sweeps);
  static void smooth_from_zero(const Level& level, const Eigen::VectorXd& b, Eigen::VectorXd& x, int sweeps);

  MultigridOptions options_;
  std::vector<Level> levels_;
  std::unique_ptr<CoarseSolver> coarse_;
};

}  // namespace hexgap
