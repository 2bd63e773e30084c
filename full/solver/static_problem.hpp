#pragma once
/// \file static_problem.hpp
/// The quasi-static problem R(x, λ) = Σ_terms r_t(x, λ) = 0 on the free DOFs, with prescribed DOFs
/// moving linearly with λ from `start` to `end`.
///
/// Example:
///   StaticProblem p(model.dof_count(), /*length_scale=*/1.0);
///   p.add_term(beams);  p.add_term(loads);
///   for (int c = 0; c < 9; ++c) p.prescribe(BeamModel::dof(root, c), X[...]);   // clamp

#include <Eigen/Core>
#include <vector>

#include "full/solver/term.hpp"

namespace heddle::full {

struct PrescribedDof {
  int dof = 0;
  double start = 0;  ///< value at λ = 0
  double end = 0;    ///< value at λ = 1
  double value(double lambda) const { return start + lambda * (end - start); }
};

class StaticProblem {
 public:
  /// `length_scale` [m] makes position increments comparable with director increments in the
  /// convergence test (typically the model's size).
  StaticProblem(int dof_count, double length_scale);

  void add_term(Term& term) { terms_.push_back(&term); }
  /// Holds `dof` at `value` (a support); a later call on the same DOF replaces it.
  void prescribe(int dof, double value) { prescribe(dof, value, value); }
  /// Moves `dof` from `start` (λ = 0) to `end` (λ = 1).
  void prescribe(int dof, double start, double end);
  /// Releases a prescribed DOF.
  void release(int dof);

  int dof_count() const { return dof_count_; }
  double length_scale() const { return length_scale_; }
  const std::vector<Term*>& terms() const { return terms_; }
  const std::vector<PrescribedDof>& prescribed() const { return prescribed_; }
  bool is_prescribed(int dof) const { return prescribed_index_[dof] >= 0; }
  bool symmetric() const;
  /// Sets the prescribed DOFs of x to their values at λ.
  void apply_prescribed(Eigen::VectorXd& x, double lambda) const;
  /// The full residual Σ r_t(x, λ), prescribed DOFs included (there it is minus the reaction).
  Eigen::VectorXd residual(const Eigen::VectorXd& x, double lambda) const;

 private:
  int dof_count_;
  double length_scale_;
  std::vector<Term*> terms_;
  std::vector<PrescribedDof> prescribed_;
  std::vector<int> prescribed_index_;
};

}  // namespace heddle::full
