// Newton solver and load stepping (full/solver/newton.hpp, load_path.hpp).

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "full/model/beam_model.hpp"
#include "full/model/beam_term.hpp"
#include "full/model/loads.hpp"
#include "full/solver/load_path.hpp"
#include "full/solver/newton.hpp"

using namespace heddle::full;

namespace {
struct Cantilever {
  BeamModel model;
  int tip = 0;
  double EI = 0;
  Cantilever(int elements) {
    const SectionMoments s = SectionMoments::circle(2e-3);
    const int p = model.add_property("beam", s, {.young = 70e9, .poisson = 0.3});
    tip = model.add_straight_beam("beam", {0, 0, 0}, {0.8, 0, 0}, {0, 1, 0}, elements, p).nodes.back();
    EI = 70e9 * s.I1;
  }
  void clamp(StaticProblem& p) const {
    for (int c = 0; c < 9; ++c)
      p.prescribe(c, model.reference()[c]);
  }
};
}  // namespace

namespace {
// The tangent of a term on the first DOF of node 0: k there, zero elsewhere in the block.
void add_scalar_stiffness(TangentScatter& K, double k) {
  Eigen::Matrix<double, 9, 9> block = Eigen::Matrix<double, 9, 9>::Zero();
  block(0, 0) = k;
  K.add_block(0, 0, block);
}

// One node's 9 DOFs with all but the first held at 0: the problem of a term on one scalar DOF.
StaticProblem scalar_problem(Term& term) {
  StaticProblem problem(9, 1.0);
  problem.add_term(term);
  for (int c = 1; c < 9; ++c)
    problem.prescribe(c, 0.0);
  return problem;
}
}  // namespace

TEST_CASE("reactions balance the applied load", "[full][newton]") {
  Cantilever c(8);
  BeamTerm beams(c.model);
  const double P = 3 * c.EI / (0.8 * 0.8);
  NodalLoadTerm load({{BeamModel::dof(c.tip, 1), P}, {BeamModel::dof(c.tip, 2), -0.5 * P}});
  StaticProblem problem(c.model.dof_count(), 0.8);
  problem.add_term(beams);
  problem.add_term(load);
  c.clamp(problem);
  NewtonSolver newton(problem);
  LoadPath path(newton, {.initial_step = 0.25});
  Eigen::VectorXd x = c.model.reference();
  REQUIRE(path.follow(x, 0, 1).completed);
  const Eigen::VectorXd R = newton.reactions(x, 1);
  // Force equilibrium of the whole beam: the clamp's force resultant is minus the load.
  CHECK(R[0] == Approx(0).margin(1e-9 * P));
  CHECK(R[1] == Approx(-P).epsilon(1e-8));
  CHECK(R[2] == Approx(0.5 * P).epsilon(1e-8));
}

TEST_CASE("mixed (MIP) and displacement Newton converge to the same state", "[full][newton]") {
  Eigen::VectorXd states[2];
  int iterations[2];
  for (int mixed = 0; mixed < 2; ++mixed) {
    Cantilever c(10);
    BeamTerm beams(c.model, mixed == 1);
    NodalLoadTerm load({{BeamModel::dof(c.tip, 1), 4 * c.EI / (0.8 * 0.8)}});
    StaticProblem problem(c.model.dof_count(), 0.8);
    problem.add_term(beams);
    problem.add_term(load);
    c.clamp(problem);
    NewtonSolver newton(problem, {.max_iterations = 60});
    LoadPath path(newton, {.initial_step = 0.1, .max_step = 0.1});
    states[mixed] = c.model.reference();
    const PathResult res = path.follow(states[mixed], 0, 1);
    REQUIRE(res.completed);
    iterations[mixed] = res.iterations;
  }
  CHECK((states[0] - states[1]).lpNorm<Eigen::Infinity>() <= 1e-8);
  CHECK(iterations[1] < iterations[0]);
}

TEST_CASE("a step too large is cut back and the path still completes", "[full][newton][load_path]") {
  Cantilever c(10);
  BeamTerm beams(c.model);
  NodalLoadTerm load({{BeamModel::dof(c.tip, 1), 15 * c.EI / (0.8 * 0.8)}});
  StaticProblem problem(c.model.dof_count(), 0.8);
  problem.add_term(beams);
  problem.add_term(load);
  c.clamp(problem);
  NewtonSolver newton(problem, {.max_iterations = 4});  // tight: the full step cannot converge
  LoadPath path(newton, {.initial_step = 1.0});
  Eigen::VectorXd x = c.model.reference();
  const PathResult res = path.follow(x, 0, 1);
  CHECK(res.completed);
  CHECK(res.cutbacks > 0);
  CHECK(x.allFinite());
}

TEST_CASE("non-convergence is a status, not a crash or NaN", "[full][newton][load_path]") {
  Cantilever c(4);
  BeamTerm beams(c.model);
  NodalLoadTerm load({{BeamModel::dof(c.tip, 1), 50 * c.EI}});
  StaticProblem problem(c.model.dof_count(), 0.8);
  problem.add_term(beams);
  problem.add_term(load);
  c.clamp(problem);
  NewtonSolver newton(problem, {.max_iterations = 1});
  LoadPath path(newton, {.initial_step = 0.5, .min_step = 0.1});
  Eigen::VectorXd x = c.model.reference();
  const PathResult res = path.follow(x, 0, 1);
  CHECK_FALSE(res.completed);
  CHECK(res.lambda < 1);
  CHECK(res.failure.status != NewtonStatus::converged);
  CHECK(x.allFinite());
}

namespace {
// One free DOF on a spring that follows the load factor up to lambda_star; past it the residual is
// 1 whatever x is (no equilibrium): the model of a state from which no step size converges.
struct SpringWithoutEquilibriumPast : Term {
  double k = 10, lambda_star = 0.1;
  void declare_coupling(CouplingGraph& g) const override { g.add_clique(std::vector<int>{0}); }
  void assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r,
                TangentScatter* K) const override {
    r[0] += lambda <= lambda_star ? k * (x[0] - lambda) : 1.0;
    if (K) add_scalar_stiffness(*K, k);
  }
};
}  // namespace

TEST_CASE("after progress, a path gives up after max_failures_after_progress failures in a row",
          "[full][newton][load_path]") {
  SpringWithoutEquilibriumPast spring;
  StaticProblem problem = scalar_problem(spring);
  NewtonSolver newton(problem, {.max_iterations = 5});
  // Steps of 0.5, 0.25, 0.125 fail before any progress and are cut back whatever the limit;
  // 0.0625 converges; then 0.0625 (to 0.125) fails, 0.03125 converges at 0.09375, and 0.03125 and
  // 0.015625 fail: the second failure in a row since that progress.
  for (const int limit : {0, 2}) {
    LoadPath path(newton, {.initial_step = 0.5,
                           .min_step = 0.5 / 256,
                           .max_step = 0.5,
                           .growth = 1,
                           .max_failures_after_progress = limit});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
    const PathResult res = path.follow(x, 0, 1);
    INFO("limit " << limit);
    CHECK_FALSE(res.completed);
    CHECK(res.failure.status != NewtonStatus::converged);
    CHECK(x[0] == Approx(res.lambda).epsilon(1e-12));  // the last converged state is kept
    if (limit == 2) {
      CHECK(res.lambda == 0.09375);
      CHECK(res.cutbacks == 6);
      CHECK(res.steps == 2);
    } else {  // halvings on to min_step, creeping up to lambda_star
      CHECK(res.lambda > 0.09375);
      CHECK(res.lambda <= spring.lambda_star);
      CHECK(res.cutbacks > 6);
    }
  }
}

namespace {
// x follows the load factor on a spring; records where each solve's terms began.
struct RecordsBegin : Term {
  double k = 10;
  std::vector<double> begun;
  void declare_coupling(CouplingGraph& g) const override { g.add_clique(std::vector<int>{0}); }
  void newton_begin(const Eigen::VectorXd& x) override { begun.push_back(x[0]); }
  void assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r,
                TangentScatter* K) const override {
    r[0] += k * (x[0] - lambda);
    if (K) add_scalar_stiffness(*K, k);
  }
};
}  // namespace

TEST_CASE("the predictor starts Newton on the last step's motion, the terms at the converged state",
          "[full][newton][load_path]") {
  // Converged at lambda = 0.25 (x = 0.25) and 0.5 (x = 0.5); the next step to 0.75. The secant
  // predictor lands on x = 0.75, the solution: the first residual is 0. From x = 0.5 it is
  // k (0.5 - 0.75) = -2.5.
  for (const bool with_history : {true, false}) {
    RecordsBegin spring;
    StaticProblem problem = scalar_problem(spring);
    NewtonSolver newton(problem);
    LoadPath path(
        newton, {.initial_step = 0.25, .min_step = 0.25, .max_step = 0.25, .growth = 1, .extrapolate = true});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(9), before = Eigen::VectorXd::Zero(9);
    x[0] = 0.5, before[0] = 0.25;
    double first_residual = -1;
    const PathResult res = path.follow(
        x, 0.5, 0.75,
        [&](double, const NewtonResult& nr, const Eigen::VectorXd&) {
          first_residual = nr.residual_history.front();
        },
        with_history ? &before : nullptr, 0.25);
    INFO("with history " << with_history);
    REQUIRE(res.completed);
    CHECK(x[0] == Approx(0.75).epsilon(1e-12));
    REQUIRE(spring.begun.size() == 1);
    CHECK(spring.begun[0] == 0.5);  // the converged state, not the predictor's 0.75
    CHECK(first_residual == Approx(with_history ? 0.0 : 2.5).margin(1e-12));
  }
}

TEST_CASE("a free-floating beam gives a status, not a crash", "[full][newton]") {
  Cantilever c(3);
  BeamTerm beams(c.model);
  NodalLoadTerm load({{BeamModel::dof(c.tip, 1), 1.0}});
  StaticProblem problem(c.model.dof_count(), 0.8);  // no support: rigid modes, singular tangent
  problem.add_term(beams);
  problem.add_term(load);
  NewtonSolver newton(problem, {.max_iterations = 5});
  Eigen::VectorXd x = c.model.reference();
  const NewtonResult r = newton.solve(x, 1);
  CHECK(r.status != NewtonStatus::converged);
  CHECK(x.allFinite());
}

namespace {
// One free DOF with the residual √x for x > 0 and −2 √(−x) for x < 0: Newton maps x to −x for every
// x (x − f/f' = x − 2x on both branches), an exact 2-cycle whose residuals are √|x| and 2 √|x|, the
// model of a kinked contact residual that Newton circles round instead of converging.
struct KinkedSpring : Term {
  void declare_coupling(CouplingGraph& g) const override { g.add_clique(std::vector<int>{0}); }
  void assemble(const Eigen::VectorXd& x, double, Eigen::VectorXd& r, TangentScatter* K) const override {
    const double u = x[0], s = std::sqrt(std::abs(u));
    r[0] += u > 0 ? s : -2 * s;
    if (K) add_scalar_stiffness(*K, u > 0 ? 0.5 / s : 1 / s);
  }
};
}  // namespace

TEST_CASE("a limit cycle within the relaxed factor is accepted at its best iterate", "[full][newton]") {
  KinkedSpring spring;
  StaticProblem problem = scalar_problem(spring);
  // From x = −u the residuals alternate 2 √u (first, so F_ref = 2 √u) and √u at x = +u. With a
  // relative tolerance of 0.1 the criterion is 0.2 √u: the best iterate is 5 times above it.
  const double u = 1e-4, best = std::sqrt(u);
  for (double factor : {0.0, 2.0, 10.0}) {
    NewtonSolver newton(problem,
                        {.max_iterations = 12, .residual_tolerance = 0.1, .relaxed_acceptance = factor});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
    x[0] = -u;
    const NewtonResult r = newton.solve(x, 1);
    INFO("relaxed_acceptance " << factor);
    REQUIRE(r.residual_history.size() >= 3);
    CHECK(r.residual_history[1] == Approx(best).epsilon(1e-9));  // the cycle is there
    if (factor == 10.0) {
      CHECK(r.status == NewtonStatus::converged);
      CHECK(r.relaxed);
      CHECK(x[0] == Approx(u).epsilon(1e-9));  // the best iterate, not the last one (−u)
      CHECK(r.residual_history.back() == Approx(best).epsilon(1e-9));
    } else {
      CHECK(r.status == NewtonStatus::max_iterations);
      CHECK_FALSE(r.relaxed);
      CHECK(x[0] == Approx(-u).epsilon(1e-9));  // 12 iterations from −u: back at −u
    }
  }
}

namespace {
// One free DOF held by a spring k towards an anchor that moves from 1 to 3 the first time the term
// is asked to refresh at a converged iterate: the model of a contact set renewed at convergence.
struct MovingAnchor : Term {
  double k = 10, anchor = 1, renewed = 3;
  int refreshes = 0;
  void declare_coupling(CouplingGraph& g) const override { g.add_clique(std::vector<int>{0}); }
  void assemble(const Eigen::VectorXd& x, double, Eigen::VectorXd& r, TangentScatter* K) const override {
    r[0] += k * (x[0] - anchor);
    if (K) add_scalar_stiffness(*K, k);
  }
  bool refresh_at_convergence(const Eigen::VectorXd&) override {
    if (anchor == renewed) return false;
    anchor = renewed, ++refreshes;
    return true;
  }
};
}  // namespace

TEST_CASE("a term renewed at a converged iterate is tested again, and Newton goes on to its equilibrium",
          "[full][newton]") {
  MovingAnchor spring;
  StaticProblem problem = scalar_problem(spring);
  NewtonSolver newton(problem);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
  const NewtonResult r = newton.solve(x, 1);
  CHECK(r.status == NewtonStatus::converged);
  CHECK(spring.refreshes == 1);
  CHECK(x[0] == Approx(3).epsilon(1e-12));  // the renewed anchor's equilibrium, not the first one
  // Linear: one correction to x = 1, one to x = 3, each confirmed by the residual test.
  CHECK(r.iterations == 2);
}

TEST_CASE("a fixed force scale replaces the first residual in the convergence test", "[full][newton]") {
  // The cantilever's tip moved 5 cm up by a prescribed DOF: its first residual is the clamp-to-tip
  // stiffness times 5 cm, not a force of the problem. With force_scale the test uses that force
  // instead, and the converged residual is within residual_tolerance of it.
  Cantilever c(8);
  BeamTerm beams(c.model);
  for (const double scale : {0.0, 2.5}) {
    StaticProblem problem(c.model.dof_count(), 0.8);
    problem.add_term(beams);
    c.clamp(problem);
    problem.prescribe(BeamModel::dof(c.tip, 2), 0, 0.05);
    NewtonSolver newton(problem, {.max_iterations = 40, .residual_tolerance = 1e-6, .force_scale = scale});
    Eigen::VectorXd x = c.model.reference();
    const NewtonResult res = newton.solve(x, 1);
    INFO("force scale " << scale);
    REQUIRE(res.status == NewtonStatus::converged);
    if (scale > 0)
      CHECK(res.reference_force == scale);
    else
      CHECK(res.reference_force >= res.residual_history.front());
    CHECK(res.residual_history.back() <= 1e-6 * res.reference_force + 1e-6);
  }
}

TEST_CASE("damped corrections end the limit cycle that full ones circle, and a stagnation window stops it",
          "[full][newton]") {
  // KinkedSpring again: full Newton maps x to −x. Damped by α from the second correction on,
  // x → x − 2 α x = 0.4 x for α = 0.3: from x = −u, two full corrections bring x back to −u, then
  // x_j = −0.4^j u, with the residual 2 √|x_j|. The test 1e-3 F_ref = 2e-3 √u first holds at
  // 0.4^j <= 1e-6, j = 16: 18 corrections.
  // With a stagnation window of 5 and a factor of 0.4: undamped, the residuals alternate 2 √u and
  // √u, the smallest of the last 5 (√u) is not below 0.4 times the first (0.8 √u), and the solve
  // stops once it has 6 residuals, after 5 corrections, instead of at the 40-iteration limit.
  // Damped, the residual falls by √0.4 per correction (0.1 over 5): the window does not stop it,
  // and it converges after the same 18 corrections.
  KinkedSpring spring;
  StaticProblem problem = scalar_problem(spring);
  const double u = 1e-4;
  for (const int window : {0, 5})
    for (const double damping : {1.0, 0.3}) {
      NewtonSolver newton(problem, {.max_iterations = 40,
                                    .residual_tolerance = 1e-3,
                                    .damping_after = 2,
                                    .damping = damping,
                                    .stagnation_window = window,
                                    .stagnation_factor = 0.4});
      Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
      x[0] = -u;
      const NewtonResult r = newton.solve(x, 1);
      INFO("damping " << damping << ", stagnation window " << window);
      if (damping == 1.0 && window == 0) {
        CHECK(r.status == NewtonStatus::max_iterations);
      } else if (damping == 1.0) {
        CHECK(r.status == NewtonStatus::stagnated);
        CHECK(r.iterations == 5);
        CHECK(std::string(to_string(r.status)) == "not converged (no progress)");
      } else {
        REQUIRE(r.status == NewtonStatus::converged);
        CHECK(r.iterations == 18);
        CHECK(x[0] == Approx(-std::pow(0.4, 16) * u).epsilon(1e-9));
      }
    }
}

TEST_CASE("a solve that starts at its converged state takes no iteration, one moved from it does",
          "[full][newton]") {
  // The spring k (x − λ) with k = 10: converged at λ = 0.5 at x = 0.5. Solved again at λ = 0.5 from
  // that state, the residual and the increment tests hold before any correction. From the state
  // moved by 1e-3 (the predictor of a moving step), or without the converged state to measure
  // from, it does not: one correction, which lands the linear spring on its solution (residual 0,
  // at the round-off floor, where the increment test is waived).
  RecordsBegin spring;
  StaticProblem problem = scalar_problem(spring);
  NewtonSolver newton(problem);
  Eigen::VectorXd converged = Eigen::VectorXd::Zero(9);
  converged[0] = 0.5;
  for (const double shift : {0.0, 1e-3}) {
    Eigen::VectorXd x = converged;
    x[0] += shift;
    const NewtonResult res = newton.solve(x, 0.5, &converged);
    INFO("shift " << shift);
    REQUIRE(res.status == NewtonStatus::converged);
    CHECK(x[0] == Approx(0.5).epsilon(1e-12));
    CHECK(res.iterations == (shift == 0 ? 0 : 1));
  }
  Eigen::VectorXd x = converged;
  const NewtonResult res = newton.solve(x, 0.5);
  REQUIRE(res.status == NewtonStatus::converged);
  CHECK(res.iterations == 1);
}

namespace {
// r = x³ + x − λ b on one DOF: Newton converges quadratically from x = 0.
struct CubicSpring : Term {
  double b = 3;
  void declare_coupling(CouplingGraph& g) const override { g.add_clique(std::vector<int>{0}); }
  void assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r,
                TangentScatter* K) const override {
    r[0] += x[0] * x[0] * x[0] + x[0] - lambda * b;
    if (K) add_scalar_stiffness(*K, 3 * x[0] * x[0] + 1);
  }
};
}  // namespace

TEST_CASE("the iterate that converges is assembled without its tangent", "[full][newton]") {
  CubicSpring spring;
  StaticProblem problem = scalar_problem(spring);
  std::vector<int> iterations, tangents;
  std::vector<double> solutions;
  for (const bool skip : {false, true}) {
    NewtonSettings s;
    s.skip_likely_tangent = skip;
    NewtonSolver newton(problem, s);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
    const NewtonResult res = newton.solve(x, 1.0);
    REQUIRE(res.status == NewtonStatus::converged);
    iterations.push_back(res.iterations);
    tangents.push_back(newton.timings().assemblies);
    solutions.push_back(x[0]);
  }
  CHECK(std::abs(solutions[1] * solutions[1] * solutions[1] + solutions[1] - 3) < 1e-9);  // x = 1.2134...
  CHECK(iterations[0] == iterations[1]);
  CHECK(solutions[0] == solutions[1]);
  CHECK(tangents[0] == iterations[0] + 1);  // one per correction, and the converged iterate's
  CHECK(tangents[1] == iterations[1]);      // one per correction only
}
