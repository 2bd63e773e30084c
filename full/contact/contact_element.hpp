#pragma once
/// \file contact_element.hpp
/// A contact element: two material particles on the surfaces of beams A and B, a unit normal n from A
/// to B, and the normal and frictional forces between them (seed §2.2-2.3, docs/theory.md §6).
///
/// Each particle is x_P = Σ_i N_i(ξ) (r_i + a1 d1_i + a2 d2_i) over the 3 nodes of its element, with
/// section coordinates (a1, a2) on the section boundary. While the element lives (one Newton
/// iteration: the contact set is regenerated at every iteration), n and the particles are fixed, so
///
///     gap g = n · (x_B − x_A),        slip Δs = P_n [(x_B − x_A) − (x_B − x_A)|step start]
///
/// are linear in the 54 DOFs of the two elements: ∂g/∂q = nᵀ C, ∂Δs/∂q = P_n C with C = ∂(x_B − x_A)/∂q
/// a scalar per node vector times I3. With N = f_N(g) (normal_law.hpp) and T from the regularized
/// Coulomb law (friction_law.hpp) on the trial elastic slip u = u_hist + Δs,
///
///     r = −N ∂g/∂q + (∂Δs/∂q)ᵀ T
///     K = −f_N'(g) ∂gᵀ∂g + (∂Δs/∂q)ᵀ [∂T/∂u ∂Δs/∂q + ∂T/∂N f_N'(g) ∂g/∂q]
///
/// The last term makes K unsymmetric when μ > 0 (UMFPACK); without friction K is symmetric.

#include <Eigen/Core>
#include <array>

namespace heddle::full {

inline constexpr int kContactNodes = 6;
inline constexpr int kContactDofs = 9 * kContactNodes;
using ContactVector = Eigen::Matrix<double, kContactDofs, 1>;
using ContactMatrix = Eigen::Matrix<double, kContactDofs, kContactDofs>;

/// A material particle of a beam surface: element, axis coordinate ξ ∈ [-1, 1], section coordinates.
struct SurfaceParticle {
  int element = 0;
  double xi = 0;
  Eigen::Vector2d section = Eigen::Vector2d::Zero();  ///< (a1, a2) [m], along d1 and d2
};

/// The linear map q -> x_B − x_A of an element pair: per node (A's three, then B's), the weights of
/// r, d1 and d2 (negative for A).
struct ContactMap {
  std::array<int, kContactNodes> nodes{};
  Eigen::Matrix<double, kContactNodes, 3> weight = Eigen::Matrix<double, kContactNodes, 3>::Zero();

  /// The axis points p_A(ξa), p_B(ξb) for the closest-point normal: per node, the weights of r in
  /// p_B − p_A and their first and second derivatives in the element coordinate of its side
  /// (negative for A). With `axis_normal`, the normal gap is g = |p_B − p_A| − radius_sum, n follows
  /// p_B − p_A, and the tangent carries its rotation, with ξa (when free_a) and ξb (when free_b)
  /// staying at the closest point (docs/theory.md §6.5). Friction keeps the particles and fixed n.
  Eigen::Matrix<double, kContactNodes, 3> axis = Eigen::Matrix<double, kContactNodes, 3>::Zero();
  bool axis_normal = false;
  bool free_a = false, free_b = false;
  double radius_sum = 0;
  double side = 1;            ///< −1 when B has passed through A: g = −|p_B − p_A| − radius_sum
  double xi_a = 0, xi_b = 0;  ///< element coordinates of the axis points at detection (the free ones
                              ///< are re-found at the closest point at every evaluation)
  /// How far the re-found coordinates may go: past an element end shared with a neighbour (the
  /// closest point then moves smoothly over the node until the next regeneration finds its
  /// element), never past a beam's end.
  double xi_min_a = -1, xi_max_a = 1, xi_min_b = -1, xi_max_b = 1;

  /// x_B − x_A for the 54 gathered DOFs.
  Eigen::Vector3d relative_position(const ContactVector& q) const;
  /// ∂(v · (x_B − x_A))/∂q for a fixed vector v.
  ContactVector directional_gradient(const Eigen::Vector3d& v) const;
};

/// The map for particle a on the element with nodes `nodes_a` and particle b on `nodes_b`.
ContactMap contact_map(const std::array<int, 3>& nodes_a, const SurfaceParticle& a,
                       const std::array<int, 3>& nodes_b, const SurfaceParticle& b);

/// The same with the closest-point axis normal: ξ of A free for a crossing (both closest points
/// move), fixed for a sample of a wrap (only B's projection moves).
ContactMap contact_map_axis(const std::array<int, 3>& nodes_a, const SurfaceParticle& a,
                            const std::array<int, 3>& nodes_b, const SurfaceParticle& b, double radius_sum,
                            bool crossing, bool flipped = false);

struct ContactLaws {
  double penalty = 0;               ///< k [N/m]
  double regularization = 0;        ///< g0 [m]
  double friction = 0;              ///< μ
  double tangential_stiffness = 0;  ///< k_t [N/m]
  double slip_length = 0;           ///< stick zone [m]; > 0: used instead of k_t (friction_law.hpp)
  /// In slip, K uses the secant μ N / |u| along the slip direction too, where the law's own tangent
  /// is zero (the residual is unchanged: converged states are exact). See ContactSettings.
  bool secant_slip_tangent = false;
};

struct ContactResponse {
  double gap = 0;                                            ///< g [m]
  double normal_force = 0;                                   ///< N >= 0 [N]
  Eigen::Vector3d friction_force = Eigen::Vector3d::Zero();  ///< T, acting on B as −T [N]
  Eigen::Vector3d elastic_slip = Eigen::Vector3d::Zero();    ///< to keep as history if the step converges
  bool sliding = false;
};

/// Residual (and tangent when K is not null) of one contact element at DOFs q (54, gathered through
/// map.nodes), with q_start the same DOFs at the start of the step and u_hist the elastic slip
/// carried from the last converged step (already in the tangent plane of n). An open contact
/// (normal_force <= 0 in the response) contributes nothing: r is zero and K is not written (the
/// caller skips it; zeroing the 54 x 54 matrix of every open contact was 1.5 % of a column run).
ContactResponse contact_residual_tangent(const ContactMap& map, const Eigen::Vector3d& normal,
                                         const ContactVector& q, const ContactVector& q_start,
                                         const Eigen::Vector3d& history_slip, const ContactLaws& laws,
                                         ContactVector& r, ContactMatrix* K);

}  // namespace heddle::full
