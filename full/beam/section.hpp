#pragma once
/// \file section.hpp
/// Cross-section moments of a beam section, exact for circles and ellipses.
///
/// The director kinematics x = r + ξ1 d1 + ξ2 d2 makes the Green-Lagrange strain a polynomial of
/// degree <= 2 in (ξ1, ξ2), so the Saint Venant-Kirchhoff energy density is of degree <= 4 and its
/// section integral needs only the moments ∫ ξ1^a ξ2^b dA with a + b <= 4. For sections symmetric in
/// ξ1 and ξ2 all odd moments vanish; the even ones are stored here.
///
/// Example:
///   auto s = SectionMoments::circle(0.5e-3);   // a 1 mm diameter wire
///   double I = s.I1;                            // π R⁴ / 4

namespace heddle::full {

struct SectionMoments {
  double area = 0;  ///< A = ∫ dA [m²]
  double I1 = 0;    ///< ∫ ξ1² dA [m⁴] (bending about d2, ξ1 along d1)
  double I2 = 0;    ///< ∫ ξ2² dA [m⁴]
  double J11 = 0;   ///< ∫ ξ1⁴ dA [m⁶]
  double J22 = 0;   ///< ∫ ξ2⁴ dA [m⁶]
  double J12 = 0;   ///< ∫ ξ1² ξ2² dA [m⁶]
  double a = 0;     ///< semi-axis along d1 [m] (the radius for a circle)
  double b = 0;     ///< semi-axis along d2 [m]

  /// Ellipse of semi-axes a (along d1) and b (along d2): A = πab, I1 = πa³b/4, J11 = πa⁵b/8,
  /// J12 = πa³b³/24. Throws std::invalid_argument unless a > 0 and b > 0.
  static SectionMoments ellipse(double a, double b);
  /// Circle of radius R: the ellipse with a = b = R.
  static SectionMoments circle(double radius) { return ellipse(radius, radius); }

  /// Polar moment I1 + I2 [m⁴]; the torsion constant of the director kinematics (no warping).
  double polar() const { return I1 + I2; }
  /// The larger semi-axis, the radius used for contact envelopes [m].
  double outer_radius() const { return a > b ? a : b; }
};

}  // namespace heddle::full
