#pragma once
/// \file pod.hpp
/// Proper orthogonal decomposition of a snapshot matrix S (n x m, one snapshot per column): the
/// leading left singular vectors, enough of them to keep a fraction `energy` of Σ σ_i².
///
/// Example:
///   PodResult pod = proper_orthogonal_decomposition(S, 0.9999);
///   reduced::ReducedBasis basis(pod.basis);

#include <Eigen/Core>

namespace heddle::training {

struct PodResult {
  Eigen::MatrixXd basis;           ///< n x k, orthonormal columns
  Eigen::VectorXd singular_values; ///< all of them, decreasing
  double kept_energy = 0;          ///< Σ_{i<k} σ_i² / Σ σ_i²
};

/// Throws std::invalid_argument unless 0 < energy <= 1 and S is not empty.
PodResult proper_orthogonal_decomposition(const Eigen::MatrixXd& snapshots, double energy);

}  // namespace heddle::training
