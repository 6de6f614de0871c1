#include "algorithms/solvers/aggregation_multigrid.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace hexgap {

struct AggregationMultigrid::CoarseSolver {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool ok = false;
};

namespace {

using RowMatrix = AggregationMultigrid::RowMatrix;

// The largest eigenvalue of D^-1 A, from below, by power iteration from a
// fixed start (the same hierarchy on every run).
double jacobi_spectral_radius(const RowMatrix& A, const Eigen::VectorXd& inverse_diagonal) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = 1.0 + 0.5 * std::sin(static_cast<double>(i));
  double rho = 1;
  for (int step = 0; step < 15; ++step) {
    const double norm = x.norm();
    if (!(norm > 0)) break;
    x /= norm;
    Eigen::VectorXd y = inverse_diagonal.cwiseProduct(A * x);
    rho = y.norm();
    x = std::move(y);
  }
  return std::isfinite(rho) && rho > 0 ? rho : 1;
}

// Rows longer than this many times the mean (and a few more) are dense.
bool is_dense(Eigen::Index row_entries, double mean_row) { return static_cast<double>(row_entries) > 8 * mean_row + 8; }

// Each node's aggregate, and the aggregate count. Dense rows of a coarse
// level stay alone: grouping along them would make one aggregate of
// everything they touch.
std::vector<int> aggregate(const RowMatrix& A, const Eigen::VectorXd& diagonal, double theta, Eigen::Index& count) {
  const Eigen::Index n = A.rows();
  const double mean_row = n > 0 ? static_cast<double>(A.nonZeros()) / static_cast<double>(n) : 0;
  auto dense = [&](Eigen::Index i) { return is_dense(A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i], mean_row); };
  auto strong = [&](Eigen::Index i, Eigen::Index j, double a) {
    return i != j && std::fabs(a) >= theta * std::sqrt(std::fabs(diagonal[i] * diagonal[j])) && !dense(j);
  };
  constexpr int kFree = -1;
  std::vector<int> of(static_cast<std::size_t>(n), kFree);
  count = 0;
  // Pass 1: a node whose strong neighbours are all free roots an aggregate of them.
  for (Eigen::Index i = 0; i < n; ++i) {
    if (of[i] != kFree || dense(i)) continue;
    bool all_free = true, any = false;
    for (RowMatrix::InnerIterator it(A, i); it; ++it)
      if (strong(i, it.index(), it.value())) {
        any = true;
        all_free = all_free && of[it.index()] == kFree;
      }
    if (!any || !all_free) continue;
    of[i] = static_cast<int>(count);
    for (RowMatrix::InnerIterator it(A, i); it; ++it)
      if (strong(i, it.index(), it.value())) of[it.index()] = static_cast<int>(count);
    ++count;
  }
  // Pass 2: a free node joins the first-pass aggregate it is most strongly tied to.
  const std::vector<int> first = of;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (of[i] != kFree || dense(i)) continue;
    double best = 0;
    for (RowMatrix::InnerIterator it(A, i); it; ++it)
      if (strong(i, it.index(), it.value()) && first[it.index()] != kFree && std::fabs(it.value()) > best) {
        best = std::fabs(it.value());
        of[i] = first[it.index()];
      }
  }
  // Pass 3: what is left roots aggregates of its free strong neighbours, or stays alone.
  for (Eigen::Index i = 0; i < n; ++i) {
    if (of[i] != kFree) continue;
    of[i] = static_cast<int>(count);
    if (!dense(i))
      for (RowMatrix::InnerIterator it(A, i); it; ++it)
        if (strong(i, it.index(), it.value()) && of[it.index()] == kFree) of[it.index()] = static_cast<int>(count);
    ++count;
  }
  return of;
}

// P^T A P for the piecewise-constant P of `of`: coarse row I sums the rows
// of I's members, its column J the columns of J's members. Built row by row
// with a dense accumulator, members and entries in index order (the same
// sums on every run), into storage of exactly the result's size.
RowMatrix galerkin_product(const RowMatrix& A, const std::vector<int>& of, Eigen::Index count) {
  using StorageIndex = RowMatrix::StorageIndex;
  const Eigen::Index n = A.rows();
  const auto size = static_cast<std::size_t>(count);
  std::vector<StorageIndex> start(size + 1, 0), members(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) ++start[of[i] + 1];
  for (std::size_t I = 0; I < size; ++I) start[I + 1] += start[I];
  {
    std::vector<StorageIndex> next(start.begin(), start.end() - 1);
    for (Eigen::Index i = 0; i < n; ++i) members[next[of[i]]++] = static_cast<StorageIndex>(i);
  }
  std::vector<double> sum(size, 0), values;
  std::vector<StorageIndex> seen_in(size, -1), columns, outer(size + 1, 0), inner;
  for (std::size_t I = 0; I < size; ++I) {
    columns.clear();
    for (StorageIndex m = start[I]; m < start[I + 1]; ++m)
      for (RowMatrix::InnerIterator it(A, members[m]); it; ++it) {
        const StorageIndex J = of[it.index()];
        if (seen_in[J] != static_cast<StorageIndex>(I)) {
          seen_in[J] = static_cast<StorageIndex>(I);
          sum[J] = 0;
          columns.push_back(J);
        }
        sum[J] += it.value();
      }
    std::sort(columns.begin(), columns.end());
    for (StorageIndex J : columns) {
      inner.push_back(J);
      values.push_back(sum[J]);
    }
    outer[I + 1] = static_cast<StorageIndex>(inner.size());
  }
  return Eigen::Map<const RowMatrix>(count, count, static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(),
                                     values.data());
}

}  // namespace

AggregationMultigrid::AggregationMultigrid(const Eigen::SparseMatrix<double>& A, const MultigridOptions& options)
    : options_(options), coarse_(std::make_unique<CoarseSolver>()) {
  if (A.rows() == 0) return;
  // Reserved: Eigen's matrices may not move without throwing, so a growing
  // vector would copy every level, the finest too, at each reallocation.
  levels_.reserve(static_cast<std::size_t>(std::max(options.max_levels, 1)));
  RowMatrix current = A;
  for (int depth = 0;; ++depth) {
    // Built in place and handed over by swaps: Eigen 3.4's sparse matrices
    // have no move, so a std::move or a returned temporary would copy.
    Level& level = levels_.emplace_back();
    level.A.swap(current);
    const Eigen::Index n = level.A.rows();
    const Eigen::VectorXd diagonal = level.A.diagonal();
    Eigen::VectorXd inverse = diagonal.cwiseInverse();
    for (Eigen::Index i = 0; i < n; ++i)
      if (!std::isfinite(inverse[i]) || !(diagonal[i] > 0)) inverse[i] = 0;
    const double omega = 4.0 / (3.0 * jacobi_spectral_radius(level.A, inverse));
    level.jacobi = omega * inverse;
    if (n <= options.coarsest || depth + 1 >= options.max_levels) break;
    Eigen::Index count = 0;
    std::vector<int> of = aggregate(level.A, diagonal, options.strength, count);
    if (count >= n || static_cast<double>(count) > 0.85 * static_cast<double>(n)) break;  // no longer coarsening
    // P: each node takes its aggregate's value (piecewise constant, the
    // constants being what a Laplacian's smoothing leaves hardest to damp).
    level.aggregate_of = std::move(of);
    level.coarse_size = count;
    RowMatrix coarse = galerkin_product(level.A, level.aggregate_of, count);
    current.swap(coarse);
  }
  // The coarsest level is factored unless coarsening stalled far above its
  // size (then smoothing alone serves there).
  const Eigen::SparseMatrix<double> last = levels_.back().A;
  if (last.rows() > 4 * options.coarsest) return;
  coarse_->ldlt.compute(last);
  coarse_->ok = coarse_->ldlt.info() == Eigen::Success;
}

AggregationMultigrid::~AggregationMultigrid() = default;

double AggregationMultigrid::operator_complexity() const {
  double total = 0;
  for (const Level& l : levels_) total += static_cast<double>(l.A.nonZeros());
  return levels_.empty() || levels_[0].A.nonZeros() == 0 ? 1 : total / static_cast<double>(levels_[0].A.nonZeros());
}

void AggregationMultigrid::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const Level& level = levels_[l];
  if (l + 1 == levels_.size()) {
    if (coarse_->ok) {
      x = coarse_->ldlt.solve(b);
      if (x.allFinite()) return;
    }
    // No factor: smoothing alone (still symmetric).
    smooth_from_zero(level, b, x, 8 * options_.smoothing_sweeps);
    return;
  }
  smooth_from_zero(level, b, x, options_.smoothing_sweeps);
  const Eigen::VectorXd residual = b - level.A * x;
  Eigen::VectorXd coarse_b = Eigen::VectorXd::Zero(level.coarse_size);  // P^T residual, in node order
  for (Eigen::Index i = 0; i < residual.size(); ++i) coarse_b[level.aggregate_of[i]] += residual[i];
  Eigen::VectorXd coarse_x;
  cycle(l + 1, coarse_b, coarse_x);
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += coarse_x[level.aggregate_of[i]];  // P coarse_x
  smooth(level, b, x, options_.smoothing_sweeps);
}

void AggregationMultigrid::smooth(const Level& level, const Eigen::VectorXd& b, Eigen::VectorXd& x, int sweeps) {
  for (int s = 0; s < sweeps; ++s) x += level.jacobi.cwiseProduct(b - level.A * x);
}

void AggregationMultigrid::smooth_from_zero(const Level& level, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                            int sweeps) {
  x = level.jacobi.cwiseProduct(b);  // the first sweep from x = 0, without its product
  smooth(level, b, x, sweeps - 1);
}

Eigen::VectorXd AggregationMultigrid::apply(const Eigen::VectorXd& r) const {
  if (levels_.empty()) return r;
  Eigen::VectorXd z;
  cycle(0, r, z);
  return z;
}

}  // namespace hexgap
