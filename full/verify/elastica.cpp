#include "full/verify/elastica.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace heddle::full {

namespace {

// Carlson's symmetric elliptic integrals by the duplication theorem (DLMF 19.36.1, 19.36.2).
// Each duplication divides the distance of (x, y, z) from their mean by 4; 40 of them leave a
// remainder far below the truncation error of the 5th-order series.
double carlson_rf(double x, double y, double z) {
  for (int i = 0; i < 40; ++i) {
    const double l = std::sqrt(x * y) + std::sqrt(y * z) + std::sqrt(z * x);
    x = 0.25 * (x + l), y = 0.25 * (y + l), z = 0.25 * (z + l);
  }
  const double A = (x + y + z) / 3, X = 1 - x / A, Y = 1 - y / A, Z = -(X + Y);
  const double E2 = X * Y - Z * Z, E3 = X * Y * Z;
  return (1 - E2 / 10 + E3 / 14 + E2 * E2 / 24 - 3 * E2 * E3 / 44) / std::sqrt(A);
}

double carlson_rd(double x, double y, double z) {
  double sum = 0, fac = 1;
  for (int i = 0; i < 40; ++i) {
    const double l = std::sqrt(x * y) + std::sqrt(y * z) + std::sqrt(z * x);
    sum += fac / (std::sqrt(z) * (z + l));
    fac *= 0.25;
    x = 0.25 * (x + l), y = 0.25 * (y + l), z = 0.25 * (z + l);
  }
  const double A = (x + y + 3 * z) / 5, X = 1 - x / A, Y = 1 - y / A, Z = -(X + Y) / 3;
  const double E2 = X * Y - 6 * Z * Z, E3 = (3 * X * Y - 8 * Z * Z) * Z, E4 = 3 * (X * Y - Z * Z) * Z * Z,
               E5 = X * Y * Z * Z * Z;
  return 3 * sum +
         fac * (1 - 3 * E2 / 14 + E3 / 6 + 9 * E2 * E2 / 88 - 3 * E4 / 22 - 9 * E2 * E3 / 52 + 3 * E5 / 26) /
             (A * std::sqrt(A));
}

// Incomplete integrals of the first and second kind, F(φ, k) and E(φ, k), 0 <= φ <= π/2.
struct Incomplete {
  double F, E;
};
Incomplete elliptic(double phi, double k) {
  const double s = std::sin(phi), c = std::cos(phi), d = 1 - k * k * s * s;
  const double rf = carlson_rf(c * c, d, 1);
  return {s * rf, s * rf - k * k * s * s * s * carlson_rd(c * c, d, 1) / 3};
}

// Over [ψ0, π/2]: ∫ dψ/Δ = F, and ∫ (2k² sin²ψ − 1)/Δ dψ = F − 2E (since k² sin²ψ/Δ = 1/Δ − Δ).
struct Span {
  double length_integral, w_integral;
};
Span span(double k) {
  const double psi0 = std::asin(std::min(1.0, 1 / (std::sqrt(2.0) * k)));
  const Incomplete hi = elliptic(std::numbers::pi / 2, k), lo = elliptic(psi0, k);
  return {hi.F - lo.F, (hi.F - 2 * hi.E) - (lo.F - 2 * lo.E)};
}

}  // namespace

ElasticaTip cantilever_elastica(double K) {
  if (!(K > 0) || K > kMaxElasticaLoad)
    throw std::invalid_argument("cantilever_elastica: need 0 < K <= " + std::to_string(kMaxElasticaLoad));
  const double target = std::sqrt(K);
  double lo = 1 / std::sqrt(2.0), hi = 1.0;  // the length integral grows from 0 to ∞ over (1/√2, 1)
  for (int it = 0; it < 100 && hi - lo > 1e-16; ++it) {
    const double k = 0.5 * (lo + hi);
    (span(k).length_integral < target ? lo : hi) = k;
  }
  const double k = 0.5 * (lo + hi);
  const double sin_phi = 2 * k * k - 1;
  return {span(k).w_integral / target, 1 - std::sqrt(2 * sin_phi / K), std::asin(sin_phi)};
}

RollupTip rollup_circle(double fraction) {
  if (!(fraction > 0)) throw std::invalid_argument("rollup_circle: need F > 0");
  const double a = 2 * std::numbers::pi * fraction;
  return {std::sin(a) / a, (1 - std::cos(a)) / a};
}

}  // namespace heddle::full
