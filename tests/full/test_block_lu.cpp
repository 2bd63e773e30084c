// BlockLU: the solution of a dense LU with partial pivoting (an independent solver) on block-sparse
// matrices whose elimination fills in, on new values of an analyzed pattern, on blocks that are only
// partly stored; and a refusal where a diagonal block cannot be pivoted within itself.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "full/solver/block_lu.hpp"
#include "tests/full/dense_solution.hpp"

using heddle::full::BlockLU;
using heddle::test::relative_error;
using Matrix = Eigen::SparseMatrix<double>;

namespace {

constexpr int kB = BlockLU::kSize;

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
    REQUIRE(BlockLU::applicable(A));
    lu.analyze(A);
    INFO("sparse blocks " << sparse_blocks << ", " << lu.block_count() << " blocks stored");
    CHECK(lu.node_count() == 24);
    // Fill: more blocks than the 24 diagonal ones and the 2 × (24 + 4) coupling ones of A.
    CHECK(lu.block_count() > 24 + 2 * 28);
    REQUIRE(lu.factorize(A));
    Eigen::VectorXd y = b;
    lu.solve(y);
    CHECK(relative_error(A, y, b) < 1e-12);
    // New values on the same pattern: no new analysis needed.
    Matrix B = A;
    for (int k = 0; k < B.nonZeros(); ++k)
      B.valuePtr()[k] *= 1.0 + 0.3 * std::sin(0.7 * k);
    REQUIRE(lu.factorize(B));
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
    BlockLU lu;
    lu.analyze(A);
    REQUIRE(lu.factorize(A));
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
  Matrix A = S.sparseView();
  for (int a = 0; a < 2 * kB; ++a)
    A.coeffRef(a, a) = 0.0;  // stored zeros: the diagonal blocks are in the pattern
  A.makeCompressed();
  REQUIRE(Eigen::FullPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(A)).isInvertible());
  BlockLU lu;
  lu.analyze(A);
  CHECK_FALSE(lu.factorize(A));
}

TEST_CASE("block LU: only square matrices of whole node blocks") {
  CHECK_FALSE(BlockLU::applicable(Matrix(10, 10)));
  CHECK_FALSE(BlockLU::applicable(Matrix(9, 18)));
  Matrix A(18, 18);
  A.makeCompressed();
  CHECK(BlockLU::applicable(A));
}
