// Contact element (full/contact/contact_element.hpp): residual and tangent against central
// differences in the regularized zone, the linear zone, stick and slip.

#include <catch2/catch.hpp>

#include "full/contact/contact_element.hpp"
#include "full/verify/contact_cases.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

namespace {
// Two crossing 3-node elements: A along x at z = 0, B along y at z = h, radius R each.
ContactVector crossing_state(double h) {
  ContactVector q;
  for (int n = 0; n < 3; ++n) {
    q.segment<9>(9 * n) << -0.01 + 0.01 * n, 0, 0, 0, 1, 0, 0, 0, 1;
    q.segment<9>(27 + 9 * n) << 0, -0.01 + 0.01 * n, h, 0, 0, 1, -1, 0, 0;
  }
  return q;
}
}  // namespace

TEST_CASE("contact tangent matches central differences in every regime", "[full][contact_element][fd]") {
  const double R = 1e-3;
  const SurfaceParticle a{0, 0.1, {0, R}}, b{1, -0.05, {-R, 0}};
  const ContactMap map = contact_map({0, 1, 2}, a, {3, 4, 5}, b);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  struct Regime {
    const char* name;
    double overlap;  // initial penetration [m]
    double drag;     // tangential motion of B since the step start [m]
    double mu;
  };
  // g0 = 2e-6: quadratic zone below it, linear beyond; slip when k_t |u| > μ N.
  for (const Regime rg :
       {Regime{"regularized, frictionless", 1e-6, 0, 0}, Regime{"linear, frictionless", 8e-6, 0, 0},
        Regime{"linear, stick", 8e-6, 1e-8, 0.3}, Regime{"linear, slip", 8e-6, 5e-6, 0.3},
        Regime{"regularized, slip", 1.5e-6, 5e-6, 0.3}}) {
    const ContactLaws laws{1e5, 2e-6, rg.mu, 1e5};
    const ContactVector q_start = crossing_state(2 * R - rg.overlap);
    ContactVector q = q_start;
    for (int k = 0; k < 3; ++k)
      q[27 + 9 * k] += rg.drag, q[27 + 9 * k + 1] += 0.3 * rg.drag;
    q += heddle::test::random_vector<kContactDofs>(kContactDofs, 1e-8);
    const Eigen::Vector3d hist(2e-7, -1e-7, 0);
    ContactVector r;
    ContactMatrix K;
    const ContactResponse c = contact_residual_tangent(map, n, q, q_start, hist, laws, r, &K);
    INFO(rg.name << ": N = " << c.normal_force << " sliding " << c.sliding);
    REQUIRE(c.normal_force > 0);
    if (rg.mu > 0) CHECK(c.sliding == (rg.drag > 1e-7));
    ContactMatrix Kfd;
    const double h = 1e-10;
    for (int j = 0; j < kContactDofs; ++j) {
      ContactVector qp = q, qm = q, rp, rm;
      qp[j] += h, qm[j] -= h;
      contact_residual_tangent(map, n, qp, q_start, hist, laws, rp, nullptr);
      contact_residual_tangent(map, n, qm, q_start, hist, laws, rm, nullptr);
      Kfd.col(j) = (rp - rm) / (2 * h);
    }
    CHECK((K - Kfd).norm() <= 1e-5 * K.norm());
  }
}

TEST_CASE("crossed rods carry the load and saturate at mu N", "[full][contact][verify][crossing]") {
  const CrossingResult r = run_crossing({.load = 4.7, .friction = 0.23});
  REQUIRE(r.completed);
  CHECK(r.normal_force == Approx(4.7).epsilon(1e-3));
  CHECK(r.max_penetration <= r.allowed_penetration);
  const double muN = 0.23 * r.normal_at_end;
  CHECK(r.sliding_friction == Approx(muN).epsilon(0.01));
  for (double f : r.friction_history)
    CHECK(f <= muN * 1.01);
  CHECK(r.friction_history.front() < 0.9 * muN);  // sticking at the start of the drag
}

TEST_CASE("capstan: a yarn pulled over a cylinder slides at T_hold exp(mu theta)",
          "[full][contact][verify][capstan]") {
  // A short wrap keeps the test to seconds; docs/verification.md lists the full range.
  const CapstanResult r = run_capstan({.friction = 0.23, .wrap_deg = 70});
  REQUIRE(r.completed);
  CHECK(r.tension_ratio == Approx(r.reference).epsilon(0.02));
  // The finite yarn thickness: friction at the surface, tension on the axis.
  CHECK(r.tension_ratio == Approx(r.thick_rope_reference).epsilon(0.005));
  CHECK(r.max_penetration_ratio <= 0.05);
}
