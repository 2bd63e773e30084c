#pragma once
/// \file harness_terms.hpp
/// The two terms a harness needs besides beams, contact and dead loads.
///
/// JunctionTerm: rigid junctions between parts of a heddle (seed §3: "special junction elements").
/// Node B follows node A in position and section orientation, by a penalty on
///     E = ½ k_r |r_B − r_A|² + ½ k_d Σ_j |d_jB − w_j(d_A)|²,
///     w_j = q_j1 d_1A + q_j2 d_2A + q_j3 (d_1A × d_2A),   q_j = [D_1A D_2A D_1A × D_2A]⁻¹ D_jB,
/// i.e. B's directors are its reference directors carried by the frame of A's current directors (a
/// rotation when A's directors stay orthonormal). Both penalties are zero in the reference
/// configuration and invariant under rigid motions; the tangent is exact (symmetric).
///
/// AnchorSpringTerm: the spring return force at a heddle bottom: a constant force F (ramped with λ
/// from `start` to `end`) pulling the node towards a fixed anchor, potential F |r − a|; its lateral
/// stiffness F/|r − a| is that of a long spring.
///
/// StabilizationTerm: an inertia-like drag for a solve that has no nearby static equilibrium to
/// converge to (a yarn snapping past a part). Every free position DOF x_i gains the force
///     c (x_i − a_i(λ)),   a(λ) = x_c + v (λ − λ_c),
/// against its departure from the motion the stage had so far: x_c is the last committed state
/// (the step's start, then each converged sub-step), at load factor λ_c, and v the motion per unit
/// λ of the stage's last step (zero at a stage's first step). Where the harness moves steadily the
/// force vanishes; where something snaps it resists the jump, as inertia would. Zero unless c > 0; a
/// step converged with it is in equilibrium with those forces too, which the harness reports
/// (StepRecord::stabilization_force).
///
/// Example:
///   JunctionTerm ties(model, {{.node_a = 10, .node_b = 11}});
///   AnchorSpringTerm spring({{.node = bottom, .anchor = a, .start = 0, .end = 1.0}});

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "full/model/beam_model.hpp"
#include "full/solver/newton.hpp"
#include "full/solver/term.hpp"

namespace heddle::full {

struct Junction {
  int node_a = 0, node_b = 0;
  double position_penalty = 0;  ///< k_r [N/m]; 0: chosen from the two beams (junction_penalties)
  double director_penalty = 0;  ///< k_d [N m]; 0: likewise
};

class JunctionTerm final : public Term {
 public:
  /// Penalties left at 0 are set to 10 E A / ℓ and 10 E A ℓ of the stiffer element at the two nodes
  /// (ℓ its length): stiff against the parts, without ruining the conditioning.
  JunctionTerm(const BeamModel& model, std::vector<Junction> junctions);
  void declare_coupling(CouplingGraph& graph) const override;
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                TangentScatter* K) const override;
  const std::vector<Junction>& junctions() const { return junctions_; }

 private:
  std::vector<Junction> junctions_;
  std::vector<Eigen::Matrix<double, 3, 2>> q_;  // per junction: columns q_1, q_2
};

struct AnchorSpring {
  int node = 0;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  double start = 0;  ///< force at λ = 0 [N]
  double end = 0;    ///< force at λ = 1 [N]
  double value(double lambda) const { return start + lambda * (end - start); }
};

class AnchorSpringTerm final : public Term {
 public:
  explicit AnchorSpringTerm(std::vector<AnchorSpring> springs) : springs_(std::move(springs)) {}
  void declare_coupling(CouplingGraph&) const override {}
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                TangentScatter* K) const override;

 private:
  std::vector<AnchorSpring> springs_;
};

class StabilizationTerm final : public Term {
 public:
  /// `position_dofs`: the DOFs it acts on (node positions that are not prescribed).
  explicit StabilizationTerm(std::vector<int> position_dofs) : dofs_(std::move(position_dofs)) {}
  /// Only diagonal blocks, which every node has from its beam elements.
  void declare_coupling(CouplingGraph&) const override {}
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                TangentScatter* K) const override;
  /// A step starts at x, load factor λ, with the stage's motion per unit λ v (empty: none).
  void begin_step(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd v) {
    committed_ = x, lambda_committed_ = lambda, velocity_ = std::move(v), largest_committed_ = 0;
    largest_committed_norm_ = 0;
  }
  /// A sub-step converged at x: its drag counts in largest_committed_force(), and the anchor moves there.
  void commit_step(const Eigen::VectorXd& x) override {
    largest_committed_ = std::max(largest_committed_, largest_force(x, lambda_seen_));
    largest_committed_norm_ = std::max(largest_committed_norm_, force_norm(x, lambda_seen_));
    committed_ = x, lambda_committed_ = lambda_seen_;
  }
  /// c [N/m]; 0 turns the term off.
  void set_coefficient(double c) { c_ = c; }
  /// The largest drag force on one DOF at x, load factor λ [N].
  double largest_force(const Eigen::VectorXd& x, double lambda) const;
  /// The drag forces' 2-norm over all DOFs at x, load factor λ [N]: what the drag adds to the
  /// residual, to set against NewtonSettings' residual test.
  double force_norm(const Eigen::VectorXd& x, double lambda) const;
  /// The largest drag force on one DOF at the converged sub-steps since begin_step [N].
  double largest_committed_force() const { return largest_committed_; }
  /// The largest force_norm() at the converged sub-steps since begin_step [N].
  double largest_committed_norm() const { return largest_committed_norm_; }

 private:
  double anchor(int i, double lambda) const {
    return committed_[i] + (velocity_.size() > 0 ? velocity_[i] * (lambda - lambda_committed_) : 0.0);
  }
  std::vector<int> dofs_;
  double c_ = 0;
  Eigen::VectorXd committed_, velocity_;
  double lambda_committed_ = 0, largest_committed_ = 0, largest_committed_norm_ = 0;
  mutable double lambda_seen_ = 0;  // of the last assembly: the committed state's, at commit_step
};

/// After a stabilized solve converged at load factor λ with drag, the drag is released at that λ:
/// the anchor moves to the converged state and the solve is repeated, with c halved after each
/// converged release (doubled back after a failed one, whose state is dropped), until the drag's
/// 2-norm over the DOFs is within the residual criterion or `max_releases` solves were made. This is
/// pseudo-time continuation (Kelley & Keyes, SIAM J. Numer. Anal. 35(2), 1998) on the viscous drag: where the
/// stabilized solve stopped partway through a snap (a yarn slipping past a ring), the releases let it
/// finish at the same prescribed motion, so the step ends at an equilibrium instead of leaving its
/// drag to the next step. Call it after the stabilized solve's commit_step, with c its coefficient.
/// Returns the largest drag on one DOF left [N] (the last release's; the stabilized solve's when
/// none was needed);
/// adds the releases' Newton iterations to `iterations`. Leaves the term's coefficient at 0.
double release_drag(NewtonSolver& newton, StabilizationTerm& stabilization, double c, double lambda,
                    int max_releases, Eigen::VectorXd& x, int& iterations);

}  // namespace heddle::full
