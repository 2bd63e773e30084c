#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "full/harness/harness_terms.hpp"
#include "full/model/beam_term.hpp"
#include "full/model/loads.hpp"
#include "full/solver/block_sparsity.hpp"
#include "tests/full/dense_tangent.hpp"

using namespace heddle::full;
using heddle::test::dense_tangent;

namespace {

/// Two beams meeting at 60° at a junction: a steel rod along z and a strut leaving it sideways.
struct JunctionFixture {
  BeamModel model;
  Beam rod, strut;
  JunctionFixture() {
    const int p =
        model.add_property("steel", SectionMoments::circle(0.3e-3), {.young = 210e9, .poisson = 0.3});
    rod = model.add_straight_beam("rod", {0, 0, 0.02}, {0, 0, 0}, {1, 0, 0}, 2, p);
    strut = model.add_straight_beam("strut", {0, 0, 0}, {0, 0.002, -0.0035}, {1, 0, 0}, 1, p);
  }
};

Eigen::VectorXd residual(const Term& t, const Eigen::VectorXd& x, double lambda = 1) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(x.size());
  t.assemble(x, lambda, r, nullptr);
  return r;
}

}  // namespace

TEST_CASE("junction: zero in the reference, invariant under a rigid rotation") {
  JunctionFixture f;
  const JunctionTerm ties(f.model, {{.node_a = f.rod.nodes.back(), .node_b = f.strut.nodes.front()}});
  const Eigen::VectorXd X = f.model.reference();
  CHECK(residual(ties, X).norm() == Approx(0).margin(1e-12));
  // Rotate the whole model by 2.1 rad about a skew axis and translate it.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(2.1, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  Eigen::VectorXd x = X;
  for (int n = 0; n < f.model.node_count(); ++n) {
    x.segment<3>(9 * n) = R * X.segment<3>(9 * n) + Eigen::Vector3d(0.3, -0.1, 0.2);
    x.segment<3>(9 * n + 3) = R * X.segment<3>(9 * n + 3);
    x.segment<3>(9 * n + 6) = R * X.segment<3>(9 * n + 6);
  }
  const Eigen::VectorXd r = residual(ties, x);
  // Forces relative to what a 1 µm separation would give.
  CHECK(r.norm() / (ties.junctions()[0].position_penalty * 1e-6) < 1e-6);
}

TEST_CASE("junction: tangent equals central differences of the residual") {
  JunctionFixture f;
  const JunctionTerm ties(f.model, {{.node_a = f.rod.nodes.back(), .node_b = f.strut.nodes.front()}});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = f.model.reference();
  for (int i = 0; i < x.size(); ++i)
    x[i] += (i % 9 < 3 ? 2e-4 : 0.05) * u(rng);
  const Eigen::MatrixXd K = dense_tangent(ties, f.model.node_count(), x);
  Eigen::MatrixXd Kfd(x.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    const double h = j % 9 < 3 ? 1e-7 : 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h, xm[j] -= h;
    Kfd.col(j) = (residual(ties, xp) - residual(ties, xm)) / (2 * h);
  }
  CHECK((K - Kfd).norm() <= 1e-6 * K.norm());
  CHECK((K - K.transpose()).norm() <= 1e-12 * K.norm());
}

TEST_CASE("anchor spring: constant force towards the anchor, tangent by central differences") {
  JunctionFixture f;
  const Eigen::Vector3d anchor(0.01, -0.02, -0.3);
  const AnchorSpringTerm spring({{.node = f.strut.nodes.back(), .anchor = anchor, .start = 0, .end = 2.5}});
  Eigen::VectorXd x = f.model.reference();
  x.segment<3>(9 * f.strut.nodes.back()) += Eigen::Vector3d(0.004, 0.001, -0.002);
  const Eigen::VectorXd r = residual(spring, x, 0.8);
  const Eigen::Vector3d d = x.segment<3>(9 * f.strut.nodes.back()) - anchor;
  CHECK((r.segment<3>(9 * f.strut.nodes.back()) - 0.8 * 2.5 * d.normalized()).norm() < 1e-14);
  CHECK(r.norm() == Approx(2.0));
  const Eigen::MatrixXd Kd = dense_tangent(spring, f.model.node_count(), x);
  const int n = f.strut.nodes.back();
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd xp = x, xm = x;
    xp[9 * n + c] += 1e-7, xm[9 * n + c] -= 1e-7;
    const Eigen::VectorXd col = (residual(spring, xp) - residual(spring, xm)) / 2e-7;
    CHECK((Kd.col(9 * n + c) - col).norm() <= 1e-6 * Kd.norm());
  }
}

TEST_CASE("stabilization: drag against the departure from the stage's motion, tangent c on its DOFs") {
  JunctionFixture f;
  const int n = f.strut.nodes.back();
  const std::vector<int> dofs = {9 * n + 0, 9 * n + 2};  // y of that node is left out (prescribed)
  StabilizationTerm drag(dofs);
  const Eigen::VectorXd x0 = f.model.reference();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(x0.size());
  v[9 * n + 0] = 0.01, v[9 * n + 2] = -0.02;  // the stage's motion per unit load factor
  drag.begin_step(x0, 0.3, v);
  Eigen::VectorXd x = x0;
  x.segment<3>(9 * n) += Eigen::Vector3d(0.004, 0.001, -0.002);
  // Off (c = 0): nothing.
  CHECK(residual(drag, x, 0.5).norm() == 0);
  drag.set_coefficient(7.0);
  // At λ = 0.5 the anchor has moved by v (0.5 − 0.3) = (0.002, 0, −0.004): the force is
  // 7 (0.004 − 0.002) along x and 7 (−0.002 + 0.004) along z; y is not one of its DOFs.
  const Eigen::VectorXd r = residual(drag, x, 0.5);
  CHECK(r[9 * n + 0] == Approx(7 * 0.002).epsilon(1e-12));
  CHECK(r[9 * n + 2] == Approx(7 * 0.002).epsilon(1e-12));
  CHECK(r[9 * n + 1] == 0);
  CHECK(std::abs(r.sum() - 2 * 7 * 0.002) < 1e-15);
  CHECK(drag.largest_force(x, 0.5) == Approx(7 * 0.002).epsilon(1e-12));
  CHECK(drag.force_norm(x, 0.5) == Approx(7 * 0.002 * std::sqrt(2.0)).epsilon(1e-12));
  // On the anchor's path the force is zero: steady motion is not resisted.
  Eigen::VectorXd on_path = x0 + (0.9 - 0.3) * v;
  CHECK(residual(drag, on_path, 0.9).norm() < 1e-15);
  // Tangent: c on each of its DOFs' diagonal, nothing else.
  const Eigen::MatrixXd K = dense_tangent(drag, f.model.node_count(), x);
  CHECK(K(9 * n, 9 * n) == 7.0);
  CHECK(K(9 * n + 2, 9 * n + 2) == 7.0);
  CHECK(K.cwiseAbs().sum() == Approx(14.0).epsilon(1e-15));
  // A converged sub-step moves the anchor there: at the same state and load factor, no force; its
  // drag is what the step reports.
  residual(drag, x, 0.5);
  drag.commit_step(x);
  CHECK(residual(drag, x, 0.5).norm() < 1e-15);
  CHECK(drag.largest_committed_force() == Approx(7 * 0.002).epsilon(1e-12));
  CHECK(drag.largest_committed_norm() == Approx(7 * 0.002 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("stabilization: releasing the drag ends at the unstabilized equilibrium") {
  // A cantilever 0.8 m long (r = 2 mm, E = 70 GPa; tip stiffness 3 EI / L³ = 5.2 N/m) with a
  // small tip load: solved plainly, and with a drag of c = 20 N/m anchored at the unloaded state,
  // which holds the tip back to about a fifth of its deflection. The releases must bring it to the
  // plain solution: an independent solve of the same equilibrium. 40 elements: the drag left on
  // each of 240 DOFs adds up, so the release must judge the drags' norm, not the largest one.
  BeamModel model;
  const SectionMoments section = SectionMoments::circle(2e-3);
  const int prop = model.add_property("beam", section, {.young = 70e9, .poisson = 0.3});
  const int tip = model.add_straight_beam("beam", {0, 0, 0}, {0.8, 0, 0}, {0, 1, 0}, 40, prop).nodes.back();
  const double P = 0.05 * 3 * 70e9 * section.I1 / (0.8 * 0.8);  // tip deflection 5 % of L, linearly
  const Eigen::VectorXd X = model.reference();
  double drag_norm_left = 0;
  auto solve = [&](double c, int releases, double* drag_left, int* release_iterations) {
    BeamTerm beams(model);
    NodalLoadTerm load({{BeamModel::dof(tip, 1), P}});
    StaticProblem problem(model.dof_count(), 0.8);
    problem.add_term(beams);
    problem.add_term(load);
    for (int k = 0; k < 9; ++k)
      problem.prescribe(k, X[k]);
    std::vector<int> free_positions;
    for (int n = 1; n < model.node_count(); ++n)
      for (int k = 0; k < 3; ++k)
        free_positions.push_back(BeamModel::dof(n, k));
    StabilizationTerm drag(free_positions);
    problem.add_term(drag);
    NewtonSolver newton(problem, {.max_iterations = 60, .residual_tolerance = 1e-10, .force_scale = P});
    Eigen::VectorXd x = X;
    drag.set_coefficient(c);
    drag.begin_step(x, 0, Eigen::VectorXd());
    REQUIRE(newton.solve(x, 1).status == NewtonStatus::converged);
    newton.commit_step(x);
    if (c > 0) {
      *drag_left = drag.largest_committed_force();
      *release_iterations = 0;
      *drag_left = release_drag(newton, drag, c, 1, releases, x, *release_iterations);
      drag_norm_left = drag.largest_committed_norm();
    }
    return x;
  };
  double unused = 0;
  int unused_iterations = 0;
  const Eigen::VectorXd plain = solve(0, 0, &unused, &unused_iterations);
  const double deflection = plain[BeamModel::dof(tip, 1)];
  REQUIRE(deflection > 0.03);

  SECTION("no release: the drag holds the tip back") {
    double drag = 0;
    int iterations = 0;
    const Eigen::VectorXd held = solve(20, 0, &drag, &iterations);
    CHECK(held[BeamModel::dof(tip, 1)] < 0.5 * deflection);
    CHECK(drag_norm_left > 0.1 * P);
    CHECK(drag <= drag_norm_left);
    CHECK(iterations == 0);
  }
  SECTION("released: the plain equilibrium, with the drag within the residual criterion") {
    double drag = 0;
    int iterations = 0;
    const Eigen::VectorXd released = solve(20, 40, &drag, &iterations);
    CHECK(drag <= 1e-10 * P);
    CHECK(drag_norm_left <= 1e-10 * P);
    CHECK(iterations > 0);
    CHECK(std::abs(released[BeamModel::dof(tip, 1)] - deflection) < 1e-6 * deflection);
    CHECK((released - plain).lpNorm<Eigen::Infinity>() < 1e-6 * deflection);
  }
}
