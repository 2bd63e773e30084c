#pragma once
/// \file block_sparsity.hpp
/// Sparse tangent of dense 9 x 9 node blocks, and the scatter of element matrices into it.
///
/// Every node carries kNodeDofs = 9 DOFs and every element couples all DOFs of its nodes, so the
/// pattern is the node graph with dense blocks. The blocks are numbered by block column (column node
/// j, its row nodes i in increasing order) and stored one after the other, each column-major: the
/// entry (9i+a, 9j+b) sits at
///
///     values[81 * block_index(i, j) + 9 b + a].
///
/// A BlockMatrix remembers which blocks some element wrote since it was last cleared: an open
/// contact element writes nothing, so the blocks it declared stay untouched, and the linear solver
/// leaves them out (linear_solver.hpp) without reading their values. The pattern is built once per
/// coupling graph; the symbolic factorization is reused while it lasts.
///
/// Example:
///   CouplingGraph g(n_nodes);  g.add_clique(element_nodes);
///   BlockSparsity pattern(g);
///   BlockMatrix K(pattern);
///   TangentScatter scatter(K);  scatter.add(element_nodes, Ke);

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

namespace heddle::full {

inline constexpr int kBlock = 9;
inline constexpr int kBlockArea = kBlock * kBlock;

/// The node graph: which nodes are coupled by some element.
class CouplingGraph {
 public:
  explicit CouplingGraph(int node_count) : node_count_(node_count) {}
  /// Couples every pair of the given nodes (and each node with itself).
  void add_clique(std::span<const int> nodes);
  int node_count() const { return node_count_; }
  /// For each node, the nodes coupled with it (itself included), sorted and unique.
  std::vector<std::vector<int>> neighbours() const;

 private:
  int node_count_;
  std::vector<int> clique_nodes_;             // the cliques' nodes, one after the other
  std::vector<std::size_t> clique_begin_{0};  // where each clique starts in clique_nodes_, and the end
};

/// The block structure of a coupling graph: symmetric, every diagonal block present.
class BlockSparsity {
 public:
  explicit BlockSparsity(const CouplingGraph& graph);
  /// The node graph of a square matrix's stored entries (symmetrized), for matrices assembled
  /// elsewhere (tests, the linear solver's scalar entry point). Its size must be a multiple of 9.
  static BlockSparsity of_pattern(const Eigen::SparseMatrix<double>& A);

  int node_count() const { return static_cast<int>(column_start_.size()) - 1; }
  int dof_count() const { return kBlock * node_count(); }
  int block_count() const { return column_start_.back(); }
  /// Index of block (row node i, column node j); -1 if the nodes are not coupled.
  int block_index(int i, int j) const;
  /// Blocks column_start()[j] .. column_start()[j + 1] - 1 make block column j; rows()[k] is the
  /// row node of block k.
  std::span<const int> column_start() const { return column_start_; }
  std::span<const int> rows() const { return rows_; }
  /// The index of block (j, i) for block k = (i, j).
  int mirror(int k) const { return mirror_[k]; }
  /// Identifies the structure: equal fingerprints mean equal patterns (for symbolic reuse).
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  BlockSparsity() = default;
  void finish();  // mirror_ and fingerprint_ from column_start_ and rows_

  std::vector<int> column_start_{0};
  std::vector<int> rows_;
  std::vector<int> mirror_;
  std::uint64_t fingerprint_ = 0;
};

/// Values on a BlockSparsity (which must outlive it), with the record of the blocks written.
class BlockMatrix {
 public:
  BlockMatrix() = default;
  explicit BlockMatrix(const BlockSparsity& pattern);
  /// The values of a scalar matrix whose pattern has this structure (BlockSparsity::of_pattern);
  /// every block holding a nonzero entry counts as written.
  BlockMatrix(const BlockSparsity& pattern, const Eigen::SparseMatrix<double>& A);

  const BlockSparsity& pattern() const { return *pattern_; }
  int dof_count() const { return pattern_->dof_count(); }
  double* block(int k) { return values_.data() + static_cast<std::size_t>(kBlockArea) * k; }
  const double* values() const { return values_.data(); }
  double* values() { return values_.data(); }
  /// Entry (row, col) of block k, column-major.
  double& at(int k, int row, int col) { return block(k)[kBlock * col + row]; }
  bool written(int k) const { return written_[k] != 0; }
  void mark_written(int k) { written_[k] = 1; }
  /// Zeroes the blocks written since the last clear and forgets them: all values are zero after.
  void clear();
  /// A zero matrix on another pattern (which must outlive it), in the storage of this one: only the
  /// blocks written are zeroed, and memory is allocated only when the new pattern is larger.
  void reset(const BlockSparsity& pattern);
  /// The scalar matrix (CSC, every block of the pattern stored whole).
  Eigen::SparseMatrix<double> to_sparse() const;

 private:
  const BlockSparsity* pattern_ = nullptr;
  std::vector<double> values_;
  std::vector<unsigned char> written_;
};

/// Accumulates element matrices into a BlockMatrix.
class TangentScatter {
 public:
  explicit TangentScatter(BlockMatrix& matrix) : matrix_(matrix) {}
  /// Adds a dense (9 n) x (9 n) matrix coupling the n given nodes.
  template <class Matrix>
  void add(std::span<const int> nodes, const Matrix& Ke);
  /// Adds a 9 x 9 block at (row node i, column node j); the block must be in the pattern.
  template <class Matrix>
  void add_block(int i, int j, const Matrix& block, int row0 = 0, int col0 = 0);
  const BlockSparsity& pattern() const { return matrix_.pattern(); }

 private:
  BlockMatrix& matrix_;
};

template <class Matrix>
void TangentScatter::add_block(int i, int j, const Matrix& Ke, int row0, int col0) {
  const int k = matrix_.pattern().block_index(i, j);
  assert(k >= 0 && "TangentScatter: block outside the pattern");
  double* v = matrix_.block(k);
  for (int b = 0; b < kBlock; ++b)
    for (int a = 0; a < kBlock; ++a)
      v[kBlock * b + a] += Ke(row0 + a, col0 + b);
  matrix_.mark_written(k);
}

template <class Matrix>
void TangentScatter::add(std::span<const int> nodes, const Matrix& Ke) {
  const int n = static_cast<int>(nodes.size());
  for (int q = 0; q < n; ++q)
    for (int p = 0; p < n; ++p)
      add_block(nodes[p], nodes[q], Ke, kBlock * p, kBlock * q);
}

/// A subset of a BlockMatrix's blocks that is itself a block matrix (the linear solver's pruned
/// tangent): block column j holds the blocks start[j] .. start[j + 1] - 1, with row nodes rows[p]
/// (increasing) and values at values + 81 * ids[p] of the BlockMatrix.
struct BlockView {
  std::vector<int> start{0};
  std::vector<int> rows;
  std::vector<int> ids;
  std::uint64_t fingerprint = 0;  ///< of start and rows (not ids): equal structures, equal fingerprints

  int node_count() const { return static_cast<int>(start.size()) - 1; }
  int block_count() const { return static_cast<int>(rows.size()); }
  /// Every block of a pattern.
  static BlockView whole(const BlockSparsity& pattern);
  /// fingerprint from start and rows.
  void stamp();
};

/// A = the view v of `values` as a scalar CSC matrix, each block stored whole. With
/// same_structure, A already has v's structure (from an earlier call) and only its values are set.
void copy_to_sparse(const BlockView& v, const double* values, Eigen::SparseMatrix<double>& A,
                    bool same_structure);
/// y += s B x for a column-major 9 × 9 block B, column by column (axpys of length 9, which the
/// compiler vectorizes; Eigen's fixed-size products took its general kernel or went row by row).
inline void add_block_product(const double* __restrict B, const double* __restrict x, double* __restrict y,
                              double s = 1) {
  for (int c = 0; c < kBlock; ++c) {
    const double xc = s * x[c];
    for (int r = 0; r < kBlock; ++r)
      y[r] += B[kBlock * c + r] * xc;
  }
}

/// W -= L U for column-major 9 × 9 blocks, W distinct from L and U.
inline void subtract_block_product(const double* __restrict L, const double* __restrict U,
                                   double* __restrict W) {
  for (int c = 0; c < kBlock; ++c)
    for (int k = 0; k < kBlock; ++k) {
      const double u = U[kBlock * c + k];
      for (int r = 0; r < kBlock; ++r)
        W[kBlock * c + r] -= L[kBlock * k + r] * u;
    }
}

/// y = A x for the view A of `values`.
void multiply(const BlockView& A, const double* values, const Eigen::VectorXd& x, Eigen::VectorXd& y);

}  // namespace heddle::full
