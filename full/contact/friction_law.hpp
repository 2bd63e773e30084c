#pragma once
/// \file friction_law.hpp
/// Regularized Coulomb friction with a small reversible (elastic) tangential slip before sliding,
/// in return-mapping form. All vectors are 3D; the caller projects them onto the tangent plane of
/// the contact and transports the stored elastic slip to the current tangent plane.
///
/// Inputs: the trial elastic slip u [m] = previous elastic slip + tangential slip increment, the
/// normal force N >= 0 [N], the friction coefficient μ >= 0 [-], the tangential stiffness
/// kt > 0 [N/m]. With the trial force t = kt u and the slip direction û = u / |u|:
///
///   stick, |t| <= μ N:  T = kt u,        ∂T/∂u = kt I,                   ∂T/∂N = 0,    u_e = u
///   slip,  |t| >  μ N:  T = μ N û,       ∂T/∂u = (μ N / |u|)(I - û ûᵀ),  ∂T/∂N = μ û,  u_e = (μ N / kt) û
///
/// so |T| <= μ N always, T = kt u_e in both branches (the anchor of the elastic spring is dragged
/// along while sliding), and T is continuous across the stick/slip boundary kt |u| = μ N.
///
/// Zero capacity (μ N = 0): T = 0 and ∂T/∂u = 0 for every u (the stick branch is not used at u = 0,
/// where it would report kt I for a law that cannot transmit force); ∂T/∂N = μ û if |u| > 0, else 0.
///
/// Symmetry: ∂T/∂u is symmetric in both branches (at fixed N it is the Hessian of a convex
/// potential in u), but in slip the coupling ∂T/∂N = μ û, with N = f(g) depending on the gap,
/// adds a term μ f'(g) û ⊗ ∂g/∂x to the friction tangent that has no transposed counterpart in the
/// normal part (f does not depend on u): the assembled contact tangent is unsymmetric and needs an
/// unsymmetric solver (UMFPACK) when friction slides.
///
/// Example:
///   auto v = regularized_coulomb({2e-6, 0, 0}, 1.0, 0.3, 1e5);   // kt |u| = 0.2 <= μ N = 0.3: stick
///   // v.force = (0.2, 0, 0) N, v.sliding = false

#include <Eigen/Core>

namespace heddle::full {

struct FrictionLawValue {
  Eigen::Vector3d force;           ///< T, tangential friction force [N]
  Eigen::Matrix3d dforce_dslip;    ///< ∂T/∂u [N/m], symmetric
  Eigen::Vector3d dforce_dnormal;  ///< ∂T/∂N [-]
  Eigen::Vector3d elastic_slip;    ///< u_e [m], the new elastic slip to store; T = kt u_e
  bool sliding;                    ///< true in the slip branch (kt |u| > μ N)
};

/// The law above for trial elastic slip u = `trial_elastic_slip` [m], N = `normal_force` [N],
/// μ = `mu` and kt = `tangential_stiffness` [N/m]. Throws std::invalid_argument (naming the
/// argument) for non-finite inputs, μ < 0, kt <= 0 or N < 0.
FrictionLawValue regularized_coulomb(const Eigen::Vector3d& trial_elastic_slip, double normal_force,
                                     double mu, double tangential_stiffness);

/// The same law with the stick zone given as a length s [m] instead of a stiffness: kt = μ N / s,
/// so that a point sticks while |u| <= s whatever N is. In stick T = μ N u / s, ∂T/∂u = (μ N / s) I
/// and ∂T/∂N = μ u / s; the slip branch is the one above, with u_e = s û. The curvature of the
/// slip direction, μ N / |u|, is then at most μ N / s: with kt tied to the normal penalty the stick
/// zone is μ N / k, nanometres at the harness's loads, and Newton cycles on every turn of a slip.
/// Throws std::invalid_argument for non-finite inputs, μ < 0, s <= 0 or N < 0.
FrictionLawValue regularized_coulomb_slip_length(const Eigen::Vector3d& trial_elastic_slip,
                                                 double normal_force, double mu, double slip_length);

}  // namespace heddle::full
