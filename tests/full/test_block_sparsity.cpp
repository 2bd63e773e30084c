// Block sparsity, the block matrix and its scatter (full/solver/block_sparsity.hpp) against a dense
// assembly.

#include <catch2/catch.hpp>
#include <vector>

#include "full/solver/block_sparsity.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

namespace {
Eigen::MatrixXd random_matrix(int rows, int cols) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < M.size(); ++i)
    M.data()[i] = heddle::test::uniform(-1, 1);
  return M;
}
}  // namespace

TEST_CASE("scatter into the block pattern equals dense assembly", "[full][block_sparsity]") {
  const int nodes = 7;
  const std::vector<std::vector<int>> elements = {{0, 1, 2}, {2, 3, 4}, {6, 1}, {5}, {4, 6, 0}};
  CouplingGraph graph(nodes);
  for (const auto& e : elements)
    graph.add_clique(e);
  const BlockSparsity pattern(graph);
  BlockMatrix K(pattern);
  TangentScatter scatter(K);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(9 * nodes, 9 * nodes);
  for (const auto& e : elements) {
    const int n = static_cast<int>(e.size());
    const Eigen::MatrixXd Ke = random_matrix(9 * n, 9 * n);
    scatter.add(e, Ke);
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q)
        dense.block(9 * e[p], 9 * e[q], 9, 9) += Ke.block(9 * p, 9 * q, 9, 9);
  }
  CHECK((Eigen::MatrixXd(K.to_sparse()) - dense).norm() <= 1e-14 * dense.norm());
  CHECK(pattern.block_index(3, 6) == -1);  // 3 and 6 share no element
  CHECK(pattern.block_index(5, 5) >= 0);
  // Mirrors: block (i, j) ↔ (j, i).
  for (int j = 0; j < nodes; ++j)
    for (int k = pattern.column_start()[j]; k < pattern.column_start()[j + 1]; ++k)
      CHECK(pattern.mirror(k) == pattern.block_index(j, pattern.rows()[k]));
  // The product over the whole view is the dense one.
  const Eigen::VectorXd x = random_matrix(9 * nodes, 1);
  Eigen::VectorXd y;
  multiply(BlockView::whole(pattern), K.values(), x, y);
  CHECK((y - dense * x).norm() <= 1e-14 * (dense * x).norm());
  // The same structure read back from the scalar matrix.
  CHECK(BlockSparsity::of_pattern(K.to_sparse()).fingerprint() == pattern.fingerprint());
  // Same graph, same fingerprint; another graph, another one.
  CouplingGraph other(nodes);
  for (const auto& e : elements)
    other.add_clique(e);
  CHECK(BlockSparsity(other).fingerprint() == pattern.fingerprint());
  other.add_clique(std::vector<int>{3, 6});
  CHECK(BlockSparsity(other).fingerprint() != pattern.fingerprint());
}

TEST_CASE("a block matrix records the blocks written and clears them", "[full][block_sparsity]") {
  CouplingGraph graph(4);
  graph.add_clique(std::vector<int>{0, 1});
  graph.add_clique(std::vector<int>{2, 3});  // declared, never written (an open contact)
  const BlockSparsity pattern(graph);
  BlockMatrix K(pattern);
  TangentScatter scatter(K);
  scatter.add(std::vector<int>{0, 1}, random_matrix(18, 18));
  int written = 0;
  for (int k = 0; k < pattern.block_count(); ++k)
    written += K.written(k);
  CHECK(written == 4);
  CHECK(K.written(pattern.block_index(1, 0)));
  CHECK_FALSE(K.written(pattern.block_index(3, 2)));
  CHECK_FALSE(K.written(pattern.block_index(2, 2)));
  K.clear();
  CHECK(K.to_sparse().norm() == 0.0);
  for (int k = 0; k < pattern.block_count(); ++k)
    CHECK_FALSE(K.written(k));
  // A scalar matrix taken as blocks: the blocks holding a nonzero entry count as written.
  Eigen::SparseMatrix<double> A(36, 36);
  A.insert(0, 0) = 1.0, A.insert(20, 30) = 2.0, A.insert(30, 20) = 0.0;
  A.makeCompressed();
  const BlockSparsity from_a = BlockSparsity::of_pattern(A);
  const BlockMatrix KA(from_a, A);
  CHECK(from_a.block_count() == 4 + 2);  // the diagonal blocks and (2, 3), (3, 2)
  CHECK(KA.written(from_a.block_index(2, 3)));
  CHECK_FALSE(KA.written(from_a.block_index(3, 2)));
  CHECK((Eigen::MatrixXd(KA.to_sparse()) - Eigen::MatrixXd(A)).norm() == 0.0);
}
