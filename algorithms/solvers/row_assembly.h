// A sparse matrix assembled row by row, each row on its own (in parallel),
// with no list of its contributions held: row(v, add) calls add(col, value)
// for every contribution to entry (v, col), always in the same order, and
// the duplicates are summed in that order (so the result does not depend on
// the thread count). Each row is visited twice, once to count its distinct
// columns and once to fill them, into storage of exactly the matrix's size.
// Against SparseAssembly's buffered triplets, whose every flush merges the
// whole matrix again on one thread, no entry is merged twice: the built-in
// part's 2M-tet global map took 52 s instead of 72 (decision 027).
//
// The result is column-major and its column v holds row v's entries: the
// matrix itself when it is symmetric (the fits' normal equations), its
// transpose otherwise. A construction, deciding nothing.
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <vector>

namespace hexgap {

template <class Row>
Eigen::SparseMatrix<double> assemble_rows(Eigen::Index n, const Row& row) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  // Per thread: a dense row (values, and the last row that touched each
  // column, plus one) and the columns the current row touched.
  struct Workspace {
    std::vector<double> value;
    std::vector<Eigen::Index> seen;
    std::vector<StorageIndex> touched;
  };
  tbb::enumerable_thread_specific<Workspace> workspaces([n] {
    return Workspace{std::vector<double>(static_cast<std::size_t>(n), 0.0),
                     std::vector<Eigen::Index>(static_cast<std::size_t>(n), 0),
                     {}};
  });
  Eigen::SparseMatrix<double> out(n, n);
  StorageIndex* outer = out.outerIndexPtr();
  std::vector<StorageIndex> count(static_cast<std::size_t>(n), 0);
  const tbb::blocked_range<Eigen::Index> rows(0, n, 1024);
  tbb::parallel_for(rows, [&](const tbb::blocked_range<Eigen::Index>& r) {
    Workspace& w = workspaces.local();
    for (Eigen::Index v = r.begin(); v != r.end(); ++v) {
      StorageIndex distinct = 0;
      row(v, [&](Eigen::Index col, double) {
        if (w.seen[col] != v + 1) {
          w.seen[col] = v + 1;
          ++distinct;
        }
      });
      count[v] = distinct;
    }
  });
  outer[0] = 0;
  for (Eigen::Index v = 0; v < n; ++v) outer[v + 1] = outer[v] + count[v];
  std::vector<StorageIndex>().swap(count);
  out.resizeNonZeros(outer[n]);
  StorageIndex* inner = out.innerIndexPtr();
  double* values = out.valuePtr();
  for (Workspace& w : workspaces) std::fill(w.seen.begin(), w.seen.end(), 0);
  tbb::parallel_for(rows, [&](const tbb::blocked_range<Eigen::Index>& r) {
    Workspace& w = workspaces.local();
    for (Eigen::Index v = r.begin(); v != r.end(); ++v) {
      w.touched.clear();
      row(v, [&](Eigen::Index col, double value) {
        if (w.seen[col] != v + 1) {
          w.seen[col] = v + 1;
          w.value[col] = value;
          w.touched.push_back(static_cast<StorageIndex>(col));
        } else {
          w.value[col] += value;
        }
      });
      std::sort(w.touched.begin(), w.touched.end());
      StorageIndex k = outer[v];
      for (StorageIndex col : w.touched) {
        inner[k] = col;
        values[k++] = w.value[col];
      }
    }
  });
  return out;
}

}  // namespace hexgap
