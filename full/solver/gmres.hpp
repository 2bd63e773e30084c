#pragma once
/// \file gmres.hpp
/// Right-preconditioned GMRES (Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., §9.3.2,
/// Algorithm 9.5): solves A x = b with x = M⁻¹ y, so that the quantity it minimises and stops on is
/// the true residual ‖b − A x‖, not the preconditioned one.
///
/// Why not Eigen's GMRES: it is left-preconditioned, so its tolerance is on ‖M⁻¹(b − A x)‖. With M
/// the LDLᵀ of the tangent's symmetric part, M⁻¹ shrinks the stiff steel modes, and the true
/// residual was left up to 5e-3 ‖b‖ there; refinement steps (GMRES again on the residual, each
/// from an empty Krylov space) took two thirds of all Krylov iterations on interlock-28's column 1
/// (a scratch counter; docs/harness-model.md, Sixth session).
///
/// Example:
///   GmresResult r = gmres_right(apply_A, apply_M_inverse, b, x, {.tolerance = 1e-10});
///   if (!r.converged) fall_back_to_lu();

#include <Eigen/Core>
#include <functional>

namespace heddle::full {

struct GmresSettings {
  double tolerance = 1e-10;  ///< on ‖b − A x‖ / ‖b‖
  int max_iterations = 40;   ///< Krylov dimension (no restart)
};

struct GmresResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  ///< ‖b − A x‖ / ‖b‖ as GMRES estimates it (exact in exact arithmetic)
};

using LinearOperator = std::function<void(const Eigen::VectorXd& in, Eigen::VectorXd& out)>;

/// Improves x (the initial guess; zero for none) towards A x = b. `apply_A` computes A v,
/// `apply_Minv` M⁻¹ v. Stops when the estimated relative residual is at most the tolerance, or after
/// max_iterations (converged = false). b = 0 gives x = 0.
GmresResult gmres_right(const LinearOperator& apply_A, const LinearOperator& apply_Minv,
                        const Eigen::VectorXd& b, Eigen::VectorXd& x, const GmresSettings& settings = {});

}  // namespace heddle::full
