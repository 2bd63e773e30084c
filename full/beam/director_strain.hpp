#pragma once
/// \file director_strain.hpp
/// Generalized Green-Lagrange strains of the two-director beam at one point of the axis.
///
/// With x = r + ξ1 d1 + ξ2 d2 and the convected base g1 = d1, g2 = d2, g3 = r' + ξ1 d1' + ξ2 d2',
/// E_ij = (g_i·g_j − G_i·G_j)/2 is a polynomial in (ξ1, ξ2). Its 15 coefficients, the generalized
/// strains, are each c (v_a·v_b) for a pair of the five point vectors
///
///     v = (r', d1, d2, d1', d2')      (' = d/ds, s the reference arc length)
///
/// minus the same expression in the reference configuration:
///
///     0 E11 = ½ d1·d1     1 E22 = ½ d2·d2      2 E33  = ½ r'·r'    3 E12 = ½ d1·d2
///     4 E13 = ½ d1·r'     5 E23 = ½ d2·r'                                      (section constant)
///     6 E33 = r'·d1'      7 E13 = ½ d1·d1'     8 E23 = ½ d2·d1'                (times ξ1)
///     9 E33 = r'·d2'     10 E13 = ½ d1·d2'    11 E23 = ½ d2·d2'                (times ξ2)
///    12 E33 = ½ d1'·d1'  13 E33 = d1'·d2'     14 E33 = ½ d2'·d2'     (times ξ1², ξ1ξ2, ξ2²)
///
/// Every strain is a quadratic form of the point vectors, so its gradient is linear and its Hessian
/// constant (a multiple of the 3x3 identity per pair of point vectors). See docs/theory.md §2.

#include <Eigen/Core>
#include <array>

namespace heddle::full {

inline constexpr int kPointVectors = 5;             ///< r', d1, d2, d1', d2'
inline constexpr int kPointDofs = 3 * kPointVectors;  ///< 15
inline constexpr int kStrains = 15;

using PointValues = Eigen::Matrix<double, kPointDofs, 1>;  ///< (r', d1, d2, d1', d2') stacked
using StrainVector = Eigen::Matrix<double, kStrains, 1>;
using StrainJacobian = Eigen::Matrix<double, kStrains, kPointDofs>;
using PointMatrix = Eigen::Matrix<double, kPointDofs, kPointDofs>;

/// Generalized strain m is coefficient * (v[a] · v[b]).
struct StrainTerm {
  int a;
  int b;
  double coefficient;
};

inline constexpr std::array<StrainTerm, kStrains> kStrainTerms = {{
    {1, 1, 0.5}, {2, 2, 0.5}, {0, 0, 0.5}, {1, 2, 0.5}, {1, 0, 0.5}, {2, 0, 0.5},  // constant
    {0, 3, 1.0}, {1, 3, 0.5}, {2, 3, 0.5},                                          // ξ1
    {0, 4, 1.0}, {1, 4, 0.5}, {2, 4, 0.5},                                          // ξ2
    {3, 3, 0.5}, {3, 4, 1.0}, {4, 4, 0.5},                                          // ξ1², ξ1ξ2, ξ2²
}};

/// Generalized strains of the point values v, without the reference subtracted.
StrainVector director_strain(const PointValues& v);

/// ∂ε/∂v, the 15 x 15 strain Jacobian.
StrainJacobian director_strain_jacobian(const PointValues& v);

/// Σ_m σ_m ∂²ε_m/∂v², the geometric part of the tangent for stress resultants σ.
PointMatrix director_strain_hessian_contraction(const StrainVector& sigma);

}  // namespace heddle::full
