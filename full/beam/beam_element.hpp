#pragma once
/// \file beam_element.hpp
/// The 3-node quadratic two-director beam element: energy, residual and tangent as pure functions.
///
/// Each node carries 9 DOFs (r, d1, d2). Position, directors and their arc-length derivatives are
/// interpolated with quadratic Lagrange shape functions on ξ ∈ [-1, 1] (nodes at -1, 0, +1) and the
/// energy is integrated with two Gauss points. Two points integrate the bending energy of the
/// quadratic element exactly and under-integrate transverse shear and axial strain, which removes
/// shear and membrane locking (verified by the slenderness sweep in tests/full). See docs/theory.md.
///
///     W_e = Σ_g J_g ½ (ε_g − ε⁰_g)ᵀ D (ε_g − ε⁰_g),    f_e = ∂W_e/∂x_e,    K_e = ∂f_e/∂x_e
///
/// where ε⁰_g are the strains of the reference configuration X_e (zero stress there, straight or
/// curved) and J_g = |dR/dξ| the reference arc-length Jacobian.
///
/// Example:
///   auto ref = beam_element_reference(X_e);
///   ElementVector f;  ElementMatrix K;
///   beam_element_residual_tangent(x_e, ref, D, f, &K);

#include <Eigen/Core>
#include <array>

#include "full/beam/director_strain.hpp"
#include "full/beam/section_law.hpp"

namespace heddle::full {

inline constexpr int kNodeDofs = 9;  ///< r (0..2), d1 (3..5), d2 (6..8)
inline constexpr int kElementNodes = 3;
inline constexpr int kElementDofs = kNodeDofs * kElementNodes;
inline constexpr int kGaussPoints = 2;

using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

/// What the element keeps of its reference configuration.
struct BeamElementReference {
  std::array<double, kGaussPoints> jacobian{};  ///< |dR/dξ| at each Gauss point [m]
  std::array<StrainVector, kGaussPoints> strain{};  ///< reference generalized strains ε⁰
};

/// Reference data from the element's reference DOFs X_e. Throws std::invalid_argument on a
/// degenerate element (zero reference length at a Gauss point).
BeamElementReference beam_element_reference(const ElementVector& X);

/// Point values (r', d1, d2, d1', d2') at Gauss point g.
PointValues beam_point_values(const ElementVector& x, const BeamElementReference& ref, int g);

/// Elastic energy of the element [J].
double beam_element_energy(const ElementVector& x, const BeamElementReference& ref, const SectionStiffness& D);

/// Stress resultants at the two Gauss points.
using GaussStresses = std::array<StrainVector, kGaussPoints>;

/// Internal force f = ∂W/∂x and, when K is not null, the tangent K = ∂²W/∂x² (symmetric).
///
/// With `iteration_stress` given, the geometric part of K uses those stresses instead of σ(x): the
/// mixed-integration-point (MIP) Newton of Magisano, Leonetti & Garcea (2017), see
/// beam_linearized_stresses. f is always the displacement-based ∂W/∂x, so the converged solution
/// does not change; only the iterations do.
void beam_element_residual_tangent(const ElementVector& x, const BeamElementReference& ref,
                                   const SectionStiffness& D, ElementVector& f, ElementMatrix* K,
                                   const GaussStresses* iteration_stress = nullptr);

/// The MIP stress update after a Newton correction dx from x: σ_g = D (ε_g(x) − ε⁰_g + B_g(x) dx),
/// the stress of the linearized strain, not of the updated configuration.
GaussStresses beam_linearized_stresses(const ElementVector& x, const ElementVector& dx,
                                       const BeamElementReference& ref, const SectionStiffness& D);

/// Stress resultants σ = D (ε − ε⁰) at Gauss point g (for output and checks).
StrainVector beam_stress_resultants(const ElementVector& x, const BeamElementReference& ref,
                                    const SectionStiffness& D, int g);

}  // namespace heddle::full
