// Closed-form references (full/verify/elastica.hpp): Mattiasson's published table and an
// independent shooting integration of the elastica.

#include <catch2/catch.hpp>
#include <cmath>

#include "full/verify/elastica.hpp"

using namespace heddle::full;

namespace {
// θ'' = −K cos θ, θ(0) = 0, θ'(1) = 0 by RK4 shooting on θ'(0) (bisection), independent of the
// elliptic-integral route. Returns (w/L, u/L, θ(1)).
ElasticaTip shoot(double K) {
  auto integrate = [K](double c, double* w, double* x, double* tip) {
    const int n = 20000;
    const double h = 1.0 / n;
    double th = 0, om = c, ww = 0, xx = 0;
    auto f = [K](double t, double o, double& dt, double& dom, double& dw, double& dx) {
      dt = o, dom = -K * std::cos(t), dw = std::sin(t), dx = std::cos(t);
    };
    for (int i = 0; i < n; ++i) {
      double k1[4], k2[4], k3[4], k4[4];
      f(th, om, k1[0], k1[1], k1[2], k1[3]);
      f(th + 0.5 * h * k1[0], om + 0.5 * h * k1[1], k2[0], k2[1], k2[2], k2[3]);
      f(th + 0.5 * h * k2[0], om + 0.5 * h * k2[1], k3[0], k3[1], k3[2], k3[3]);
      f(th + h * k3[0], om + h * k3[1], k4[0], k4[1], k4[2], k4[3]);
      th += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
      om += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
      ww += h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
      xx += h / 6 * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]);
    }
    if (w) *w = ww, *x = xx, *tip = th;
    return om;  // θ'(1)
  };
  double lo = 0, hi = std::sqrt(2 * K) + 1e-9;  // θ'(0) = √(2K sin φ) <= √(2K)
  for (int it = 0; it < 60; ++it) {
    const double c = 0.5 * (lo + hi);
    (integrate(c, nullptr, nullptr, nullptr) < 0 ? lo : hi) = c;
  }
  double w, x, tip;
  integrate(0.5 * (lo + hi), &w, &x, &tip);
  return {w, 1 - x, tip};
}
}  // namespace

TEST_CASE("elastica reference reproduces Mattiasson's table", "[full][elastica]") {
  // Mattiasson, Int. J. Numer. Meth. Engng 17 (1981) 145-153, as quoted in docs/verification.md.
  const ElasticaTip k1 = cantilever_elastica(1);
  CHECK(k1.w_over_L == Approx(0.30172).margin(6e-6));
  CHECK(k1.u_over_L == Approx(0.05643).margin(6e-6));
  CHECK(k1.rotation_rad == Approx(0.46135).margin(6e-6));
  const ElasticaTip k10 = cantilever_elastica(10);
  CHECK(k10.w_over_L == Approx(0.81061).margin(6e-6));
  CHECK(k10.u_over_L == Approx(0.55500).margin(6e-6));
  CHECK(k10.rotation_rad == Approx(1.43029).margin(6e-6));
}

TEST_CASE("elastica reference agrees with a shooting integration", "[full][elastica]") {
  // (The simple shooting bracket is reliable over the verification range K <= 20.)
  for (double K : {0.3, 2.7, 7.3, 19.0}) {
    const ElasticaTip a = cantilever_elastica(K), b = shoot(K);
    INFO("K = " << K);
    CHECK(a.w_over_L == Approx(b.w_over_L).margin(1e-7));
    CHECK(a.u_over_L == Approx(b.u_over_L).margin(1e-7));
    CHECK(a.rotation_rad == Approx(b.rotation_rad).margin(1e-7));
  }
}

TEST_CASE("roll-up closed form closes the circle at F = 1", "[full][elastica]") {
  const RollupTip t = rollup_circle(1);
  CHECK(std::abs(t.x_over_L) < 1e-15);
  CHECK(std::abs(t.y_over_L) < 1e-15);
  CHECK(rollup_circle(0.5).y_over_L == Approx(2 / M_PI));
  CHECK_THROWS(cantilever_elastica(0));
  CHECK_THROWS(cantilever_elastica(kMaxElasticaLoad * 2));
}
