// Right-preconditioned GMRES against properties of the method that hold in exact arithmetic, and
// against a dense LU (an independent solver).
#include <Eigen/Dense>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "full/solver/gmres.hpp"

using heddle::full::gmres_right;
using heddle::full::GmresSettings;
using heddle::full::LinearOperator;

namespace {
LinearOperator dense(const Eigen::MatrixXd& A) {
  return [A](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = A * v; };
}
const LinearOperator identity = [](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = v; };
}  // namespace

TEST_CASE("GMRES ends in as many iterations as the matrix has distinct eigenvalues", "[full][gmres]") {
  // A = S diag(2, 3, 5, 2, 3, 5, ...) S⁻¹ with S well conditioned: its minimal polynomial has
  // degree 3, so the Krylov space holds the solution after 3 steps.
  const int n = 30;
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) S(i, j) = 0.3 * std::sin(1.0 + i * 7 + j * 3) / n;
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i)
    d[i] = std::array{2.0, 3.0, 5.0}[i % 3];
  const Eigen::MatrixXd A = S * d.asDiagonal() * S.inverse();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  Eigen::VectorXd x;
  const auto r = gmres_right(dense(A), identity, b, x, {.tolerance = 1e-10, .max_iterations = 10});
  CHECK(r.converged);
  CHECK(r.iterations == 3);
  CHECK((b - A * x).norm() <= 1e-9 * b.norm());
}

TEST_CASE("GMRES with the exact inverse as preconditioner takes one iteration", "[full][gmres]") {
  const int n = 20;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      A(i, j) = (i == j ? 4.0 : 0.0) + std::cos(0.5 + 3 * i - j) * (i < j ? 0.4 : 0.1);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const LinearOperator exact = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = lu.solve(v); };
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x;
  const auto r = gmres_right(dense(A), exact, b, x);
  CHECK(r.iterations == 1);
  CHECK((x - lu.solve(b)).norm() <= 1e-12 * x.norm());
}

TEST_CASE("right-preconditioned GMRES meets its tolerance on the true residual of a stiff unsymmetric system",
          "[full][gmres]") {
  // Stiffness from 1 to 1e7 along a chain (steel next to yarn) plus a skew part of 10 %, and the
  // symmetric part's inverse as preconditioner, as the harness solves its friction tangents.
  const int n = 60;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    const double k = std::pow(10.0, 7.0 * ((i * 37) % n) / double(n)), w = 0.1 * k * ((i % 3) - 1);
    A(i, i) += k, A(i + 1, i + 1) += k;
    A(i, i + 1) += -k + w, A(i + 1, i) += -k - w;
  }
  A(0, 0) += 1;  // one end held
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
  const LinearOperator precondition = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    out = ldlt.solve(v);
  };
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  Eigen::VectorXd x;
  const auto r = gmres_right(dense(A), precondition, b, x, {.tolerance = 1e-10, .max_iterations = 60});
  REQUIRE(r.converged);
  CHECK(r.residual <= 1e-10);
  // The estimate GMRES stops on is the true residual (to round-off of the 1e7 stiffness range).
  CHECK((b - A * x).norm() / b.norm() <= 1e-8);
  const Eigen::VectorXd reference = A.partialPivLu().solve(b);
  CHECK((x - reference).norm() <= 1e-6 * reference.norm());
}

TEST_CASE("GMRES keeps a good initial guess and returns zero for a zero right-hand side", "[full][gmres]") {
  const Eigen::MatrixXd A = Eigen::Vector3d(1, 2, 3).asDiagonal();
  const Eigen::VectorXd b = Eigen::Vector3d(1, 1, 1);
  Eigen::VectorXd x = Eigen::Vector3d(1, 0.5, 1.0 / 3);
  auto r = gmres_right(dense(A), identity, b, x);
  CHECK(r.converged);
  CHECK(r.iterations == 0);
  Eigen::VectorXd z = Eigen::Vector3d(5, 5, 5);
  r = gmres_right(dense(A), identity, Eigen::VectorXd::Zero(3), z);
  CHECK(r.converged);
  CHECK(z.norm() == 0);
}
