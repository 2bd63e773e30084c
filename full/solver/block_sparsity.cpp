#include "full/solver/block_sparsity.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace heddle::full {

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

BlockSparsity::BlockSparsity(const CouplingGraph& graph) : neighbours_(graph.neighbours()) {
  column_offset_.resize(neighbours_.size() + 1);
  std::int64_t offset = 0;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the structure
  auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (std::size_t j = 0; j < neighbours_.size(); ++j) {
    column_offset_[j] = offset;
    offset += static_cast<std::int64_t>(kBlock * kBlock) * static_cast<std::int64_t>(neighbours_[j].size());
    mix(neighbours_[j].size());
    for (int i : neighbours_[j])
      mix(static_cast<std::uint64_t>(i));
  }
  column_offset_.back() = offset;
  fingerprint_ = h;
}

BlockRef BlockSparsity::block(int i, int j) const {
  const auto& rows = neighbours_[j];
  const auto it = std::lower_bound(rows.begin(), rows.end(), i);
  if (it == rows.end() || *it != i) return {};
  const std::int64_t stride = kBlock * static_cast<std::int64_t>(rows.size());
  return {column_offset_[j] + kBlock * (it - rows.begin()), stride};
}

Eigen::SparseMatrix<double> BlockSparsity::make_matrix() const {
  const int n = dof_count();
  const std::int64_t nnz = column_offset_.back();
  if (nnz > std::numeric_limits<int>::max()) throw std::length_error("BlockSparsity: too many non-zeros");
  Eigen::SparseMatrix<double> A(n, n);
  A.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  for (std::size_t j = 0; j < neighbours_.size(); ++j) {
    const auto& rows = neighbours_[j];
    for (int b = 0; b < kBlock; ++b) {
      std::int64_t k = column_offset_[j] + b * kBlock * static_cast<std::int64_t>(rows.size());
      outer[kBlock * j + b] = static_cast<int>(k);
      for (int i : rows)
        for (int a = 0; a < kBlock; ++a)
          inner[k++] = kBlock * i + a;
    }
  }
  outer[n] = static_cast<int>(nnz);
  std::fill(A.valuePtr(), A.valuePtr() + nnz, 0.0);
  return A;
}

TangentScatter::TangentScatter(const BlockSparsity& pattern, Eigen::SparseMatrix<double>& matrix)
    : pattern_(pattern), values_(matrix.valuePtr()) {
  assert(matrix.rows() == pattern.dof_count() && matrix.isCompressed());
}

}  // namespace heddle::full
