// Section moments (full/beam/section.hpp) against numerical quadrature over the ellipse.

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "full/beam/section.hpp"

using heddle::full::SectionMoments;

namespace {
// ∫ ξ1^p ξ2^q over the ellipse by a polar midpoint rule (independent of the closed forms).
double moment(double a, double b, int p, int q) {
  const int nr = 400, nt = 400;
  double s = 0;
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      const double r = (i + 0.5) / nr, t = 2 * M_PI * (j + 0.5) / nt;
      const double x = a * r * std::cos(t), y = b * r * std::sin(t);
      s += std::pow(x, p) * std::pow(y, q) * a * b * r / nr * (2 * M_PI / nt);
    }
  return s;
}
}  // namespace

TEST_CASE("ellipse moments match quadrature", "[full][section]") {
  const double a = 1.3, b = 0.7;
  const SectionMoments s = SectionMoments::ellipse(a, b);
  CHECK(s.area == Approx(moment(a, b, 0, 0)).epsilon(1e-4));
  CHECK(s.I1 == Approx(moment(a, b, 2, 0)).epsilon(1e-4));
  CHECK(s.I2 == Approx(moment(a, b, 0, 2)).epsilon(1e-4));
  CHECK(s.J11 == Approx(moment(a, b, 4, 0)).epsilon(1e-4));
  CHECK(s.J22 == Approx(moment(a, b, 0, 4)).epsilon(1e-4));
  CHECK(s.J12 == Approx(moment(a, b, 2, 2)).epsilon(1e-4));
}

TEST_CASE("circle is the equal-axes ellipse and bad sizes are rejected", "[full][section]") {
  const SectionMoments c = SectionMoments::circle(0.5);
  CHECK(c.I1 == Approx(M_PI * std::pow(0.5, 4) / 4));
  CHECK(c.polar() == Approx(M_PI * std::pow(0.5, 4) / 2));
  CHECK_THROWS_AS(SectionMoments::ellipse(0, 1), std::invalid_argument);
  CHECK_THROWS_AS(SectionMoments::circle(-1), std::invalid_argument);
}
