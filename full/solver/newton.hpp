#pragma once
/// \file newton.hpp
/// Newton-Raphson on the free DOFs of a StaticProblem at fixed load factor λ.
///
/// Each iteration assembles R and K = ∂R/∂x over all DOFs into the block pattern, replaces the rows
/// and columns of prescribed DOFs by a scaled identity (their values are already set), factorizes
/// with SuiteSparse and updates x. Convergence needs both
///
///     ‖R_free‖₂ <= residual_tolerance · F_ref + residual_floor + F_roundoff
///     ‖Δx‖∞ <= increment_tolerance     (positions divided by the problem's length scale)
///
/// F_ref is the larger of the reactions and the first residual, or NewtonSettings::force_scale.
/// F_roundoff = 10 ε ‖(K_ii |x_i|)_i‖₂ over free DOFs is the residual that representing x in
/// double precision alone produces, large when EA ≫ the loads and the mesh is fine; once ‖R‖ is
/// at F_roundoff the correction is noise and the increment test is waived.
///
/// Non-convergence is a returned status (never an exception, never NaN in x): the caller cuts back.
///
/// Example:
///   NewtonSolver newton(problem);
///   NewtonResult res = newton.solve(x, 0.5);
///   if (res.status != NewtonStatus::converged) { /* restore x, cut the step */ }

#include <Eigen/SparseCore>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "full/solver/block_sparsity.hpp"
#include "full/solver/linear_solver.hpp"
#include "full/solver/static_problem.hpp"

namespace heddle::full {

struct NewtonSettings {
  int max_iterations = 30;
  double residual_tolerance = 1e-9;  ///< relative to the force scale F_ref
  double residual_floor = 1e-12;     ///< absolute [N]
  /// F_ref fixed to this force [N] when > 0, instead of the larger of the reactions and the first
  /// residual: where a solve starts by moving a prescribed DOF of a stiff part (a heddle top on its
  /// steel rod), its first residual is an artefact of hundreds of newtons that says nothing about the
  /// forces at equilibrium (docs/harness-model.md, eleventh session).
  double force_scale = 0;
  double increment_tolerance = 1e-9;  ///< on ‖Δx‖∞, positions scaled by the length scale
  double divergence_factor = 1e10;    ///< residual growth over the first one that counts as divergence
  /// A solve that reaches max_iterations is accepted at its smallest-residual iterate when that
  /// residual is within this factor of the residual criterion above (0: never; the increment test is
  /// waived). Meant for the limit cycles a piecewise-smooth residual (contact onset, stick/slip)
  /// leaves just above a tight tolerance; NewtonResult::relaxed says it happened.
  double relaxed_acceptance = 0;
  /// Shift added to the director diagonal of the tangent in the linear solve only, relative to the
  /// mean director diagonal (0: none). The residual is not changed, so a converged state is exact;
  /// what changes is that nearly free director modes (a circular yarn rolling on a curved contact
  /// line, measured smallest singular value 1e-13 of the largest) no longer turn round-off into
  /// large corrections. A Levenberg-Marquardt damping restricted to the directors.
  double director_shift = 0;
  /// Largest node displacement of one correction [m] (0: no limit); longer corrections are scaled
  /// down. The converged state does not depend on it; it keeps a soft structure that loses a
  /// contact for one iterate from jumping through its support.
  double max_correction = 0;
  /// Unsymmetric tangents (friction): GMRES on the symmetric part's LDLᵀ, switching to KLU LU for
  /// the rest of a solve once GMRES is slow (linear_solver.hpp); or one method throughout.
  SparseLinearSolver::Unsymmetric unsymmetric_solver = SparseLinearSolver::Unsymmetric::automatic;
  /// From this iteration of a solve on (-1: never), every correction is scaled by `damping` (a
  /// relaxed Newton). Where the contact set of two nearly parallel soft yarns opens and closes
  /// from one iterate to the next, full corrections circle; damped ones descend, slowly but surely
  /// (docs/harness-model.md, twelfth session).
  int damping_after = -1;
  double damping = 1;
  /// A solve whose smallest residual over its last `stagnation_window` iterations is not below
  /// `stagnation_factor` times the smallest before them stops there (0: never), as at the
  /// iteration limit, relaxed acceptance included: a contact set circling at a fixed residual does
  /// not come down by going on, and its remaining iterations are better spent on a cut-back
  /// (docs/harness-model.md, eighteenth session).
  int stagnation_window = 0;
  double stagnation_factor = 0.5;
  /// An iterate that is likely to pass the convergence test is assembled without its tangent first
  /// (the converged iterate's tangent is never used: a sixth of all tangents on interlock-28), and
  /// with it only if the test fails. Likely: a solve's start within the increment tolerance of the
  /// converged state (a column at rest), an iterate tested again with renewed terms, and an iterate
  /// whose residual the last two predict within the criterion (r_k² / r_(k−1), while falling). The
  /// criterion's round-off part then comes from the last tangent assembled.
  bool skip_likely_tangent = true;
  int line_search_steps = 6;  ///< halvings tried when a correction gives a non-finite residual
  /// Growth of ‖R‖ over one iteration that also triggers halving. Infinite by default: with the MIP
  /// beam tangent the residual legitimately spikes by 1e5 before quadratic convergence, and halving
  /// those steps was measured to cost 10x more iterations (docs/theory.md §5).
  double line_search_growth = std::numeric_limits<double>::infinity();
  /// Called at every finite iterate with its number (0 at a solve's start), x and the residual with
  /// the prescribed entries zeroed (diagnostics: `heddle simulate --trace-newton`; empty: nothing).
  std::function<void(int iteration, const Eigen::VectorXd& x, const Eigen::VectorXd& r)> trace = {};
};

enum class NewtonStatus { converged, max_iterations, stagnated, diverged, singular };
const char* to_string(NewtonStatus s);

struct NewtonResult {
  NewtonStatus status = NewtonStatus::max_iterations;
  int iterations = 0;
  std::vector<double> residual_history;  ///< ‖R_free‖ before each iteration, then the final one
  double reference_force = 0;            ///< F_ref used in the test [N]
  /// Converged by relaxed_acceptance: x is the smallest-residual iterate, whose residual is the
  /// last entry of residual_history.
  bool relaxed = false;
};

struct SolverTimings {
  double assembly_seconds = 0;
  double pattern_seconds = 0;
  int assemblies = 0;
};

class NewtonSolver {
 public:
  explicit NewtonSolver(const StaticProblem& problem, NewtonSettings settings = {});

  /// Solves R(x, λ) = 0 starting from x (prescribed DOFs are set to their λ values first). On any
  /// status but converged, x holds the last finite iterate; the caller decides what to keep.
  /// `converged`: the last converged state when x is a predictor away from it; the terms begin the
  /// solve there (friction's slip and the beams' mixed stresses are measured from it), not at x.
  /// The distance from it to x (prescribed DOFs set) counts as the last increment, so a solve that
  /// starts there with its residual within the criterion is converged after 0 iterations.
  NewtonResult solve(Eigen::VectorXd& x, double lambda, const Eigen::VectorXd* converged = nullptr);

  /// Tells every term that a load step converged at x (friction history, penalties).
  void commit_step(const Eigen::VectorXd& x) {
    for (Term* t : problem_.terms())
      t->commit_step(x);
  }

  /// Reactions at the prescribed DOFs, in the order of problem.prescribed(): the force the support
  /// applies to the structure, equal to the residual R = f_int − λ f_ext there.
  Eigen::VectorXd reactions(const Eigen::VectorXd& x, double lambda) const;

  const NewtonSettings& settings() const { return settings_; }
  NewtonSettings& settings() { return settings_; }
  const SolverTimings& timings() const { return timings_; }
  const SparseLinearSolver& linear_solver() const { return linear_; }
  int dof_count() const { return problem_.dof_count(); }

 private:
  void ensure_pattern();
  void index_entries();  ///< free_diagonal_ and fixed_entries_ for K_'s pattern
  /// Assembles R (all DOFs) and K with prescribed rows/columns replaced by identity.
  void assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r, bool with_tangent);
  double free_norm(const Eigen::VectorXd& r) const;
  /// NewtonSettings::stagnation_window: no progress by stagnation_factor over the last window of
  /// history[from, end).
  bool stagnated(const std::vector<double>& history, std::size_t from) const;
  /// ‖dx‖∞ with positions divided by the problem's length scale (the increment test's measure).
  double scaled_increment(const Eigen::VectorXd& dx) const;
  /// At the iteration limit: x = x_best and converged (relaxed) if its residual, evaluated again,
  /// is within relaxed_acceptance · criterion; otherwise nothing changes.
  void accept_relaxed(Eigen::VectorXd& x, const Eigen::VectorXd& x_best, double lambda, double criterion,
                      NewtonResult& res);

  const StaticProblem& problem_;
  NewtonSettings settings_;
  std::vector<std::uint64_t> revisions_;
  std::unique_ptr<BlockSparsity> pattern_;
  BlockMatrix K_;
  // Per pattern (and set of prescribed DOFs): where each free column's diagonal entry is in K_'s
  // values, and which entries have a prescribed row or column (the diagonal ones flagged), so that
  // a tangent's prescribed rows and columns are set without a pass over all its entries.
  std::vector<std::pair<int, std::size_t>> free_diagonal_;   // (column, value index)
  std::vector<std::pair<std::size_t, bool>> fixed_entries_;  // (value index, on the diagonal)
  std::size_t indexed_prescribed_ = 0;                       // problem_.prescribed().size() when indexed
  SparseLinearSolver linear_;
  SolverTimings timings_;
  double roundoff_force_ = 0;  // residual level that round-off alone produces [N]
  static constexpr double kRoundoffFactor = 10;
  static constexpr int kMaxRefreshes = 3;  // per solve
};

}  // namespace heddle::full
