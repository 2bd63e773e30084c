#pragma once
/// \file normal_law.hpp
/// Regularized penalty law for the normal contact force between two beam surfaces, as a scalar
/// function of the gap g [m] (g > 0 open, g < 0 penetration), the penalty k [N/m] and the
/// regularization depth g0 [m] > 0:
///
///     f(g) = 0                     for g >= 0          (open)
///     f(g) = k g² / (2 g0)         for -g0 < g < 0      (regularized, quadratic)
///     f(g) = -k (g + g0/2)         for g <= -g0         (linear penalty, shifted)
///
/// f >= 0 is the magnitude of the compressive force; f and f' = df/dg are continuous at 0 and at
/// -g0 (f is C¹), so Newton's method does not chatter when a contact opens or closes.
///
/// Sign convention: the contact energy is W = Π(g) = ∫_g^0 f(s) ds >= 0, hence dW/dg = -f(g):
///
///     Π(g) = 0                                  for g >= 0
///     Π(g) = -k g³ / (6 g0)                     for -g0 < g < 0
///     Π(g) = k (g + g0/2)² / 2 + k g0² / 24     for g <= -g0
///
/// Example:
///   auto v = regularized_penalty(-2e-6, 1e4, 1e-6);   // linear branch
///   // v.force = 1.5e-2 N, v.dforce_dgap = -1e4 N/m, v.energy = 7/6 · 1e4 · 1e-12 J

namespace heddle::full {

struct NormalLawValue {
  double energy;       ///< Π(g) = ∫_g^0 f(s) ds >= 0 [J]; dΠ/dg = -force
  double force;        ///< f(g) >= 0, compressive force magnitude [N]
  double dforce_dgap;  ///< f'(g) = df/dg <= 0 [N/m]: 0, k g / g0 or -k by branch
};

/// The regularized penalty law above at gap `gap` [m] with penalty k = `penalty` [N/m] and
/// regularization depth g0 = `regularization` [m]. Throws std::invalid_argument (naming the
/// argument) unless penalty > 0, regularization > 0 and all arguments are finite.
NormalLawValue regularized_penalty(double gap, double penalty, double regularization);

/// The penalty k [N/m] for which a compressive force `force` [N] > 0 produces exactly the
/// penetration p = `allowed_penetration` [m] > 0 (gap g = -p) with regularization g0 [m] > 0:
///
///     k = 2 g0 f / p²          if p <= g0   (quadratic branch)
///     k = f / (p - g0/2)       if p > g0    (linear branch)
///
/// Used to adapt k per proximity zone, from the largest contact force of the zone, so that the
/// largest penetration stays under a chosen fraction of the beam radius. Throws
/// std::invalid_argument (naming the argument) unless all three are finite and > 0.
double penalty_for_penetration(double force, double allowed_penetration, double regularization);

}  // namespace heddle::full
