#pragma once
/// \file elastica.hpp
/// Closed-form references for the beam verification cases (docs/verification.md).
///
/// Cantilever with a dead tip load P perpendicular to its undeformed axis (Mattiasson 1981): the
/// inextensible, unshearable elastica θ'' = −K cos θ on s ∈ [0, 1], K = P L²/(E I), θ(0) = 0,
/// θ'(1) = 0. With the tip slope φ, k² = (1 + sin φ)/2 and 1 + sin θ = 2k² sin²ψ,
///
///     √K = ∫_{ψ0}^{π/2} dψ / √(1 − k² sin²ψ),            sin ψ0 = 1/(√2 k)
///     w/L = (1/√K) ∫_{ψ0}^{π/2} (2k² sin²ψ − 1) / √(1 − k² sin²ψ) dψ
///     x_tip/L = √(2 sin φ / K),   u/L = 1 − x_tip/L
///
/// solved for k by bisection. The integrals are incomplete elliptic integrals, F and F − 2E, evaluated
/// with Carlson's symmetric forms R_F and R_D (DLMF §19.25, §19.36) to round-off.
///
/// Roll-up by an end moment M = F 2π E I / L: the axis is a circle of radius E I / M, the tip at
/// x/L = sin(2πF)/(2πF), y/L = (1 − cos(2πF))/(2πF).

namespace heddle::full {

struct ElasticaTip {
  double w_over_L;      ///< transverse tip deflection / L
  double u_over_L;      ///< axial tip shortening / L
  double rotation_rad;  ///< tip slope φ [rad]
};

/// Largest K for the reference: beyond it the modulus k is within ~1e-6 of 1 and double precision
/// no longer resolves the tip slope.
inline constexpr double kMaxElasticaLoad = 200;

/// Tip of the inextensible cantilever elastica under a dead tip load. Throws std::invalid_argument
/// unless 0 < K <= kMaxElasticaLoad.
ElasticaTip cantilever_elastica(double K);

struct RollupTip {
  double x_over_L;
  double y_over_L;
};

/// Tip of a beam rolled up by an end moment F 2π EI/L (F = 1 closes the circle). F > 0.
RollupTip rollup_circle(double fraction);

}  // namespace heddle::full
