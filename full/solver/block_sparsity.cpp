#include "full/solver/block_sparsity.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace heddle::full {

namespace {
/// FNV-1a over a block structure.
std::uint64_t structure_hash(std::span<const int> start, std::span<const int> rows) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (int v : start)
    mix(static_cast<std::uint64_t>(v));
  for (int v : rows)
    mix(static_cast<std::uint64_t>(v));
  return h;
}
}  // namespace

void CouplingGraph::add_clique(std::span<const int> nodes) {
  for (int i : nodes)
    if (i < 0 || i >= node_count_)
      throw std::out_of_range("CouplingGraph::add_clique: node index out of range");
  clique_nodes_.insert(clique_nodes_.end(), nodes.begin(), nodes.end());
  clique_begin_.push_back(clique_nodes_.size());
}

std::vector<std::vector<int>> CouplingGraph::neighbours() const {
  // Per node, then sorted: a contact set couples a few thousand cliques of 6 nodes, and one sort of
  // all their pairs was most of a pattern's cost.
  std::vector<std::vector<int>> out(node_count_);
  for (int i = 0; i < node_count_; ++i)
    out[i].push_back(i);  // keep every diagonal block
  for (std::size_t c = 0; c + 1 < clique_begin_.size(); ++c) {
    const std::span<const int> clique(clique_nodes_.data() + clique_begin_[c],
                                      clique_begin_[c + 1] - clique_begin_[c]);
    for (int j : clique)
      out[j].insert(out[j].end(), clique.begin(), clique.end());
  }
  for (std::vector<int>& rows : out) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  }
  return out;
}

BlockSparsity::BlockSparsity(const CouplingGraph& graph) {
  const std::vector<std::vector<int>> neighbours = graph.neighbours();
  for (const std::vector<int>& rows : neighbours) {
    rows_.insert(rows_.end(), rows.begin(), rows.end());
    if (rows_.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / kBlockArea))
      throw std::length_error("BlockSparsity: too many blocks");
    column_start_.push_back(static_cast<int>(rows_.size()));
  }
  finish();
}

BlockSparsity BlockSparsity::of_pattern(const Eigen::SparseMatrix<double>& A) {
  if (A.rows() != A.cols() || A.rows() % kBlock != 0)
    throw std::invalid_argument("BlockSparsity::of_pattern: not a square matrix of 9 x 9 blocks");
  const int n = static_cast<int>(A.rows() / kBlock);
  std::vector<std::vector<int>> adjacent(n);
  for (int j = 0; j < n; ++j)
    adjacent[j].push_back(j);
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      const int i = static_cast<int>(it.row()) / kBlock, j = c / kBlock;
      adjacent[j].push_back(i), adjacent[i].push_back(j);
    }
  BlockSparsity out;
  for (std::vector<int>& rows : adjacent) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    out.rows_.insert(out.rows_.end(), rows.begin(), rows.end());
    out.column_start_.push_back(static_cast<int>(out.rows_.size()));
  }
  out.finish();
  return out;
}

void BlockSparsity::finish() {
  // Column j's blocks are met in increasing row i; for i > j, block (j, i) is the next unmatched
  // one of column i, whose rows below j have all been matched already.
  const int n = node_count();
  mirror_.assign(rows_.size(), -1);
  std::vector<int> next(column_start_.begin(), column_start_.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int k = column_start_[j]; k < column_start_[j + 1]; ++k) {
      const int i = rows_[k];
      if (i < j) continue;
      const int m = next[i]++;
      assert(rows_[m] == j && "BlockSparsity: the structure is not symmetric");
      mirror_[k] = m, mirror_[m] = k;
    }
  fingerprint_ = structure_hash(column_start_, rows_);
}

int BlockSparsity::block_index(int i, int j) const {
  const int* first = rows_.data() + column_start_[j];
  const int* last = rows_.data() + column_start_[j + 1];
  const int* it = std::lower_bound(first, last, i);
  return it == last || *it != i ? -1 : static_cast<int>(it - rows_.data());
}

BlockMatrix::BlockMatrix(const BlockSparsity& pattern)
    : pattern_(&pattern),
      values_(static_cast<std::size_t>(kBlockArea) * pattern.block_count(), 0.0),
      written_(pattern.block_count(), 0) {}

BlockMatrix::BlockMatrix(const BlockSparsity& pattern, const Eigen::SparseMatrix<double>& A)
    : BlockMatrix(pattern) {
  if (A.rows() != pattern.dof_count() || A.cols() != pattern.dof_count())
    throw std::invalid_argument("BlockMatrix: the matrix does not have the pattern's size");
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const int k = pattern.block_index(r / kBlock, c / kBlock);
      if (k < 0) throw std::invalid_argument("BlockMatrix: an entry outside the pattern");
      at(k, r % kBlock, c % kBlock) += it.value();
      if (it.value() != 0) mark_written(k);
    }
}

void BlockMatrix::clear() {
  for (std::size_t k = 0; k < written_.size(); ++k)
    if (written_[k]) {
      std::fill_n(block(static_cast<int>(k)), kBlockArea, 0.0);
      written_[k] = 0;
    }
}

void BlockMatrix::reset(const BlockSparsity& pattern) {
  clear();  // every value zero (the old pattern is not needed for that)
  pattern_ = &pattern;
  values_.resize(static_cast<std::size_t>(kBlockArea) * pattern.block_count(), 0.0);
  written_.assign(pattern.block_count(), 0);
}

Eigen::SparseMatrix<double> BlockMatrix::to_sparse() const {
  Eigen::SparseMatrix<double> A;
  copy_to_sparse(BlockView::whole(*pattern_), values(), A, false);
  return A;
}

BlockView BlockView::whole(const BlockSparsity& pattern) {
  BlockView v;
  v.start.assign(pattern.column_start().begin(), pattern.column_start().end());
  v.rows.assign(pattern.rows().begin(), pattern.rows().end());
  v.ids.resize(v.rows.size());
  for (std::size_t k = 0; k < v.ids.size(); ++k)
    v.ids[k] = static_cast<int>(k);
  v.fingerprint = pattern.fingerprint();
  return v;
}

void BlockView::stamp() {
  fingerprint = structure_hash(start, rows);
}

void copy_to_sparse(const BlockView& v, const double* values, Eigen::SparseMatrix<double>& A,
                    bool same_structure) {
  const int n = kBlock * v.node_count();
  if (!same_structure || A.rows() != n) {
    A.resize(n, n);
    A.resizeNonZeros(static_cast<Eigen::Index>(kBlockArea) * v.block_count());
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    int e = 0;
    for (int j = 0; j < v.node_count(); ++j)
      for (int b = 0; b < kBlock; ++b) {
        outer[kBlock * j + b] = e;
        for (int p = v.start[j]; p < v.start[j + 1]; ++p)
          for (int r = 0; r < kBlock; ++r)
            inner[e++] = kBlock * v.rows[p] + r;
      }
    outer[n] = e;
  }
  double* a = A.valuePtr();
  for (int j = 0; j < v.node_count(); ++j)
    for (int b = 0; b < kBlock; ++b)
      for (int p = v.start[j]; p < v.start[j + 1]; ++p)
        a = std::copy_n(values + static_cast<std::size_t>(kBlockArea) * v.ids[p] + kBlock * b, kBlock, a);
}

void multiply(const BlockView& A, const double* values, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  y.setZero(x.size());
  for (int j = 0; j < A.node_count(); ++j)
    for (int p = A.start[j]; p < A.start[j + 1]; ++p)
      add_block_product(values + static_cast<std::size_t>(kBlockArea) * A.ids[p], x.data() + kBlock * j,
                        y.data() + kBlock * A.rows[p]);
}

}  // namespace heddle::full
