#pragma once
// Shared helper for the full/ tests: the independent reference of the sparse solvers, a dense LU
// with partial pivoting.

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace heddle::test {

/// ‖y − x‖ / ‖x‖ with x the dense LU's solution of A x = b.
inline double relative_error(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& b) {
  const Eigen::VectorXd exact = Eigen::MatrixXd(A).partialPivLu().solve(b);
  return (y - exact).norm() / exact.norm();
}

}  // namespace heddle::test
