#pragma once
// Private to the search chains (person_hmm.cpp, fine_chain.cpp): out = M · in
// for a compressed column-major sparse M, column by column as Eigen's sparse
// product adds (the same additions in the same order), skipping columns
// whose input is 0: they would add +0 to non-negative sums, so the result is
// bit-identical for the non-negative beliefs both chains predict. Most
// columns carry no belief on a building floor (nodes off every typical
// path) and in a filter that tracks a few legs.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace foresight::search::detail {

inline void product_skipping_zeros(const Eigen::SparseMatrix<double, Eigen::ColMajor>& m, const Eigen::VectorXd& in,
                                   Eigen::VectorXd& out) {
  out.setZero(m.rows());
  const double* b = in.data();
  double* o = out.data();
  const int* outer = m.outerIndexPtr();
  const int* inner = m.innerIndexPtr();
  const double* value = m.valuePtr();
  for (Eigen::Index j = 0; j < in.size(); ++j) {
    const double bj = b[j];
    if (bj == 0.0) continue;
    for (int k = outer[j]; k < outer[j + 1]; ++k) o[inner[k]] += value[k] * bj;
  }
}

}  // namespace foresight::search::detail
