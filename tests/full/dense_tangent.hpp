#pragma once
// Shared helper for the full/ tests: a term's tangent at x as a dense matrix.

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "full/solver/block_sparsity.hpp"
#include "full/solver/term.hpp"

namespace heddle::test {

/// The tangent that `t` assembles at x (load factor 1) over a model of n_nodes nodes, on the pattern
/// the term declares plus every node's own block.
inline Eigen::MatrixXd dense_tangent(const full::Term& t, int n_nodes, const Eigen::VectorXd& x) {
  full::CouplingGraph g(n_nodes);
  t.declare_coupling(g);
  for (int n = 0; n < n_nodes; ++n) {
    const int one[1] = {n};
    g.add_clique(one);
  }
  full::BlockSparsity pattern(g);
  full::BlockMatrix K(pattern);
  full::TangentScatter scatter(K);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(x.size());
  t.assemble(x, 1, r, &scatter);
  return Eigen::MatrixXd(K.to_sparse());
}

}  // namespace heddle::test
