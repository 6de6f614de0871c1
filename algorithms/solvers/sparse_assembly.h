// A sparse matrix assembled from many small contributions without holding
// them all at once (a finite-element assembly repeats each entry many
// times: 48 per tet for the integer-grid map, whose 200k-tet fit would hold
// 10M triplets for 1.6M distinct entries). Entries are buffered and summed
// into the matrix every `chunk` entries or, once the matrix is four times
// larger than that, every time the buffer holds a quarter of the matrix's
// entries: the peak is about three times the matrix, and each sum costs at
// most four times the entries it adds (a fixed chunk made the assembly
// quadratic: 2M tets spent most of a fit summing). Duplicates are summed by
// Eigen's setFromTriplets; a construction, deciding nothing.
#pragma once
#include <Eigen/Sparse>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hexgap {

class SparseAssembly {
 public:
  SparseAssembly(Eigen::Index rows, Eigen::Index cols, std::size_t chunk = 1 << 20)
      : matrix_(rows, cols), chunk_(chunk), limit_(chunk) {
    buffer_.reserve(chunk);
  }
  void add(Eigen::Index row, Eigen::Index col, double value) {
    buffer_.emplace_back(row, col, value);
    if (buffer_.size() >= limit_) flush();
  }
  // The sum of every entry added (duplicates summed).
  Eigen::SparseMatrix<double> finish() {
    flush();
    std::vector<Eigen::Triplet<double>>().swap(buffer_);
    Eigen::SparseMatrix<double> out;  // swapped, then returned in place: Eigen 3.4's sparse matrices have no move
    out.swap(matrix_);
    return out;
  }

 private:
  void flush() {
    if (buffer_.empty()) return;
    Eigen::SparseMatrix<double> part(matrix_.rows(), matrix_.cols());
    part.setFromTriplets(buffer_.begin(), buffer_.end());
    buffer_.clear();
    if (matrix_.nonZeros() == 0) {
      matrix_.swap(part);
    } else {
      Eigen::SparseMatrix<double> sum = sum_exactly_sized(matrix_, part);
      matrix_.swap(sum);
    }
    // The next flush once the buffer holds a quarter of the matrix: each
    // sum then costs at most four times the entries it adds, and the buffer
    // is reserved to that size at once rather than grown by doubling.
    limit_ = std::max(chunk_, static_cast<std::size_t>(matrix_.nonZeros()) / 4);
    if (buffer_.capacity() < limit_) {
      std::vector<Eigen::Triplet<double>>().swap(buffer_);
      buffer_.reserve(limit_);
    }
  }

  // a + b, both compressed and column-major, in storage of exactly the
  // result's size: the same values as Eigen's `a += b` (each shared entry
  // a_ij + b_ij, the others copied), whose temporary grows by doubling and
  // took the frame field's assembly to four times its matrix (9M entries on
  // a 400k-tet mesh: 540 MiB where the matrix is 108 MiB).
  static Eigen::SparseMatrix<double> sum_exactly_sized(const Eigen::SparseMatrix<double>& a,
                                                       const Eigen::SparseMatrix<double>& b) {
    using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
    const Eigen::Index cols = a.cols();
    const StorageIndex *ao = a.outerIndexPtr(), *ai = a.innerIndexPtr(), *bo = b.outerIndexPtr(),
                       *bi = b.innerIndexPtr();
    const double *av = a.valuePtr(), *bv = b.valuePtr();
    // Walks column j of both in index order, emitting each entry of the sum.
    auto merge_column = [&](Eigen::Index j, auto&& emit) {
      StorageIndex p = ao[j], q = bo[j];
      while (p < ao[j + 1] || q < bo[j + 1]) {
        if (q == bo[j + 1] || (p < ao[j + 1] && ai[p] < bi[q])) {
          emit(ai[p], av[p]);
          ++p;
        } else if (p == ao[j + 1] || bi[q] < ai[p]) {
          emit(bi[q], bv[q]);
          ++q;
        } else {
          emit(ai[p], av[p] + bv[q]);
          ++p, ++q;
        }
      }
    };
    Eigen::SparseMatrix<double> out(a.rows(), cols);
    StorageIndex* oo = out.outerIndexPtr();
    oo[0] = 0;
    for (Eigen::Index j = 0; j < cols; ++j) {  // the union's size, column by column
      StorageIndex n = 0;
      merge_column(j, [&](StorageIndex, double) { ++n; });
      oo[j + 1] = oo[j] + n;
    }
    out.resizeNonZeros(oo[cols]);
    StorageIndex* oi = out.innerIndexPtr();
    double* ov = out.valuePtr();
    for (Eigen::Index j = 0; j < cols; ++j) {
      StorageIndex k = oo[j];
      merge_column(j, [&](StorageIndex row, double value) {
        oi[k] = row;
        ov[k++] = value;
      });
    }
    return out;
  }

  Eigen::SparseMatrix<double> matrix_;
  std::vector<Eigen::Triplet<double>> buffer_;
  std::size_t chunk_, limit_;
};

}  // namespace hexgap
