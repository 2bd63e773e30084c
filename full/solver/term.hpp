#pragma once
/// \file term.hpp
/// One term of the nonlinear residual R(x, λ) = Σ_terms r_t(x, λ) = f_int(x) + f_contact(x) − λ f_ext.
///
/// A term sees the full DOF vector x (positions and directors, 9 per node) and the load factor λ, adds
/// its residual contribution, and, when asked, its tangent ∂r_t/∂x through a TangentScatter. The
/// Newton solver sums a list of terms; prescribed DOFs are the solver's business, not the terms'.
///
/// Example (a term that pulls node 3 with λ F in x):
///   struct Pull : Term {
///     void declare_coupling(CouplingGraph&) const override {}
///     void assemble(const Eigen::VectorXd&, double lambda, Eigen::VectorXd& r, TangentScatter*) const
///     override {
///       r[9 * 3 + 0] -= lambda * F;
///     }
///   };

#include <Eigen/Core>
#include <cstdint>

#include "full/solver/block_sparsity.hpp"

namespace heddle::full {

class Term {
 public:
  virtual ~Term() = default;
  /// Declares which nodes this term couples, so that the sparse pattern covers its tangent.
  virtual void declare_coupling(CouplingGraph& graph) const = 0;
  /// Adds r_t(x, λ) to r and, when K is not null, ∂r_t/∂x to K.
  virtual void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                        TangentScatter* K) const = 0;
  /// False when the tangent is unsymmetric (then the solver uses LU instead of Cholesky).
  virtual bool symmetric() const { return true; }
  /// Changes whenever declare_coupling would declare something else (contact elements regenerated).
  virtual std::uint64_t coupling_revision() const { return 0; }

  /// Hooks of the Newton solver and load stepping, for terms that carry state; all default to nothing.
  /// - newton_begin: once per solve, at the last converged state (before prescribed DOFs move);
  /// - newton_iteration: at the top of every iteration, before assembly (contact regenerates its
  ///   elements from x here, so the coupling revision may change);
  /// - newton_correction: after every correction dx computed at x (before x += step dx);
  /// - commit_step: once a load step has converged at x (friction history, penalties).
  virtual void newton_begin(const Eigen::VectorXd& /*x*/) {}
  virtual void newton_iteration(const Eigen::VectorXd& /*x*/) {}
  virtual void newton_correction(const Eigen::VectorXd& /*x*/, const Eigen::VectorXd& /*dx*/,
                                 double /*step*/) {}
  virtual void commit_step(const Eigen::VectorXd& /*x*/) {}
  /// At a converged iterate x, before the solve returns: a term whose state no longer describes x
  /// (contact elements kept while the configuration moved on) renews it and returns true; the
  /// solver then tests x again, and iterates on if x is no longer an equilibrium.
  virtual bool refresh_at_convergence(const Eigen::VectorXd& /*x*/) { return false; }
  /// The largest fraction of the correction dx at x that this term accepts (1: all of it). Contact
  /// limits how far two parts in contact may move relative to each other in one iterate.
  virtual double step_limit(const Eigen::VectorXd& /*x*/, const Eigen::VectorXd& /*dx*/) const { return 1; }
};

}  // namespace heddle::full
