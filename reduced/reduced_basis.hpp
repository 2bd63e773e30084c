#pragma once
/// \file reduced_basis.hpp
/// An immutable reduced basis: u ≈ u_lift + Φ q with Φ (n x k) of orthonormal columns.
///
/// The screener reaches the full model only through R(u_lift + Φ q) and J Φ; this class holds Φ and
/// does the two maps. It is built once (training/) and never modified.
///
/// Example:
///   ReducedBasis basis(Phi);                 // throws unless ΦᵀΦ = I to 1e-10
///   Eigen::VectorXd q = basis.project(u);    // Φᵀ u
///   Eigen::VectorXd v = basis.lift(q);       // Φ q

#include <Eigen/Core>

namespace heddle::reduced {

class ReducedBasis {
 public:
  /// Throws std::invalid_argument unless the columns of phi are orthonormal (‖ΦᵀΦ − I‖∞ <= 1e-10).
  explicit ReducedBasis(Eigen::MatrixXd phi);

  Eigen::Index full_size() const { return phi_.rows(); }
  Eigen::Index size() const { return phi_.cols(); }
  const Eigen::MatrixXd& matrix() const { return phi_; }

  Eigen::VectorXd project(const Eigen::VectorXd& u) const { return phi_.transpose() * u; }
  Eigen::VectorXd lift(const Eigen::VectorXd& q) const { return phi_ * q; }

 private:
  Eigen::MatrixXd phi_;
};

}  // namespace heddle::reduced
