// SparseLinearSolver: every path gives the solution of a dense LU (an independent solver) on small
// matrices built to take that path.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <string>

#include "full/solver/linear_solver.hpp"
#include "tests/full/dense_solution.hpp"

using heddle::full::SparseLinearSolver;
using heddle::test::relative_error;
using Matrix = Eigen::SparseMatrix<double>;

namespace {

/// A banded stiffness-like matrix: a chain of springs with strongly varying stiffness (1 to 1e7, as
/// steel next to yarn) plus a skew part of relative size `skew` on the same structurally symmetric
/// pattern; `indefinite` flips the sign of one soft diagonal entry.
Matrix chain(int n, double skew, bool indefinite) {
  auto stiffness = [n](int i) { return std::pow(10.0, 7.0 * ((i * 37) % n) / double(n)); };
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(n);
  auto couple = [&](int i, int j, double k, double w) {
    t.emplace_back(i, j, -k + w), t.emplace_back(j, i, -k - w);
    row_sum[i] += k, row_sum[j] += k;
  };
  for (int i = 0; i + 1 < n; ++i)
    couple(i, i + 1, stiffness(i), skew * stiffness(i) * ((i % 3) - 1));
  for (int i = 0; i + 3 < n; ++i)
    couple(i, i + 3, 0.1 * stiffness(i), 0.0);
  for (int i = 0; i < n; ++i)  // diagonally dominant: definite, however wide the stiffness range
    t.emplace_back(i, i, (indefinite && i == n / 2 ? -1.0 : 1.0) * 1.05 * row_sum[i]);
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

}  // namespace

TEST_CASE("linear solver: symmetric definite, indefinite and unsymmetric tangents") {
  const int n = 120;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  SECTION("symmetric positive definite: Cholesky") {
    const Matrix A = chain(n, 0, false);
    SparseLinearSolver ls;
    REQUIRE(ls.factorize(A, 1, true));
    CHECK(relative_error(A, ls.solve(b), b) < 1e-9);
    CHECK(std::string(ls.method()).find("LLt") != std::string::npos);
  }
  SECTION("symmetric indefinite: LDLt") {
    const Matrix A = chain(n, 0, true);
    SparseLinearSolver ls;
    REQUIRE(ls.factorize(A, 1, true));
    CHECK(relative_error(A, ls.solve(b), b) < 1e-9);
    CHECK(std::string(ls.method()).find("LDLt") != std::string::npos);
  }
  SECTION("unsymmetric (friction-like skew part): GMRES on the symmetric part's LDLt") {
    for (double skew : {1e-6, 1e-2, 0.3}) {
      const Matrix A = chain(n, skew, true);
      SparseLinearSolver ls;
      ls.set_unsymmetric_method(SparseLinearSolver::Unsymmetric::gmres_on_symmetric_part);
      REQUIRE(ls.factorize(A, 7, false));
      const Eigen::VectorXd y = ls.solve(b);
      INFO("skew " << skew << ", " << ls.krylov_iterations << " GMRES iterations");
      CHECK(relative_error(A, y, b) < 1e-8);
      // The true residual, not a preconditioned one, meets the tolerance (Newton stalls at the
      // linear residual otherwise).
      CHECK((b - A * y).norm() <= 1e-10 * b.norm());
      CHECK(ls.lu_fallbacks == 0);
      CHECK(std::string(ls.method()).find("GMRES") != std::string::npos);
      // A second matrix on the same pattern reuses the analysis and still solves exactly.
      const Matrix B = 2.0 * A;
      REQUIRE(ls.factorize(B, 7, false));
      CHECK(relative_error(B, ls.solve(b), b) < 1e-8);
      CHECK(ls.analyses == 1);
    }
  }
  SECTION("automatic: block LU on whole 9 x 9 node blocks, KLU otherwise") {
    const int nb = 117;  // 13 node blocks
    const Matrix A = chain(nb, 0.3, false);
    const Eigen::VectorXd bb = Eigen::VectorXd::LinSpaced(nb, -1.0, 2.0);
    SparseLinearSolver ls;
    REQUIRE(ls.factorize(A, 7, false));
    CHECK(std::string(ls.method()) == "block LU");
    const Eigen::VectorXd y = ls.solve(bb);
    CHECK(relative_error(A, y, bb) < 1e-9);
    CHECK((bb - A * y).norm() <= 1e-10 * bb.norm());
    const Matrix B = 2.0 * A;
    REQUIRE(ls.factorize(B, 7, false));
    CHECK(relative_error(B, ls.solve(bb), bb) < 1e-9);
    CHECK(ls.analyses == 1);
    CHECK(ls.lu_fallbacks == 0);
    SparseLinearSolver other;
    const Matrix C = chain(n, 0.3, false);  // 120 rows: not whole blocks
    REQUIRE(other.factorize(C, 7, false));
    CHECK(std::string(other.method()) == "KLU LU");
    CHECK(relative_error(C, other.solve(b), b) < 1e-9);
  }
  SECTION("automatic: a diagonal block that cannot be pivoted within itself goes to KLU") {
    // [[0, I], [I, 0]] (9 x 9 blocks) is regular, but both diagonal blocks are zero, whichever the
    // block order.
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(18, 18);
    S.topRightCorner(9, 9).setIdentity();
    S.bottomLeftCorner(9, 9).setIdentity();
    for (int a = 0; a < 18; ++a)
      S(a, a) = 1e-300;  // stored, so that the pattern holds the diagonal blocks
    const Matrix A = S.sparseView(1.0, 1e-320);
    const Eigen::VectorXd b2 = Eigen::VectorXd::LinSpaced(18, 1.0, 3.0);
    SparseLinearSolver ls;
    REQUIRE(ls.factorize(A, 7, false));
    CHECK(std::string(ls.method()) == "KLU LU");
    CHECK(ls.lu_fallbacks == 1);
    CHECK(relative_error(A, ls.solve(b2), b2) < 1e-12);
    // Nearly singular instead (1e-12 on the diagonal blocks): whichever way the solve goes (the block
    // LU refined, or KLU when refinement cannot bring the residual down), it is the dense LU's.
    for (int a = 0; a < 18; ++a)
      S(a, a) = 1e-12;
    const Matrix N = S.sparseView(1.0, 1e-320);
    SparseLinearSolver ln;
    REQUIRE(ln.factorize(N, 7, false));
    INFO(ln.method());
    CHECK(relative_error(N, ln.solve(b2), b2) < 1e-9);
  }
  SECTION("unsymmetric pattern: block LU, KLU or UMFPACK LU") {
    for (int size : {117, n}) {
      Matrix A = chain(size, 0.1, false);
      A.coeffRef(0, size - 1) = 3.0;  // no mirror entry at (size-1, 0)
      A.makeCompressed();
      const Eigen::VectorXd bs = Eigen::VectorXd::LinSpaced(size, -1.0, 2.0);
      SparseLinearSolver ls;
      REQUIRE(ls.factorize(A, 3, false));
      CHECK(relative_error(A, ls.solve(bs), bs) < 1e-9);
      CHECK(std::string(ls.method()) == (size % 9 == 0 ? "block LU" : "KLU LU"));
      SparseLinearSolver lu;
      lu.set_unsymmetric_method(SparseLinearSolver::Unsymmetric::umfpack);
      REQUIRE(lu.factorize(A, 3, false));
      CHECK(relative_error(A, lu.solve(bs), bs) < 1e-9);
      CHECK(std::string(lu.method()) == "UMFPACK LU");
    }
  }
}

TEST_CASE("linear solver: unsymmetric tangents by KLU LU, its row order kept while the pivots stay sound") {
  const int n = 120;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  for (double skew : {1e-6, 1e-2, 0.3}) {
    const Matrix A = chain(n, skew, true);
    SparseLinearSolver ls;
    ls.set_unsymmetric_method(SparseLinearSolver::Unsymmetric::klu);
    REQUIRE(ls.factorize(A, 7, false));
    const Eigen::VectorXd y = ls.solve(b);
    INFO("skew " << skew);
    CHECK(std::string(ls.method()) == "KLU LU");
    CHECK(relative_error(A, y, b) < 1e-9);
    CHECK((b - A * y).norm() <= 1e-10 * b.norm());
    // Other values on the same pattern: the analysis is kept (and the pivots too, where they stay
    // sound), the solution is still that of a dense LU.
    Matrix B = A;
    for (int k = 0; k < B.nonZeros(); ++k)
      B.valuePtr()[k] *= 1.0 + 0.3 * std::sin(0.7 * k);
    REQUIRE(ls.factorize(B, 7, false));
    CHECK(relative_error(B, ls.solve(b), b) < 1e-9);
    CHECK(ls.analyses == 1);
  }
  SECTION("a matrix whose first pivot has become tiny, on the pattern of one factorized before") {
    const Matrix A = chain(n, 0.01, false);
    SparseLinearSolver ls;
    ls.set_unsymmetric_method(SparseLinearSolver::Unsymmetric::klu);
    REQUIRE(ls.factorize(A, 7, false));
    // B's first diagonal entry is now tiny against its column. Whichever way the factorization goes
    // (the kept row order, refined, or a pivoting one when the pivot check says so), the solution
    // is the dense LU's.
    Matrix B = A;
    B.coeffRef(0, 0) *= 1e-17;
    REQUIRE(ls.factorize(B, 7, false));
    CHECK(relative_error(B, ls.solve(b), b) < 1e-9);
  }
  SECTION("a matrix whose first pivot has become exactly zero, on the pattern of one factorized before") {
    const Matrix A = chain(n, 0.01, false);
    SparseLinearSolver ls;
    ls.set_unsymmetric_method(SparseLinearSolver::Unsymmetric::klu);
    REQUIRE(ls.factorize(A, 7, false));
    Matrix B = A;
    B.coeffRef(0, 0) = 0.0;
    REQUIRE(ls.factorize(B, 7, false));
    const Eigen::VectorXd y = ls.solve(b);
    // The kept row order would divide by the zero: klu_refactor reports it and KLU pivots again, so
    // KLU solves it (no fallback to UMFPACK). Measured: this holds with the pivot check off,
    // so this section does not test that check.
    REQUIRE(y.allFinite());
    CHECK(relative_error(B, y, b) < 1e-9);
    CHECK(std::string(ls.method()) == "KLU LU");
    CHECK(ls.lu_fallbacks == 0);
  }
}

TEST_CASE("linear solver: couplings stored as zeros are left out of the factorization") {
  const int n = 120;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  // A chain whose pattern also holds zero entries coupling far nodes (as an open contact's blocks),
  // one of them with a nonzero mirror (a one-sided coupling, which must be kept).
  const Matrix chained = chain(n, 0.01, false);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < chained.outerSize(); ++k)
    for (Matrix::InnerIterator it(chained, k); it; ++it)
      t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i + 40 < n; i += 7)
    t.emplace_back(i, i + 40, 0.0), t.emplace_back(i + 40, i, 0.0);
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  A.coeffRef(50, 10) = 2.5e3;  // its mirror is stored, as a zero
  A.coeffRef(10, 50) = 0.0;
  A.makeCompressed();
  for (auto method :
       {SparseLinearSolver::Unsymmetric::gmres_on_symmetric_part, SparseLinearSolver::Unsymmetric::klu}) {
    SparseLinearSolver ls;
    ls.set_unsymmetric_method(method);
    REQUIRE(ls.factorize(A, 1, false));
    INFO(ls.method());
    CHECK(relative_error(A, ls.solve(b), b) < 1e-9);
    // The same matrix under another source fingerprint (a contact set renewed with the same pairs in
    // touch): the pruned pattern is the same, so is the analysis.
    REQUIRE(ls.factorize(A, 2, false));
    CHECK(ls.analyses == 1);
    // A stored zero that takes a value: a new pattern, and it counts in the solution.
    Matrix B = A;
    B.coeffRef(0, 40) = -1e3, B.coeffRef(40, 0) = -1e3;
    REQUIRE(ls.factorize(B, 2, false));
    CHECK(ls.analyses == 2);
    CHECK(relative_error(B, ls.solve(b), b) < 1e-9);
  }
}

TEST_CASE("linear solver: a block tangent's unwritten blocks are left out, and stay in once kept") {
  // A chain of 6 nodes (elements {i, i + 1}) and two declared couplings that no element writes
  // unless asked (open contacts): {0, 3} and {2, 5}.
  using heddle::full::BlockMatrix;
  using heddle::full::BlockSparsity;
  using heddle::full::CouplingGraph;
  using heddle::full::TangentScatter;
  const int nodes = 6;
  CouplingGraph graph(nodes);
  for (int i = 0; i + 1 < nodes; ++i)
    graph.add_clique(std::vector<int>{i, i + 1});
  graph.add_clique(std::vector<int>{0, 3});
  graph.add_clique(std::vector<int>{2, 5});
  const BlockSparsity pattern(graph);
  BlockMatrix K(pattern);
  auto assemble = [&](bool contact_03, bool contact_25) {
    K.clear();
    TangentScatter scatter(K);
    for (int i = 0; i + 1 < nodes; ++i) {
      Eigen::MatrixXd Ke = Eigen::MatrixXd::Zero(18, 18);
      for (int a = 0; a < 9; ++a) {
        const double k = 1.0 + 0.1 * a + i;
        Ke(a, a) = Ke(9 + a, 9 + a) = 1.3 * k;
        Ke(a, 9 + a) = -k + 0.05 * k, Ke(9 + a, a) = -k - 0.05 * k;  // a skew part: friction-like
        Ke(a, (a + 1) % 9) = 0.1;
      }
      scatter.add(std::vector<int>{i, i + 1}, Ke);
    }
    const Eigen::MatrixXd Kc = 0.5 * Eigen::MatrixXd::Identity(18, 18) - 0.2 * Eigen::MatrixXd::Ones(18, 18);
    if (contact_03) scatter.add(std::vector<int>{0, 3}, Kc);
    if (contact_25) scatter.add(std::vector<int>{2, 5}, Kc);
  };
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(9 * nodes, -1.0, 2.0);
  SparseLinearSolver ls;
  auto check = [&] {
    REQUIRE(ls.factorize(K, false));
    CHECK(std::string(ls.method()) == "block LU");
    CHECK(relative_error(K.to_sparse(), ls.solve(b), b) < 1e-12);
  };
  assemble(false, false);
  check();
  CHECK(ls.analyses == 1);
  assemble(true, false);  // a contact closes: a new structure
  check();
  CHECK(ls.analyses == 2);
  assemble(false, false);  // it opens again within the solve: its blocks stay, as zeros
  check();
  CHECK(ls.analyses == 2);
  ls.forget_failures();  // a new Newton solve: what is written now, nothing kept from before
  check();
  CHECK(ls.analyses == 3);
  assemble(false, true);
  check();
  CHECK(ls.analyses == 4);
}
