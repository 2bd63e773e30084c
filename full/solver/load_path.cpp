#include "full/solver/load_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace heddle::full {

PathResult LoadPath::follow(Eigen::VectorXd& x, double from, double to, const StepCallback& on_step,
                            const Eigen::VectorXd* history, double history_step) {
  if (!(settings_.initial_step > 0) || !(settings_.min_step > 0) || settings_.max_step < settings_.min_step)
    throw std::invalid_argument("StepSettings: need 0 < min_step <= max_step and initial_step > 0");
  PathResult res;
  res.lambda = from;
  const double span = to - from;
  if (span == 0) {
    res.completed = true;
    return res;
  }
  const double direction = span > 0 ? 1.0 : -1.0;
  double step = std::clamp(settings_.initial_step, settings_.min_step, settings_.max_step);
  Eigen::VectorXd previous;  // the converged state before x, for the predictor
  double previous_step = 0;
  if (history && history->size() == x.size() && history_step > 0)
    previous = *history, previous_step = history_step;
  int failures_in_a_row = 0;

  while (direction * (to - res.lambda) > 1e-14 * std::abs(span)) {
    step = std::min(step, direction * (to - res.lambda));
    const double target = res.lambda + direction * step;
    Eigen::VectorXd trial = x;
    if (settings_.extrapolate && previous.size() == x.size() && previous_step > 0)
      trial += (step / previous_step) * (x - previous);
    NewtonResult nr = newton_.solve(trial, target, &x);
    res.iterations += nr.iterations;
    if (nr.status != NewtonStatus::converged && settings_.extrapolate && previous.size() == x.size()) {
      // Retry once from the last converged state before cutting back: the predictor may be to blame.
      trial = x;
      nr = newton_.solve(trial, target);
      res.iterations += nr.iterations;
    }
    if (nr.status != NewtonStatus::converged) {
      ++res.cutbacks;
      res.failure = nr;
      if (step <= settings_.min_step * (1 + 1e-12)) return res;
      if (settings_.max_failures_after_progress > 0 && res.steps > 0 &&
          ++failures_in_a_row >= settings_.max_failures_after_progress)
        return res;
      step = std::max(0.5 * step, settings_.min_step);
      continue;
    }
    failures_in_a_row = 0;
    previous = x;
    previous_step = step;
    x = trial;
    newton_.commit_step(x);
    res.lambda = (direction * (to - target) <= 1e-14 * std::abs(span)) ? to : target;
    ++res.steps;
    if (nr.relaxed) ++res.relaxed;
    if (on_step) on_step(res.lambda, nr, x);
    if (nr.iterations <= settings_.easy_iterations)
      step = std::min(step * settings_.growth, settings_.max_step);
  }
  res.completed = true;
  return res;
}

}  // namespace heddle::full
