// Newton solver and load stepping (full/solver/newton.hpp, load_path.hpp).

#include <catch2/catch.hpp>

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
