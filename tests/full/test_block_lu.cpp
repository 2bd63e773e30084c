// BlockLU: the solution of a dense LU with partial pivoting (an independent solver) on block-sparse
// matrices whose elimination fills in, on new values of an analyzed structure, on blocks that are
// only partly filled, on a view that leaves blocks out; and a refusal where a diagonal block cannot
// be pivoted within itself.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <memory>
#include <random>
#include <stdexcept>

#include "full/solver/block_lu.hpp"
#include "tests/full/dense_solution.hpp"

using heddle::full::BlockLU;
using heddle::full::BlockMatrix;
using heddle::full::BlockSparsity;
using heddle::full::BlockView;
using heddle::test::relative_error;
using Matrix = Eigen::SparseMatrix<double>;

namespace {

constexpr int kB = BlockLU::kSize;

/// A scalar matrix taken as 9 × 9 blocks, all of them in the view.
struct Blocks {
  explicit Blocks(const Matrix& A)
      : pattern(std::make_unique<BlockSparsity>(BlockSparsity::of_pattern(A))),
        matrix(*pattern, A),
        view(BlockView::whole(*pattern)) {}
  std::unique_ptr<BlockSparsity> pattern;
  BlockMatrix matrix;
  BlockView view;
};

/// Nodes on a ring with a few chords (so that elimination fills in), each coupling a dense
/// unsymmetric 9 × 9 block and its mirror block with other values; the diagonal blocks dominate.
/// With `sparse_blocks`, some entries inside the off-diagonal blocks are left out of the pattern
/// (together with their mirrors, so the pattern stays structurally symmetric).
Matrix ring_matrix(int nodes, unsigned seed, bool sparse_blocks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < nodes; ++i)
    edges.emplace_back(i, (i + 1) % nodes);
  for (int i = 0; i + nodes / 2 < nodes; i += 3)
    edges.emplace_back(i, i + nodes / 2);
  std::vector<Eigen::Triplet<double>> t;
  for (auto [i, j] : edges)
    for (int a = 0; a < kB; ++a)
      for (int b = 0; b < kB; ++b) {
        if (sparse_blocks && (a + 2 * b + i) % 4 == 0) continue;
        t.emplace_back(kB * i + a, kB * j + b, u(rng));
        t.emplace_back(kB * j + b, kB * i + a, u(rng));
      }
  for (int i = 0; i < nodes; ++i)
    for (int a = 0; a < kB; ++a)
      for (int b = 0; b < kB; ++b)
        t.emplace_back(kB * i + a, kB * i + b, (a == b ? 40.0 * (1 + i % 5) : 0.0) + u(rng));
  Matrix A(kB * nodes, kB * nodes);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

}  // namespace

TEST_CASE("block LU: the solution of a dense LU on block-sparse matrices that fill in") {
  for (bool sparse_blocks : {false, true}) {
    const Matrix A = ring_matrix(24, 5, sparse_blocks);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
    BlockLU lu;
    const Blocks a(A);
    lu.analyze(a.view);
    INFO("sparse blocks " << sparse_blocks << ", " << lu.block_count() << " blocks stored");
    CHECK(lu.node_count() == 24);
    // Fill: more blocks than the 24 diagonal ones and the 2 × (24 + 4) coupling ones of A.
    CHECK(lu.block_count() > 24 + 2 * 28);
    REQUIRE(lu.factorize(a.view, a.matrix.values()));
    Eigen::VectorXd y = b;
    lu.solve(y);
    CHECK(relative_error(A, y, b) < 1e-12);
    // New values on the same pattern: no new analysis needed.
    Matrix B = A;
    for (int k = 0; k < B.nonZeros(); ++k)
      B.valuePtr()[k] *= 1.0 + 0.3 * std::sin(0.7 * k);
    const BlockMatrix b_values(*a.pattern, B);
    REQUIRE(lu.factorize(a.view, b_values.values()));
    y = b;
    lu.solve(y);
    CHECK(relative_error(B, y, b) < 1e-12);
  }
}

TEST_CASE("block LU: pivots within a diagonal block, refuses one that is singular") {
  // Two nodes. The first diagonal block needs row exchanges (its leading entry is zero), which
  // partial pivoting within the block handles.
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2 * kB, 2 * kB);
  for (int a = 0; a < kB; ++a) {
    D(a, (a + 1) % kB) = 2.0 + a;  // a permutation times a diagonal: zero diagonal, regular
    D(kB + a, kB + a) = 3.0;
    D(a, kB + a) = 0.5, D(kB + a, a) = -0.25;
  }
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2 * kB, 1.0, 3.0);
  {
    const Matrix A = D.sparseView();
    const Blocks a(A);
    BlockLU lu;
    lu.analyze(a.view);
    REQUIRE(lu.factorize(a.view, a.matrix.values()));
    Eigen::VectorXd y = b;
    lu.solve(y);
    CHECK(relative_error(A, y, b) < 1e-13);
  }
  // [[0, I], [I, 0]] is regular, but both diagonal blocks are zero: without exchanges between
  // blocks it cannot be factorized, whichever the block order, and factorize says so (the caller
  // then pivots across blocks).
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2 * kB, 2 * kB);
  S.topRightCorner(kB, kB).setIdentity();
  S.bottomLeftCorner(kB, kB).setIdentity();
  const Matrix A = S.sparseView();
  REQUIRE(Eigen::FullPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(A)).isInvertible());
  const Blocks a(A);  // every diagonal block is in a pattern, zero here
  BlockLU lu;
  lu.analyze(a.view);
  CHECK_FALSE(lu.factorize(a.view, a.matrix.values()));
}

TEST_CASE("block LU: a view that leaves blocks out is the matrix without them") {
  // The ring's coupling blocks between nodes 0 and 1 left out of the view (as an open contact's
  // blocks are): the factorization is that of the matrix without them.
  const Matrix A = ring_matrix(12, 3, false);
  const Blocks a(A);
  BlockView view;
  Matrix expected = A;
  for (int j = 0; j < a.pattern->node_count(); ++j) {
    for (int k = a.pattern->column_start()[j]; k < a.pattern->column_start()[j + 1]; ++k) {
      const int i = a.pattern->rows()[k];
      if ((i == 0 && j == 1) || (i == 1 && j == 0)) {
        for (int c = 0; c < kB; ++c)
          for (int r = 0; r < kB; ++r)
            expected.coeffRef(kB * i + r, kB * j + c) = 0.0;
        continue;
      }
      view.rows.push_back(i), view.ids.push_back(k);
    }
    view.start.push_back(static_cast<int>(view.rows.size()));
  }
  view.stamp();
  CHECK(view.fingerprint != a.view.fingerprint);
  BlockLU lu;
  lu.analyze(view);
  REQUIRE(lu.factorize(view, a.matrix.values()));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  Eigen::VectorXd y = b;
  lu.solve(y);
  CHECK(relative_error(expected, y, b) < 1e-12);
  // A view of another structure than the analyzed one is refused.
  CHECK_THROWS_AS(lu.factorize(a.view, a.matrix.values()), std::invalid_argument);
}

TEST_CASE("block LU: only square matrices of whole node blocks") {
  CHECK_THROWS_AS(BlockSparsity::of_pattern(Matrix(10, 10)), std::invalid_argument);
  CHECK_THROWS_AS(BlockSparsity::of_pattern(Matrix(9, 18)), std::invalid_argument);
  CHECK(BlockSparsity::of_pattern(Matrix(18, 18)).block_count() == 2);
}
