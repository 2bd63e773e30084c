#include "full/solver/newton.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "src/core/stopwatch.hpp"

namespace heddle::full {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

const char* to_string(NewtonStatus s) {
  switch (s) {
    case NewtonStatus::converged:
      return "converged";
    case NewtonStatus::max_iterations:
      return "not converged (iteration limit)";
    case NewtonStatus::stagnated:
      return "not converged (no progress)";
    case NewtonStatus::diverged:
      return "diverged";
    case NewtonStatus::singular:
      return "singular tangent";
  }
  return "?";
}

NewtonSolver::NewtonSolver(const StaticProblem& problem, NewtonSettings settings)
    : problem_(problem), settings_(settings) {
  linear_.set_unsymmetric_method(settings_.unsymmetric_solver);
}

void NewtonSolver::ensure_pattern() {
  std::vector<std::uint64_t> revisions;
  for (const Term* t : problem_.terms())
    revisions.push_back(t->coupling_revision());
  if (pattern_ && revisions == revisions_) return;
  const auto t0 = Clock::now();
  CouplingGraph graph(problem_.dof_count() / kBlock);
  for (const Term* t : problem_.terms())
    t->declare_coupling(graph);
  auto pattern = std::make_unique<BlockSparsity>(graph);
  K_.reset(*pattern);
  pattern_ = std::move(pattern);
  revisions_ = std::move(revisions);
  index_entries();
  timings_.pattern_seconds += seconds_since(t0);
}

void NewtonSolver::index_entries() {
  free_diagonal_.clear(), fixed_entries_.clear();
  const auto start = pattern_->column_start();
  const auto rows = pattern_->rows();
  const int n = pattern_->node_count();
  std::vector<unsigned char> node_fixed(n, 0);  // some DOF of the node is prescribed
  for (const PrescribedDof& p : problem_.prescribed())
    node_fixed[p.dof / kBlock] = 1;
  for (int j = 0; j < n; ++j)
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const int i = rows[k];
      if (i != j && !node_fixed[i] && !node_fixed[j]) continue;
      for (int b = 0; b < kBlock; ++b) {
        const int col = kBlock * j + b;
        const bool column_fixed = problem_.is_prescribed(col);
        for (int a = 0; a < kBlock; ++a) {
          const int row = kBlock * i + a;
          const std::size_t v = static_cast<std::size_t>(kBlockArea) * k + kBlock * b + a;
          if (row == col && !column_fixed) free_diagonal_.emplace_back(col, v);
          if (column_fixed || problem_.is_prescribed(row)) fixed_entries_.emplace_back(v, row == col);
        }
      }
    }
  indexed_prescribed_ = problem_.prescribed().size();
}

void NewtonSolver::assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r, bool with_tangent) {
  const auto t0 = Clock::now();
  r.setZero(problem_.dof_count());
  if (!with_tangent) {
    for (const Term* t : problem_.terms())
      t->assemble(x, lambda, r, nullptr);
    timings_.assembly_seconds += seconds_since(t0);
    return;
  }
  ensure_pattern();
  if (indexed_prescribed_ != problem_.prescribed().size()) index_entries();
  K_.clear();
  double* values = K_.values();
  TangentScatter scatter(K_);
  for (const Term* t : problem_.terms())
    t->assemble(x, lambda, r, &scatter);

  // Prescribed DOFs: identity rows and columns, scaled like the rest of the diagonal.
  double diag_sum = 0, roundoff2 = 0;
  for (const auto& [j, k] : free_diagonal_) {
    diag_sum += std::abs(values[k]);
    // The residual that a perturbation of x_i by ε |x_i| produces: positions scale with the model
    // size, directors are O(1).
    const double magnitude = (j % kBlock < 3) ? problem_.length_scale() : 1.0;
    roundoff2 += std::pow(values[k] * magnitude, 2);
  }
  const auto diag_count = static_cast<int>(free_diagonal_.size());
  roundoff_force_ = kRoundoffFactor * std::numeric_limits<double>::epsilon() * std::sqrt(roundoff2);
  const double scale = diag_count > 0 && diag_sum > 0 ? diag_sum / diag_count : 1.0;
  if (settings_.director_shift > 0) {
    double director_sum = 0;
    int director_count = 0;
    for (const auto& [j, k] : free_diagonal_)
      if (j % kBlock >= 3) director_sum += std::abs(values[k]), ++director_count;
    const double shift =
        settings_.director_shift * (director_count > 0 ? director_sum / director_count : 0.0);
    for (const auto& [j, k] : free_diagonal_)
      if (j % kBlock >= 3) values[k] += shift, K_.mark_written(static_cast<int>(k / kBlockArea));
  }
  for (const auto& [k, diagonal] : fixed_entries_)
    if (diagonal) {
      values[k] = scale;
      K_.mark_written(static_cast<int>(k / kBlockArea));
    } else {
      values[k] = 0.0;
    }
  ++timings_.assemblies;
  timings_.assembly_seconds += seconds_since(t0);
}

double NewtonSolver::scaled_increment(const Eigen::VectorXd& dx) const {
  const double L = problem_.length_scale();
  double inc = 0;
  for (int i = 0; i < dx.size(); i += kBlock) {
    for (int c = 0; c < 3; ++c)
      inc = std::max(inc, std::abs(dx[i + c]) / L);
    for (int c = 3; c < kBlock; ++c)
      inc = std::max(inc, std::abs(dx[i + c]));
  }
  return inc;
}

bool NewtonSolver::stagnated(const std::vector<double>& history, std::size_t from) const {
  const int w = settings_.stagnation_window;
  if (w <= 0 || history.size() <= from + w) return false;
  const double recent = *std::min_element(history.end() - w, history.end());
  const double before =
      *std::min_element(history.begin() + static_cast<std::ptrdiff_t>(from), history.end() - w);
  return !(recent < settings_.stagnation_factor * before);
}

double NewtonSolver::free_norm(const Eigen::VectorXd& r) const {
  double s = 0;
  for (int i = 0; i < r.size(); ++i)
    if (!problem_.is_prescribed(i)) s += r[i] * r[i];
  return std::sqrt(s);
}

Eigen::VectorXd NewtonSolver::reactions(const Eigen::VectorXd& x, double lambda) const {
  const Eigen::VectorXd r = problem_.residual(x, lambda);
  Eigen::VectorXd out(problem_.prescribed().size());
  for (std::size_t k = 0; k < problem_.prescribed().size(); ++k)
    out[k] = r[problem_.prescribed()[k].dof];
  return out;
}

void NewtonSolver::accept_relaxed(Eigen::VectorXd& x, const Eigen::VectorXd& x_best, double lambda,
                                  double criterion, NewtonResult& res) {
  // The residual is evaluated again at the best iterate with the terms as they are now (a contact
  // set regenerated after that iterate may differ), so that what is accepted is what is committed.
  Eigen::VectorXd r;
  assemble(x_best, lambda, r, false);
  const double norm = free_norm(r);
  if (!(norm <= settings_.relaxed_acceptance * criterion)) return;
  x = x_best;
  res.residual_history.push_back(norm);
  res.status = NewtonStatus::converged;
  res.relaxed = true;
}

NewtonResult NewtonSolver::solve(Eigen::VectorXd& x, double lambda, const Eigen::VectorXd* converged) {
  NewtonResult res;
  linear_.forget_failures();
  for (Term* t : problem_.terms())
    t->newton_begin(converged && converged->size() == x.size() ? *converged : x);
  problem_.apply_prescribed(x, lambda);
  const bool symmetric = problem_.symmetric();
  Eigen::VectorXd r, x_prev, dx;
  double first_norm = -1, prev_norm = -1, alpha = 1, inc = 0;
  // A solve that starts within the increment tolerance of the converged state it comes from (a
  // warp column whose heddles rest during a pick, the prescribed DOFs and the predictor unmoved)
  // has had its increment test passed there: when its residual passes too, it is converged with
  // no iteration. Otherwise the increment test waits for the first correction.
  double last_increment = converged && converged->size() == x.size()
                              ? scaled_increment(x - *converged)
                              : std::numeric_limits<double>::infinity();
  int halvings = 0;
  int refreshes = 0;              // terms renewed at a converged iterate (refresh_at_convergence)
  std::size_t progress_from = 0;  // where the stagnation test's history starts (the last refresh)
  Eigen::VectorXd x_best;         // the smallest-residual iterate, for relaxed acceptance
  double best_norm = std::numeric_limits<double>::infinity();

  bool retest = false;        // x met the tests and is tested again with renewed terms
  double last_criterion = 0;  // the convergence criterion of the last iterate tested
  // NewtonSettings::skip_likely_tangent: the iterate about to be assembled is likely to converge.
  auto likely_converged = [&] {
    if (!settings_.skip_likely_tangent) return false;
    if (retest) return true;
    if (res.iterations == 0) return last_increment <= settings_.increment_tolerance;
    const std::vector<double>& h = res.residual_history;
    if (h.size() < 2) return false;
    const double r1 = h[h.size() - 1], r0 = h[h.size() - 2];
    return r1 < r0 && r1 * r1 <= last_criterion * r0;
  };

  for (int iter = 0;; ++iter) {
    double norm = std::numeric_limits<double>::quiet_NaN();
    bool with_tangent = true;
    if (x.allFinite()) {
      for (Term* t : problem_.terms())
        t->newton_iteration(x);
      with_tangent = !likely_converged();
      assemble(x, lambda, r, with_tangent);
      norm = free_norm(r);
    }
    retest = false;
    // A correction that made the residual explode (large rotations, contact onset) is halved and
    // retried from the previous iterate, up to line_search_steps times.
    const bool exploded =
        !std::isfinite(norm) || (prev_norm >= 0 && norm > settings_.line_search_growth *
                                                              std::max(prev_norm, settings_.residual_floor));
    if (exploded && halvings < settings_.line_search_steps && prev_norm >= 0) {
      ++halvings;
      alpha *= 0.5;
      x = x_prev + alpha * dx;
      last_increment = alpha * inc;
      for (Term* t : problem_.terms())
        t->newton_correction(x_prev, dx, alpha);
      continue;
    }
    res.residual_history.push_back(norm);
    if (settings_.trace && std::isfinite(norm)) {
      Eigen::VectorXd free = r;
      for (const PrescribedDof& p : problem_.prescribed())
        free[p.dof] = 0;
      settings_.trace(res.iterations, x, free);
    }
    if (!std::isfinite(norm)) {
      x = x_prev;  // keep the last finite iterate
      res.status = NewtonStatus::diverged;
      return res;
    }
    if (first_norm < 0) first_norm = norm;
    double reaction = 0;
    for (const PrescribedDof& p : problem_.prescribed())
      reaction += r[p.dof] * r[p.dof];
    res.reference_force = settings_.force_scale > 0
                              ? settings_.force_scale
                              : std::max({res.reference_force, std::sqrt(reaction), first_norm});
    const double criterion =
        settings_.residual_tolerance * res.reference_force + settings_.residual_floor + roundoff_force_;
    last_criterion = criterion;
    const bool residual_ok = norm <= criterion;
    // At the round-off floor the correction is noise (‖K⁻¹‖ times round-off), so only the residual counts.
    const bool at_roundoff = norm <= roundoff_force_ && res.iterations > 0;
    if (residual_ok && (last_increment <= settings_.increment_tolerance || at_roundoff)) {
      // A term whose state went stale while x converged (a contact set kept over the last
      // iterations) renews it at x, and x is tested again with it.
      bool refreshed = false;
      if (refreshes < kMaxRefreshes)
        for (Term* t : problem_.terms())
          refreshed = t->refresh_at_convergence(x) || refreshed;
      if (!refreshed) {
        res.status = NewtonStatus::converged;
        return res;
      }
      ++refreshes;
      res.residual_history.pop_back();              // x is tested again at the top, with the renewed terms
      progress_from = res.residual_history.size();  // a new problem: progress counts from here
      retest = true;
      continue;
    }
    if (res.iterations > 0 &&
        norm > settings_.divergence_factor * std::max(first_norm, settings_.residual_floor)) {
      res.status = NewtonStatus::diverged;
      return res;
    }
    if (settings_.relaxed_acceptance > 0 && norm < best_norm) best_norm = norm, x_best = x;
    const bool at_limit = res.iterations >= settings_.max_iterations;
    if (at_limit || stagnated(res.residual_history, progress_from)) {
      res.status = at_limit ? NewtonStatus::max_iterations : NewtonStatus::stagnated;
      if (best_norm <= settings_.relaxed_acceptance * criterion)
        accept_relaxed(x, x_best, lambda, criterion, res);
      return res;
    }

    if (!with_tangent) assemble(x, lambda, r, true);  // it did not converge after all
    for (const PrescribedDof& p : problem_.prescribed())
      r[p.dof] = 0;
    if (!linear_.factorize(K_, symmetric)) {
      res.status = NewtonStatus::singular;
      return res;
    }
    dx = linear_.solve(-r);
    if (!dx.allFinite()) {
      res.status = NewtonStatus::singular;
      return res;
    }
    inc = scaled_increment(dx);
    alpha = 1;
    if (settings_.max_correction > 0) {
      // No node moves farther than max_correction in one iteration (contact: a soft yarn that loses
      // its support for one iterate must not fall through what holds it).
      double largest = 0;
      for (int i = 0; i < dx.size(); i += kBlock)
        largest = std::max(largest, dx.segment<3>(i).norm());
      if (largest > settings_.max_correction) alpha = settings_.max_correction / largest;
    }
    // And no term's limit is exceeded (contact: parts in contact move relative to each other by at
    // most the smaller radius, while a yarn and the heddle it rides on may swing together).
    for (const Term* t : problem_.terms())
      alpha = std::min(alpha, t->step_limit(x, dx));
    if (settings_.damping_after >= 0 && res.iterations >= settings_.damping_after) alpha *= settings_.damping;
    for (Term* t : problem_.terms())
      t->newton_correction(x, dx, alpha);
    x_prev = x;
    prev_norm = norm;
    halvings = 0;
    x += alpha * dx;
    last_increment = alpha * inc;
    ++res.iterations;
  }
}

}  // namespace heddle::full
