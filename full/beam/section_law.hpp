#pragma once
/// \file section_law.hpp
/// Saint Venant-Kirchhoff law integrated exactly over the section, as a 15 x 15 matrix acting on the
/// generalized strains of director_strain.hpp: the section energy per unit reference length is
///
///     w = ½ εᵀ D ε,     stress resultants σ = D ε.
///
/// Blocks of D (see docs/theory.md §3):
///   - section constant strains: A C, with C the isotropic 3D law (λ, μ);
///   - strains linear in ξα: I_α diag(E, 4μ, 4μ) on (E33, E13, E23). The in-plane strains E11, E22,
///     E12 cannot vary across the section in this kinematics, which would lock bending at λ + 2μ
///     (Poisson locking). An enhanced in-plane strain linear in ξ, condensed exactly, removes it: the
///     bending modulus becomes Young's modulus E;
///   - strains quadratic in ξ (E33 only) and their coupling with the constant block, from the fourth
///     and second moments with the full 3D law.
///
/// Multifilament yarns: `bending_factor` scales every ξ-dependent E33 term (EI_eff = f_b E I) and
/// `torsion_factor` every ξ-dependent shear term (GJ_eff = f_t μ (I1 + I2)), leaving the axial, shear
/// and section stiffness untouched. Both in (0, 1]; D stays positive definite.
///
/// Example:
///   BeamMaterial steel{.young = 210e9, .poisson = 0.3};
///   auto D = section_stiffness(steel, SectionMoments::circle(0.2e-3));

#include <Eigen/Core>

#include "full/beam/director_strain.hpp"
#include "full/beam/section.hpp"

namespace heddle::full {

struct BeamMaterial {
  double young = 0;           ///< E [Pa]
  double poisson = 0;         ///< ν [-], in [0, 0.5)
  double bending_factor = 1;  ///< f_b in (0, 1]: scales the bending stiffness
  double torsion_factor = 1;  ///< f_t in (0, 1]: scales the torsion stiffness

  double lame_lambda() const { return young * poisson / ((1 + poisson) * (1 - 2 * poisson)); }
  double shear_modulus() const { return young / (2 * (1 + poisson)); }
};

using SectionStiffness = Eigen::Matrix<double, kStrains, kStrains>;

/// D for the material on the section. Throws std::invalid_argument on a non-physical material.
SectionStiffness section_stiffness(const BeamMaterial& material, const SectionMoments& section);

/// Equivalent bending stiffnesses f_b E I1, f_b E I2 and torsion stiffness f_t μ (I1 + I2) [N m²].
struct EquivalentStiffness {
  double EA, EI1, EI2, GJ;
};
EquivalentStiffness equivalent_stiffness(const BeamMaterial& material, const SectionMoments& section);

}  // namespace heddle::full
