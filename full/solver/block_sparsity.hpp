#pragma once
/// \file block_sparsity.hpp
/// Sparse tangent with dense 9 x 9 node blocks, and the scatter of element matrices into it.
///
/// Every node carries kNodeDofs = 9 DOFs and every element couples all DOFs of its nodes, so the
/// pattern is the node graph with dense blocks. Column 9j+b of the CSC matrix holds, for each neighbour
/// i of node j in increasing order, the rows 9i..9i+8; the entry (9i+a, 9j+b) therefore sits at
///
///     values[ block(i, j).base + b * block(i, j).stride + a ].
///
/// The pattern is built once per coupling graph; the symbolic factorization is reused while it lasts.
///
/// Example:
///   CouplingGraph g(n_nodes);  g.add_clique(element_nodes);
///   BlockSparsity pattern(g);
///   TangentScatter K(pattern);  K.add(element_nodes, Ke);

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

namespace heddle::full {

inline constexpr int kBlock = 9;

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

struct BlockRef {
  std::int64_t base = -1;   ///< index of entry (9i, 9j) in the value array; -1 when absent
  std::int64_t stride = 0;  ///< distance between consecutive columns of the block
};

class BlockSparsity {
 public:
  explicit BlockSparsity(const CouplingGraph& graph);

  int node_count() const { return static_cast<int>(neighbours_.size()); }
  int dof_count() const { return kBlock * node_count(); }
  /// Where block (row node i, column node j) lives; base == -1 if the nodes are not coupled.
  BlockRef block(int i, int j) const;
  /// A matrix with this structure and zero values.
  Eigen::SparseMatrix<double> make_matrix() const;
  /// Identifies the structure: equal revisions mean equal patterns (for symbolic reuse).
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  std::vector<std::vector<int>> neighbours_;  // sorted rows per column node
  std::vector<std::int64_t> column_offset_;   // value index of column 9j
  std::uint64_t fingerprint_ = 0;
};

/// Accumulates element matrices into the values of a matrix that has the BlockSparsity's structure.
class TangentScatter {
 public:
  TangentScatter(const BlockSparsity& pattern, Eigen::SparseMatrix<double>& matrix);
  /// Adds a dense (9 n) x (9 n) matrix coupling the n given nodes.
  template <class Matrix>
  void add(std::span<const int> nodes, const Matrix& Ke);
  /// Adds a 9 x 9 block at (row node i, column node j); the block must be in the pattern.
  template <class Matrix>
  void add_block(int i, int j, const Matrix& block, int row0 = 0, int col0 = 0);
  const BlockSparsity& pattern() const { return pattern_; }

 private:
  const BlockSparsity& pattern_;
  double* values_;
};

template <class Matrix>
void TangentScatter::add_block(int i, int j, const Matrix& Ke, int row0, int col0) {
  const BlockRef ref = pattern_.block(i, j);
  assert(ref.base >= 0 && "TangentScatter: block outside the pattern");
  for (int b = 0; b < kBlock; ++b) {
    double* column = values_ + ref.base + b * ref.stride;
    for (int a = 0; a < kBlock; ++a)
      column[a] += Ke(row0 + a, col0 + b);
  }
}

template <class Matrix>
void TangentScatter::add(std::span<const int> nodes, const Matrix& Ke) {
  const int n = static_cast<int>(nodes.size());
  for (int q = 0; q < n; ++q)
    for (int p = 0; p < n; ++p)
      add_block(nodes[p], nodes[q], Ke, kBlock * p, kBlock * q);
}

}  // namespace heddle::full
