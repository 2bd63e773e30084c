#pragma once
/// \file loads.hpp
/// External loads as solver Terms, functions of the load factor λ.
///
/// - NodalLoadTerm: dead forces on any DOF (on r: a force [N]; on a director: a director force [N m]),
///   moving linearly from `start` (λ = 0) to `end` (λ = 1).
/// - EndMomentTerm: a moment M about a fixed axis m applied through director forces. The load is
///   conservative: its potential is −λ M θ, θ the rotation of the node's directors about m, so
///   its director forces are λ M w_i (m × d_i) / |P d_i|² (P the projector orthogonal to m, w_i fixed
///   weights of the two directors, w_1 + w_2 = 1) and its tangent is symmetric. It rolls a beam up
///   through full turns, which a dead force couple cannot do.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "full/solver/term.hpp"

namespace heddle::full {

struct NodalLoad {
  int dof = 0;       ///< global DOF index (9 node + component)
  double end = 0;    ///< force at λ = 1 [N, or N m on a director]
  double start = 0;  ///< force at λ = 0 (a load held through a stage has start = end)
  double value(double lambda) const { return start + lambda * (end - start); }
};

class NodalLoadTerm final : public Term {
 public:
  explicit NodalLoadTerm(std::vector<NodalLoad> loads) : loads_(std::move(loads)) {}
  void declare_coupling(CouplingGraph&) const override {}
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r, TangentScatter* K) const override;

 private:
  std::vector<NodalLoad> loads_;
};

struct EndMoment {
  int node = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis m (normalised on construction)
  double magnitude = 0;                             ///< M at λ = 1 [N m]
};

class EndMomentTerm final : public Term {
 public:
  /// The director weights are fixed from the reference directors: w_i ∝ |P D_i|².
  EndMomentTerm(std::vector<EndMoment> moments, const Eigen::VectorXd& reference);
  void declare_coupling(CouplingGraph&) const override {}
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r, TangentScatter* K) const override;

 private:
  struct Weighted {
    EndMoment moment;
    double weight[2];
  };
  std::vector<Weighted> moments_;
};

}  // namespace heddle::full
