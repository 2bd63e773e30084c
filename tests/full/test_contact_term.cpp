// ContactTerm's Newton hooks (full/contact/contact_term.hpp): when friction's secant tangent is on.

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "full/contact/contact_term.hpp"
#include "tests/full/dense_tangent.hpp"

using namespace heddle::full;
using heddle::test::dense_tangent;

TEST_CASE("friction's secant count starts again when the set is renewed at a converged iterate",
          "[full][contact]") {
  // Rod B (along y) rests on rod A (along x), 20 μm into it; then B slides 0.2 mm along A, four
  // times the stick zone (0.05 R). The secant is on from the first iteration (secant_slip_after = 0).
  // After refresh_at_convergence at the slid state, the tangent is the law's own again when the
  // count restarts (exactly that of a term that never uses the secant), and still the secant when
  // it does not; one more iteration turns the secant on again.
  const double R = 1e-3;
  BeamModel model;
  const int p = model.add_property("rod", SectionMoments::circle(R), {.young = 200e9, .poisson = 0.3});
  model.add_straight_beam("A", {-0.02, 0, 0}, {0.02, 0, 0}, {0, 0, 1}, 4, p);
  model.add_straight_beam("B", {0, -0.02, 2 * R - 2e-5}, {0, 0.02, 2 * R - 2e-5}, {0, 0, 1}, 4, p);
  const Eigen::VectorXd x0 = model.reference();
  Eigen::VectorXd x1 = x0;
  for (int n : model.beams()[1].nodes)
    x1[BeamModel::dof(n, 0)] += 2e-4;
  const int nodes = model.node_count();

  auto tangent_after_refresh = [&](int secant_after, bool restart, int more_iterations) {
    ContactTerm c(model, {.friction = 0.3,
                          .slip_length_fraction = 0.05,
                          .secant_slip_after = secant_after,
                          .secant_restarts_at_refresh = restart,
                          .detection = {}});
    c.newton_begin(x0);
    c.newton_iteration(x0);
    REQUIRE(c.refresh_at_convergence(x1));  // B moved 0.2 mm since the set was made
    for (int k = 0; k < more_iterations; ++k)
      c.newton_iteration(x1);
    const auto states = c.states(x1);
    REQUIRE(states.size() == 1);
    REQUIRE(states.front().normal_force > 0);
    REQUIRE(states.front().sliding);
    return dense_tangent(c, nodes, x1);
  };
  const Eigen::MatrixXd own = tangent_after_refresh(-1, false, 0);
  const Eigen::MatrixXd kept = tangent_after_refresh(0, false, 0);
  const Eigen::MatrixXd restarted = tangent_after_refresh(0, true, 0);
  const Eigen::MatrixXd next = tangent_after_refresh(0, true, 1);
  // The secant adds μ N / |u| along the slip: not small against the law's own tangent there.
  CHECK((kept - own).norm() > 1e-3 * own.norm());
  CHECK((restarted - own).norm() == 0);
  CHECK((next - kept).norm() <= 1e-12 * kept.norm());
}
