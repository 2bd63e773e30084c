#pragma once
/// \file beam_term.hpp
/// Internal elastic forces of every beam element of a BeamModel, as a solver Term.

#include <vector>

#include "full/model/beam_model.hpp"
#include "full/solver/term.hpp"

namespace heddle::full {

/// With `mixed_newton` (the default) the tangent's geometric part uses the mixed-integration-point
/// stresses carried across Newton iterations (beam_element.hpp, docs/theory.md §5): far fewer
/// iterations for slender beams (EA ≫ EI/L²), same converged answer. Those stresses are the only
/// state of the term; they are reset at every newton_begin.
class BeamTerm final : public Term {
 public:
  explicit BeamTerm(const BeamModel& model, bool mixed_newton = true) : model_(model), mixed_(mixed_newton) {}
  void declare_coupling(CouplingGraph& graph) const override;
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r, TangentScatter* K) const override;
  void newton_begin(const Eigen::VectorXd& x) override;
  void newton_correction(const Eigen::VectorXd& x, const Eigen::VectorXd& dx, double step) override;
  /// Total elastic energy [J].
  double energy(const Eigen::VectorXd& x) const;

 private:
  const BeamModel& model_;
  bool mixed_;
  std::vector<GaussStresses> iteration_stress_;  // per element; empty until newton_begin
};

}  // namespace heddle::full
