// Block sparsity and scatter (full/solver/block_sparsity.hpp) against a dense assembly.

#include <catch2/catch.hpp>
#include <vector>

#include "full/solver/block_sparsity.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

TEST_CASE("scatter into the block pattern equals dense assembly", "[full][block_sparsity]") {
  const int nodes = 7;
  const std::vector<std::vector<int>> elements = {{0, 1, 2}, {2, 3, 4}, {6, 1}, {5}, {4, 6, 0}};
  CouplingGraph graph(nodes);
  for (const auto& e : elements)
    graph.add_clique(e);
  const BlockSparsity pattern(graph);
  Eigen::SparseMatrix<double> K = pattern.make_matrix();
  TangentScatter scatter(pattern, K);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(9 * nodes, 9 * nodes);
  for (const auto& e : elements) {
    const int n = static_cast<int>(e.size());
    Eigen::MatrixXd Ke(9 * n, 9 * n);
    for (int i = 0; i < Ke.size(); ++i)
      Ke.data()[i] = heddle::test::uniform(-1, 1);
    scatter.add(e, Ke);
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q)
        dense.block(9 * e[p], 9 * e[q], 9, 9) += Ke.block(9 * p, 9 * q, 9, 9);
  }
  CHECK((Eigen::MatrixXd(K) - dense).norm() <= 1e-14 * dense.norm());
  CHECK(pattern.block(3, 6).base == -1);  // 3 and 6 share no element
  CHECK(pattern.block(5, 5).base >= 0);
  // Same graph, same fingerprint; another graph, another one.
  CouplingGraph other(nodes);
  for (const auto& e : elements)
    other.add_clique(e);
  CHECK(BlockSparsity(other).fingerprint() == pattern.fingerprint());
  other.add_clique(std::vector<int>{3, 6});
  CHECK(BlockSparsity(other).fingerprint() != pattern.fingerprint());
}
