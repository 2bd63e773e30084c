// The verification targets of the beam (full/verify/beam_cases.hpp), at loads not used to tune
// anything: drawn from a fixed-seed generator over the ranges.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "full/verify/beam_cases.hpp"

using namespace heddle::full;

namespace {
double max_error(const CantileverResult& r) {
  return std::max({std::abs(r.fe.w_over_L - r.reference.w_over_L),
                   std::abs(r.fe.u_over_L - r.reference.u_over_L),
                   std::abs(r.fe.rotation_rad - r.reference.rotation_rad)});
}
}  // namespace

TEST_CASE("cantilever meets its targets for K drawn in [0.5, 20]", "[full][verify][cantilever]") {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> K(0.5, 20);
  for (int i = 0; i < 5; ++i) {
    const double k = K(gen);
    const CantileverResult r = run_cantilever({.load = k, .elements = 20, .poisson = 0.3});
    INFO("K = " << k);
    REQUIRE(r.path.completed);
    CHECK(std::abs(r.fe.w_over_L - r.reference.w_over_L) <= 0.002);
    CHECK(std::abs(r.fe.u_over_L - r.reference.u_over_L) <= 0.002);
    CHECK(std::abs(r.fe.rotation_rad - r.reference.rotation_rad) <= 0.005);
  }
}

TEST_CASE("cantilever error falls at second order when N doubles",
          "[full][verify][cantilever][convergence]") {
  // Slenderness 1e4 so extensibility and shear (relative ~ (R/L)^2) stay far below the FE error.
  const double e10 = max_error(run_cantilever({.load = 7.3, .elements = 10, .slenderness = 1e4}));
  const double e20 = max_error(run_cantilever({.load = 7.3, .elements = 20, .slenderness = 1e4}));
  const double e40 = max_error(run_cantilever({.load = 7.3, .elements = 40, .slenderness = 1e4}));
  INFO("errors " << e10 << " " << e20 << " " << e40);
  CHECK(std::log2(e10 / e20) >= 1.8);
  CHECK(std::log2(e20 / e40) >= 1.8);
}

TEST_CASE("no shear or membrane locking: the error does not grow with slenderness",
          "[full][verify][locking]") {
  double previous = 0;
  for (double slenderness : {100.0, 1000.0, 10000.0, 100000.0}) {
    const CantileverResult r = run_cantilever({.load = 4.1, .elements = 20, .slenderness = slenderness});
    REQUIRE(r.path.completed);
    const double e = max_error(r);
    INFO("L/R = " << slenderness << " error " << e);
    CHECK(e <= 0.002);
    if (previous > 0) CHECK(e <= 1.5 * previous);
    previous = e;
  }
}

TEST_CASE("no Poisson locking: nu = 0.3 bends like nu = 0", "[full][verify][locking]") {
  // Without the condensed bending modulus, ν = 0.3 would stiffen bending by (1-ν)/((1+ν)(1-2ν)) = 1.35.
  const CantileverResult a = run_cantilever({.load = 2.2, .elements = 20, .poisson = 0.0});
  const CantileverResult b = run_cantilever({.load = 2.2, .elements = 20, .poisson = 0.3});
  CHECK(std::abs(a.fe.w_over_L - b.fe.w_over_L) <= 1e-4);
  CHECK(std::abs(b.fe.w_over_L - b.reference.w_over_L) <= 0.002);
}

TEST_CASE("roll-up follows the circle and closes it", "[full][verify][rollup]") {
  for (double F : {0.37, 0.81, 1.0}) {
    const RollupResult r = run_rollup({.fraction = F, .elements = 20});
    INFO("F = " << F);
    REQUIRE(r.path.completed);
    CHECK(r.tip_error_over_L <= 0.005);
  }
}
