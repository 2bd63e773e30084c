#include "full/contact/normal_law.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace heddle::full {

namespace {
void require(bool ok, const char* function, const char* what) {
  if (!ok) throw std::invalid_argument(std::string(function) + ": " + what);
}
}  // namespace

NormalLawValue regularized_penalty(double gap, double penalty, double regularization) {
  constexpr const char* fn = "regularized_penalty";
  require(std::isfinite(gap), fn, "gap must be finite");
  require(std::isfinite(penalty) && penalty > 0, fn, "penalty must be finite and > 0");
  require(std::isfinite(regularization) && regularization > 0, fn, "regularization must be finite and > 0");

  const double k = penalty;
  const double g0 = regularization;
  if (gap >= 0) return {.energy = 0, .force = 0, .dforce_dgap = 0};
  if (gap > -g0) {
    return {.energy = -k * gap * gap * gap / (6 * g0),
            .force = k * gap * gap / (2 * g0),
            .dforce_dgap = k * gap / g0};
  }
  const double s = gap + 0.5 * g0;
  return {.energy = 0.5 * k * s * s + k * g0 * g0 / 24, .force = -k * s, .dforce_dgap = -k};
}

double penalty_for_penetration(double force, double allowed_penetration, double regularization) {
  constexpr const char* fn = "penalty_for_penetration";
  require(std::isfinite(force) && force > 0, fn, "force must be finite and > 0");
  require(std::isfinite(allowed_penetration) && allowed_penetration > 0, fn,
          "allowed_penetration must be finite and > 0");
  require(std::isfinite(regularization) && regularization > 0, fn, "regularization must be finite and > 0");

  const double p = allowed_penetration;
  const double g0 = regularization;
  if (p <= g0) return 2 * g0 * force / (p * p);
  return force / (p - 0.5 * g0);
}

}  // namespace heddle::full
