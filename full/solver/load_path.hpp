#pragma once
/// \file load_path.hpp
/// Load stepping with automatic cut-back and regrowth: follows λ from `from` to `to` by Newton solves.
///
/// A step that fails (any Newton status but converged) is undone and retried at half the size; a
/// step that converges in at most `easy_iterations` lets the next one grow by `growth`. The predictor
/// extrapolates the last two converged states. The path stops, with the reached λ and the failing
/// Newton report, when the step would fall below `min_step`, or after `max_failures_after_progress`
/// failures in a row once it has converged a step: the caller reports, retries or checkpoints.
///
/// Example:
///   LoadPath path(newton, {.initial_step = 0.05});
///   PathResult res = path.follow(x, 0.0, 1.0);
///   if (!res.completed) report(res.failure);

#include <Eigen/Core>
#include <functional>

#include "full/solver/newton.hpp"

namespace heddle::full {

struct StepSettings {
  double initial_step = 0.1;  ///< first Δλ
  double min_step = 1e-6;     ///< smallest Δλ before giving up
  double max_step = 1.0;      ///< largest Δλ
  double growth = 1.5;        ///< Δλ factor after an easy step
  int easy_iterations = 6;    ///< Newton iterations that count as easy
  /// Once the path has converged a step, give up after this many failed solves in a row (0: only
  /// at min_step). A solve that fails from a converged intermediate state at one size and at half
  /// of it seldom converges at a smaller one: the trouble is the state, not the step.
  int max_failures_after_progress = 0;
  bool extrapolate = false;  ///< secant predictor from the last two converged states (off: it stretches
                             ///< slender beams along chords; measured worse for the cantilever)
};

struct PathResult {
  bool completed = false;
  double lambda = 0;   ///< the last converged load factor
  int steps = 0;       ///< converged steps
  int iterations = 0;  ///< Newton iterations, failed attempts included
  int cutbacks = 0;
  int relaxed = 0;       ///< converged steps accepted by NewtonSettings::relaxed_acceptance
  NewtonResult failure;  ///< the last failed attempt, when not completed
};

class LoadPath {
 public:
  /// Called after every converged step with λ and that step's Newton report.
  using StepCallback = std::function<void(double lambda, const NewtonResult&, const Eigen::VectorXd& x)>;

  LoadPath(NewtonSolver& newton, StepSettings settings = {}) : newton_(newton), settings_(settings) {}
  /// `previous`, `previous_step`: the converged state one step of `previous_step` before x (the
  /// last step of an earlier call), for the predictor of the first step when `extrapolate` is on.
  PathResult follow(Eigen::VectorXd& x, double from, double to, const StepCallback& on_step = {},
                    const Eigen::VectorXd* previous = nullptr, double previous_step = 0);

 private:
  NewtonSolver& newton_;
  StepSettings settings_;
};

}  // namespace heddle::full
