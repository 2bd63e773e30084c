#pragma once
/// \file block_lu.hpp
/// Sparse LU of a matrix made of dense 9 × 9 node blocks, without pivoting between blocks.
///
/// Every node of the model carries kBlock = 9 DOFs and every element couples all DOFs of its nodes
/// (block_sparsity.hpp), so the tangent is the node graph with dense blocks; the input is a BlockView
/// of such a matrix, its blocks copied whole into the factors. The scalar sparse LUs
/// (KLU, CHOLMOD simplicial) handle it one entry at a time, with indirect addressing for each; the
/// supernodal ones (UMFPACK, CHOLMOD supernodal) call BLAS on fronts of a few blocks, where the calls'
/// overhead dominates. Here the unit of work is a fixed-size 9 × 9 product.
///
///   - analyze: the node graph of A's block structure, ordered by AMD (Amestoy, Davis & Duff, SIAM J. Matrix
///     Anal. Appl. 17(4), 1996; SuiteSparse's amd_order), and its block elimination structure: the
///     rows of block column j of L are A's rows of column j below j and those of j's children in the
///     elimination tree (George & Liu, Computer Solution of Large Sparse Positive Definite Systems,
///     1981, §5), on the pattern of A + Aᵀ; U has the transposed structure.
///   - factorize: left-looking block LU, A = L U, L block unit lower, U block upper; the diagonal
///     blocks of U are factorized by partial pivoting within the block. There is no pivoting between
///     blocks, so a diagonal block of the Schur complement may be singular or nearly so even when A is
///     not: factorize() returns false when a pivot is not above pivot_floor times the largest entry of
///     its column at or below the diagonal, and the caller checks the solve's true residual
///     (linear_solver.cpp falls back to KLU, which pivots across blocks).
///
/// Example:
///   BlockLU lu;
///   lu.analyze(view);                           // once per structure
///   if (lu.factorize(view, values)) lu.solve(b);  // b becomes A⁻¹ b

#include <Eigen/Core>
#include <vector>

#include "full/solver/block_sparsity.hpp"

namespace heddle::full {

class BlockLU {
 public:
  static constexpr int kSize = kBlock;  ///< DOFs per node block

  /// Ordering and block structure from A's (its rows, not its ids or values).
  void analyze(const BlockView& A);
  /// Numeric factorization of the matrix whose blocks A picks out of `values` (A must have the
  /// structure given to analyze()). False when a diagonal block is (numerically) singular.
  bool factorize(const BlockView& A, const double* values);
  /// Overwrites b with A⁻¹ b, using the last successful factorization.
  void solve(Eigen::VectorXd& b) const;

  int node_count() const { return nodes_; }
  /// Blocks stored in L and U together (diagonal included), after fill.
  std::size_t block_count() const { return values_.size() / (kSize * kSize); }
  /// A pivot below this fraction of its column's largest entry (at or below the diagonal) fails
  /// factorize.
  double pivot_floor = 1e-13;

 private:
  struct Column {
    std::size_t upper = 0;  ///< value offset of the first U block (rows in upper_rows_[...])
    std::size_t diagonal = 0;
    std::size_t lower = 0;               ///< value offset of the first L block (rows in lower_rows_)
    int upper_begin = 0, upper_end = 0;  ///< range in upper_rows_: the rows j < k, increasing
    int lower_begin = 0, lower_end = 0;  ///< range in lower_rows_: the rows i > k, increasing
  };
  int nodes_ = 0;
  std::vector<int> perm_;        ///< perm_[k]: the node at position k of the ordering
  std::vector<int> inverse_;     ///< inverse_[node]: its position
  std::vector<int> upper_rows_;  ///< per column, the positions j < k of its U blocks
  std::vector<int> lower_rows_;  ///< per column, the positions i > k of its L blocks
  std::vector<Column> columns_;
  std::vector<std::size_t> slot_;  ///< for each block of A, where it goes in values_
  std::vector<std::size_t> fill_;  ///< the blocks of values_ that no block of A covers
  std::vector<double> values_;     ///< the blocks, column-major 9 × 9 each
  std::vector<int> pivots_;        ///< per column, the row order of its diagonal block's LU
};

}  // namespace heddle::full
