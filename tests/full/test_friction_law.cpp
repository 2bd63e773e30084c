// Friction law (full/contact/friction_law.hpp): stick and slip tangents against central differences,
// the Coulomb bound, the return map, continuity at the stick/slip boundary and argument checks.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "full/contact/friction_law.hpp"

using namespace heddle::full;

namespace {
constexpr double kt = 3e5;  // [N/m]
constexpr double mu = 0.25;

Eigen::Vector3d random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

// A random state with kt |u| = ratio · μ N.
struct State {
  Eigen::Vector3d u;
  double N;
};
State random_state(std::mt19937& rng, double ratio_lo, double ratio_hi) {
  std::uniform_real_distribution<double> normal(0.1, 2.0), ratio(ratio_lo, ratio_hi);
  const double N = normal(rng);
  return {ratio(rng) * mu * N / kt * random_direction(rng), N};
}

// Central differences of the force in u (columns) and in N, with relative steps.
void check_tangents_by_fd(const State& s) {
  const FrictionLawValue v = regularized_coulomb(s.u, s.N, mu, kt);
  const double hu = 1e-6 * s.u.norm();
  Eigen::Matrix3d fd_du;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d up = s.u, um = s.u;
    up[j] += hu;
    um[j] -= hu;
    fd_du.col(j) =
        (regularized_coulomb(up, s.N, mu, kt).force - regularized_coulomb(um, s.N, mu, kt).force) / (2 * hu);
  }
  const double hN = 1e-6 * s.N;
  const Eigen::Vector3d fd_dN =
      (regularized_coulomb(s.u, s.N + hN, mu, kt).force - regularized_coulomb(s.u, s.N - hN, mu, kt).force) /
      (2 * hN);
  CHECK((v.dforce_dslip - fd_du).norm() <= 1e-6 * v.dforce_dslip.norm());
  CHECK((v.dforce_dnormal - fd_dN).norm() <= 1e-6 * (mu + 1e-12));
  CHECK((v.dforce_dslip - v.dforce_dslip.transpose()).norm() <= 1e-12 * kt);
}
}  // namespace

TEST_CASE("friction in stick: closed form and tangents by central differences", "[full][friction_law][fd]") {
  std::mt19937 rng(7301);
  for (int trial = 0; trial < 25; ++trial) {
    const State s = random_state(rng, 0.05, 0.9);
    const FrictionLawValue v = regularized_coulomb(s.u, s.N, mu, kt);
    REQUIRE_FALSE(v.sliding);
    CHECK((v.force - kt * s.u).norm() <= 1e-14 * kt * s.u.norm());
    CHECK((v.dforce_dslip - kt * Eigen::Matrix3d::Identity()).norm() == 0);
    CHECK(v.dforce_dnormal.norm() == 0);
    CHECK(v.elastic_slip == s.u);
    check_tangents_by_fd(s);
  }
}

TEST_CASE("friction in slip: closed form and tangents by central differences", "[full][friction_law][fd]") {
  std::mt19937 rng(7302);
  for (int trial = 0; trial < 25; ++trial) {
    const State s = random_state(rng, 1.1, 50);
    const FrictionLawValue v = regularized_coulomb(s.u, s.N, mu, kt);
    REQUIRE(v.sliding);
    const Eigen::Vector3d dir = s.u.normalized();
    CHECK(v.force.norm() == Approx(mu * s.N).epsilon(1e-14));
    CHECK(v.force.cross(dir).norm() <= 1e-14 * mu * s.N);  // parallel to u ...
    CHECK(v.force.dot(dir) > 0);                           // ... and along it
    const Eigen::Matrix3d expected =
        mu * s.N / s.u.norm() * (Eigen::Matrix3d::Identity() - dir * dir.transpose());
    CHECK((v.dforce_dslip - expected).norm() <= 1e-12 * expected.norm());
    CHECK((v.dforce_dnormal - mu * dir).norm() <= 1e-14);
    check_tangents_by_fd(s);
  }
}

TEST_CASE("friction obeys the Coulomb bound and the return map in every state", "[full][friction_law]") {
  std::mt19937 rng(7303);
  for (int trial = 0; trial < 200; ++trial) {
    const State s = random_state(rng, 0.0, 5.0);
    const FrictionLawValue v = regularized_coulomb(s.u, s.N, mu, kt);
    CHECK(v.force.norm() <= mu * s.N * (1 + 1e-14));
    CHECK(v.sliding == (kt * s.u.norm() > mu * s.N));
    // The stored elastic slip reproduces the force ...
    CHECK((kt * v.elastic_slip - v.force).norm() <= 1e-14 * mu * s.N);
    // ... and, fed back with no further slip, gives the same force (a sliding state lands on the
    // boundary kt |u_e| = μ N, where the branch is decided by round-off; the force is not).
    const FrictionLawValue again = regularized_coulomb(v.elastic_slip, s.N, mu, kt);
    if (!v.sliding) CHECK_FALSE(again.sliding);
    CHECK((again.force - v.force).norm() <= 1e-14 * mu * s.N);
  }
}

TEST_CASE("friction force and slip are continuous across the stick/slip boundary", "[full][friction_law]") {
  std::mt19937 rng(7304);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d dir = random_direction(rng);
    const double N = std::uniform_real_distribution<double>(0.1, 2.0)(rng);
    const double r = mu * N / kt;  // slip radius of the boundary
    const double eps = 1e-9;
    const FrictionLawValue at = regularized_coulomb(r * dir, N, mu, kt);
    const FrictionLawValue in = regularized_coulomb((1 - eps) * r * dir, N, mu, kt);
    const FrictionLawValue out = regularized_coulomb((1 + eps) * r * dir, N, mu, kt);
    CHECK_FALSE(in.sliding);
    CHECK(out.sliding);
    CHECK((at.force - mu * N * dir).norm() <= 1e-12 * mu * N);
    CHECK((in.force - out.force).norm() <= 1e-8 * mu * N);
    CHECK((in.elastic_slip - out.elastic_slip).norm() <= 1e-8 * r);
    // The tangent jumps (kt I to kt (I - û ûᵀ)) only in the slip direction: the law is C⁰, not C¹.
    CHECK(((in.dforce_dslip - out.dforce_dslip) * dir).norm() == Approx(kt).epsilon(1e-6));
    const Eigen::Vector3d across = dir.unitOrthogonal();
    CHECK(((in.dforce_dslip - out.dforce_dslip) * across).norm() <= 1e-6 * kt);
  }
}

TEST_CASE("friction with zero normal force transmits nothing", "[full][friction_law]") {
  const Eigen::Vector3d u(2e-6, -1e-6, 0.5e-6);
  const FrictionLawValue v = regularized_coulomb(u, 0, mu, kt);
  CHECK(v.force.norm() == 0);
  CHECK(v.dforce_dslip.norm() == 0);
  CHECK(v.elastic_slip.norm() == 0);
  CHECK(v.sliding);
  CHECK((v.dforce_dnormal - mu * u.normalized()).norm() <= 1e-15);
  // Forward difference in N from 0 (the law is linear in N in slip).
  const double h = 1e-3;
  CHECK(((regularized_coulomb(u, h, mu, kt).force - v.force) / h - v.dforce_dnormal).norm() <= 1e-12);

  const FrictionLawValue zero = regularized_coulomb(Eigen::Vector3d::Zero(), 0, mu, kt);
  CHECK(zero.force.norm() == 0);
  CHECK(zero.dforce_dslip.norm() == 0);
  CHECK(zero.dforce_dnormal.norm() == 0);
  CHECK_FALSE(zero.sliding);

  // Frictionless contact (μ = 0) likewise.
  const FrictionLawValue frictionless = regularized_coulomb(u, 1.0, 0, kt);
  CHECK(frictionless.force.norm() == 0);
  CHECK(frictionless.dforce_dslip.norm() == 0);
  CHECK(frictionless.dforce_dnormal.norm() == 0);
}

TEST_CASE("friction rejects bad arguments with the argument named", "[full][friction_law]") {
  const Eigen::Vector3d u(1e-6, 0, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(regularized_coulomb(u, 1, -0.1, kt), std::invalid_argument);
  CHECK_THROWS_WITH(regularized_coulomb(u, 1, -0.1, kt), Catch::Contains("mu must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, 1, mu, 0), Catch::Contains("tangential_stiffness must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, 1, mu, -kt), Catch::Contains("tangential_stiffness must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, -1, mu, kt), Catch::Contains("normal_force must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, inf, mu, kt), Catch::Contains("normal_force must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, 1, nan, kt), Catch::Contains("mu must"));
  CHECK_THROWS_WITH(regularized_coulomb(u, 1, mu, inf), Catch::Contains("tangential_stiffness must"));
  CHECK_THROWS_WITH(regularized_coulomb(Eigen::Vector3d(nan, 0, 0), 1, mu, kt),
                    Catch::Contains("trial_elastic_slip must"));
}

TEST_CASE("friction with a stick length: closed forms, tangents by central differences, continuity",
          "[full][friction_law][fd]") {
  // kt = μ N / s: stick while |u| <= s whatever N is (friction_law.hpp).
  constexpr double s = 12.5e-6;  // [m]
  std::mt19937 rng(7311);
  auto force = [](const Eigen::Vector3d& u, double N) {
    return regularized_coulomb_slip_length(u, N, mu, s).force;
  };
  for (int trial = 0; trial < 40; ++trial) {
    std::uniform_real_distribution<double> normal(0.01, 2.0), ratio(0.05, 5.0);
    const double N = normal(rng), r = ratio(rng);
    if (std::abs(r - 1) < 0.02) continue;  // the kink at |u| = s
    const Eigen::Vector3d u = r * s * random_direction(rng);
    const FrictionLawValue v = regularized_coulomb_slip_length(u, N, mu, s);
    CHECK(v.sliding == (r > 1));
    if (v.sliding) {
      CHECK(v.force.norm() == Approx(mu * N).epsilon(1e-13));
      CHECK((v.elastic_slip - s * u.normalized()).norm() <= 1e-14 * s);
    } else {
      CHECK((v.force - mu * N / s * u).norm() <= 1e-13 * mu * N);
      CHECK(v.elastic_slip == u);
    }
    // The same force as the stiffness form with kt = μ N / s (one law, two parametrisations).
    CHECK((v.force - regularized_coulomb(u, N, mu, mu * N / s).force).norm() <= 1e-13 * mu * N);
    // Tangents, N included: the stick branch depends on N through kt.
    const double hu = 1e-6 * u.norm(), hN = 1e-6 * N;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d up = u, um = u;
      up[j] += hu, um[j] -= hu;
      const Eigen::Vector3d fd = (force(up, N) - force(um, N)) / (2 * hu);
      CHECK((v.dforce_dslip.col(j) - fd).norm() <= 1e-6 * v.dforce_dslip.norm());
    }
    const Eigen::Vector3d fdN = (force(u, N + hN) - force(u, N - hN)) / (2 * hN);
    CHECK((v.dforce_dnormal - fdN).norm() <= 1e-6 * (v.dforce_dnormal.norm() + mu));
  }
  // Continuous across |u| = s.
  const Eigen::Vector3d d = Eigen::Vector3d(1, 2, -2).normalized();
  CHECK((force((1 - 1e-9) * s * d, 0.7) - force((1 + 1e-9) * s * d, 0.7)).norm() <= 1e-8 * mu * 0.7);
  // Zero normal force transmits nothing; a bad length is refused by name.
  CHECK(regularized_coulomb_slip_length(0.5 * s * d, 0.0, mu, s).force.norm() == 0);
  CHECK_THROWS_WITH(regularized_coulomb_slip_length(s * d, 1.0, mu, 0.0), Catch::Contains("slip_length"));
}
