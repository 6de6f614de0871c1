// A sparse matrix assembled from many small contributions without holding
// them all at once: entries are buffered and summed into the matrix every
// `chunk` entries or, once the matrix has more entries than that, every time
// the buffer is as long as the matrix, so the peak is about twice the matrix
// instead of every triplet (a finite-element assembly repeats each entry many
// times: 48 per tet for the integer-grid map, whose 200k-tet fit held 10M
// triplets for 1.6M distinct entries), and each sum costs no more than the
// entries it adds (a fixed chunk made the assembly quadratic: 2M tets spent
// most of a fit summing). The sum is Eigen's; a construction, deciding
// nothing.
#pragma once
#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hexgap {

class SparseAssembly {
 public:
  SparseAssembly(Eigen::Index rows, Eigen::Index cols, std::size_t chunk = 1 << 20)
      : matrix_(rows, cols), chunk_(chunk) {
    buffer_.reserve(chunk);
  }
  void add(Eigen::Index row, Eigen::Index col, double value) {
    buffer_.emplace_back(row, col, value);
    if (buffer_.size() >= std::max(chunk_, static_cast<std::size_t>(matrix_.nonZeros()))) flush();
  }
  // The sum of every entry added (duplicates summed).
  Eigen::SparseMatrix<double> finish() {
    flush();
    std::vector<Eigen::Triplet<double>>().swap(buffer_);
    return std::move(matrix_);
  }

 private:
  void flush() {
    if (buffer_.empty()) return;
    Eigen::SparseMatrix<double> part(matrix_.rows(), matrix_.cols());
    part.setFromTriplets(buffer_.begin(), buffer_.end());
    buffer_.clear();
    if (matrix_.nonZeros() == 0)
      matrix_ = std::move(part);
    else
      matrix_ += part;
  }

  Eigen::SparseMatrix<double> matrix_;
  std::vector<Eigen::Triplet<double>> buffer_;
  std::size_t chunk_;
};

}  // namespace hexgap
