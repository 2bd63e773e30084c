// ReducedBasis (reduced/reduced_basis.hpp): orthonormality is enforced; project/lift are adjoint.

#include "reduced/reduced_basis.hpp"

#include <Eigen/QR>
#include <catch2/catch.hpp>

TEST_CASE("basis projects and lifts, and rejects non-orthonormal columns", "[reduced][basis]") {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(30, 4);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ() * Eigen::MatrixXd::Identity(30, 4);
  const heddle::reduced::ReducedBasis basis(Q);
  const Eigen::VectorXd q = Eigen::VectorXd::Random(4);
  CHECK((basis.project(basis.lift(q)) - q).norm() <= 1e-12);
  CHECK_THROWS_AS(heddle::reduced::ReducedBasis(A), std::invalid_argument);
}
