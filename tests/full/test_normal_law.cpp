// Normal contact law (full/contact/normal_law.hpp): closed forms, central differences, continuity,
// penalty adaptation and argument checks.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "full/contact/normal_law.hpp"

using namespace heddle::full;

namespace {
constexpr double k = 2.5e4;  // [N/m]
constexpr double g0 = 1e-5;  // [m]

double force(double g) {
  return regularized_penalty(g, k, g0).force;
}
double energy(double g) {
  return regularized_penalty(g, k, g0).energy;
}
}  // namespace

TEST_CASE("normal law closed-form values in each branch", "[full][normal_law]") {
  for (double g : {0.0, 1e-9, 3e-3}) {
    const NormalLawValue v = regularized_penalty(g, k, g0);
    CHECK(v.energy == 0);
    CHECK(v.force == 0);
    CHECK(v.dforce_dgap == 0);
  }
  const NormalLawValue half = regularized_penalty(-0.5 * g0, k, g0);
  CHECK(half.force == Approx(k * g0 / 8));
  CHECK(half.energy == Approx(k * g0 * g0 / 48));
  CHECK(half.dforce_dgap == Approx(-k / 2));

  const NormalLawValue deep = regularized_penalty(-2 * g0, k, g0);
  CHECK(deep.force == Approx(1.5 * k * g0));
  CHECK(deep.energy == Approx(7.0 / 6.0 * k * g0 * g0));
  CHECK(deep.dforce_dgap == Approx(-k));

  const NormalLawValue at_g0 = regularized_penalty(-g0, k, g0);
  CHECK(at_g0.force == Approx(k * g0 / 2));
  CHECK(at_g0.energy == Approx(k * g0 * g0 / 6));
  CHECK(at_g0.dforce_dgap == Approx(-k));
}

TEST_CASE("normal law: force = -dPi/dg and dforce_dgap = df/dg by central differences",
          "[full][normal_law][fd]") {
  std::mt19937 rng(4101);
  struct Branch {
    const char* name;
    double lo, hi;
  };
  const Branch branches[] = {
      {"open", 0.01 * g0, 5 * g0}, {"regularized", -0.99 * g0, -0.01 * g0}, {"linear", -20 * g0, -1.01 * g0}};
  for (const Branch& b : branches) {
    SECTION(b.name) {
      std::uniform_real_distribution<double> gap(b.lo, b.hi);
      for (int trial = 0; trial < 20; ++trial) {
        const double g = gap(rng);
        // Step relative to the distance to the nearest knot: stays in the branch, and the cubic
        // energy's truncation error h² k / (6 g0) stays small against f = k g² / (2 g0).
        const double h = 1e-4 * std::min(std::abs(g), std::abs(g + g0));
        const NormalLawValue v = regularized_penalty(g, k, g0);
        const double fd_force = -(energy(g + h) - energy(g - h)) / (2 * h);
        const double fd_stiffness = (force(g + h) - force(g - h)) / (2 * h);
        CHECK(v.force == Approx(fd_force).epsilon(1e-7).margin(1e-12 * k * g0));
        CHECK(v.dforce_dgap == Approx(fd_stiffness).epsilon(1e-7).margin(1e-9 * k));
        CHECK(v.energy >= 0);
        CHECK(v.force >= 0);
        CHECK(v.dforce_dgap <= 0);
      }
    }
  }
}

TEST_CASE("normal law is C1 at the contact onset and at the regularization depth", "[full][normal_law]") {
  const double eps = 1e-9 * g0;
  for (double knot : {0.0, -g0}) {
    const NormalLawValue below = regularized_penalty(knot - eps, k, g0);
    const NormalLawValue above = regularized_penalty(knot + eps, k, g0);
    const NormalLawValue at = regularized_penalty(knot, k, g0);
    // Both one-sided limits equal the value at the knot (up to O(eps) drift).
    CHECK(below.force == Approx(at.force).margin(1e-6 * k * g0));
    CHECK(above.force == Approx(at.force).margin(1e-6 * k * g0));
    CHECK(below.dforce_dgap == Approx(at.dforce_dgap).margin(1e-6 * k));
    CHECK(above.dforce_dgap == Approx(at.dforce_dgap).margin(1e-6 * k));
    CHECK(below.energy == Approx(at.energy).margin(1e-6 * k * g0 * g0));
    CHECK(above.energy == Approx(at.energy).margin(1e-6 * k * g0 * g0));
    // One-sided difference quotients of f and of Π agree with f' and -f at the knot.
    const double d = 1e-6 * g0;
    CHECK((force(knot + d) - force(knot)) / d == Approx(at.dforce_dgap).margin(1e-5 * k));
    CHECK((force(knot) - force(knot - d)) / d == Approx(at.dforce_dgap).margin(1e-5 * k));
    CHECK(-(energy(knot + d) - energy(knot)) / d == Approx(at.force).margin(1e-5 * k * g0));
    CHECK(-(energy(knot) - energy(knot - d)) / d == Approx(at.force).margin(1e-5 * k * g0));
  }
}

TEST_CASE("penalty_for_penetration round trip in both branches", "[full][normal_law]") {
  const double f = 0.37;  // [N]
  for (double p : {0.2 * g0, g0, 1.7 * g0, 40 * g0}) {
    const double kp = penalty_for_penetration(f, p, g0);
    CHECK(kp > 0);
    CHECK(regularized_penalty(-p, kp, g0).force == Approx(f).epsilon(1e-12));
  }
  CHECK(penalty_for_penetration(f, 0.5 * g0, g0) == Approx(2 * g0 * f / (0.25 * g0 * g0)));
  CHECK(penalty_for_penetration(f, 3 * g0, g0) == Approx(f / (2.5 * g0)));
}

TEST_CASE("normal law rejects bad arguments with the argument named", "[full][normal_law]") {
  CHECK_THROWS_AS(regularized_penalty(-1e-6, 0, g0), std::invalid_argument);
  CHECK_THROWS_WITH(regularized_penalty(-1e-6, 0, g0), Catch::Contains("penalty must"));
  CHECK_THROWS_WITH(regularized_penalty(-1e-6, -k, g0), Catch::Contains("penalty must"));
  CHECK_THROWS_WITH(regularized_penalty(-1e-6, k, 0), Catch::Contains("regularization must"));
  CHECK_THROWS_WITH(regularized_penalty(-1e-6, k, -g0), Catch::Contains("regularization must"));
  CHECK_THROWS_WITH(regularized_penalty(std::nan(""), k, g0), Catch::Contains("gap must"));
  CHECK_THROWS_WITH(regularized_penalty(-1e-6, std::nan(""), g0), Catch::Contains("penalty must"));
  CHECK_THROWS_WITH(penalty_for_penetration(0, 1e-6, g0), Catch::Contains("force must"));
  CHECK_THROWS_WITH(penalty_for_penetration(1, 0, g0), Catch::Contains("allowed_penetration must"));
  CHECK_THROWS_WITH(penalty_for_penetration(1, 1e-6, 0), Catch::Contains("regularization must"));
}
