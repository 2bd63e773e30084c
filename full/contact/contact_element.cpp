#include "full/contact/contact_element.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "full/contact/friction_law.hpp"
#include "full/contact/normal_law.hpp"

namespace heddle::full {

namespace {
void quadratic_shape(double xi, double N[3]) {
  N[0] = 0.5 * xi * (xi - 1);
  N[1] = 1 - xi * xi;
  N[2] = 0.5 * xi * (xi + 1);
}
}  // namespace

Eigen::Vector3d ContactMap::relative_position(const ContactVector& q) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int n = 0; n < kContactNodes; ++n)
    for (int c = 0; c < 3; ++c)
      d += weight(n, c) * q.segment<3>(9 * n + 3 * c);
  return d;
}

ContactVector ContactMap::directional_gradient(const Eigen::Vector3d& v) const {
  ContactVector g;
  for (int n = 0; n < kContactNodes; ++n)
    for (int c = 0; c < 3; ++c)
      g.segment<3>(9 * n + 3 * c) = weight(n, c) * v;
  return g;
}

ContactMap contact_map(const std::array<int, 3>& nodes_a, const SurfaceParticle& a,
                       const std::array<int, 3>& nodes_b, const SurfaceParticle& b) {
  ContactMap m;
  double Na[3], Nb[3];
  quadratic_shape(a.xi, Na);
  quadratic_shape(b.xi, Nb);
  for (int i = 0; i < 3; ++i) {
    m.nodes[i] = nodes_a[i];
    m.nodes[3 + i] = nodes_b[i];
    m.weight.row(i) << -Na[i], -Na[i] * a.section[0], -Na[i] * a.section[1];
    m.weight.row(3 + i) << Nb[i], Nb[i] * b.section[0], Nb[i] * b.section[1];
  }
  return m;
}

namespace {
// N(ξ) = (ξ(ξ−1)/2, 1−ξ², ξ(ξ+1)/2), N' = (ξ−1/2, −2ξ, ξ+1/2), N'' = (1, −2, 1); A's rows negative.
void fill_axis_weights(ContactMap& m, double xi_a, double xi_b) {
  auto fill = [&m](int row0, double xi, double sign) {
    double N[3];
    quadratic_shape(xi, N);
    const double dN[3] = {xi - 0.5, -2 * xi, xi + 0.5}, ddN[3] = {1, -2, 1};
    for (int i = 0; i < 3; ++i)
      m.axis.row(row0 + i) << sign * N[i], sign * dN[i], sign * ddN[i];
  };
  fill(0, xi_a, -1);
  fill(3, xi_b, 1);
}
}  // namespace

ContactMap contact_map_axis(const std::array<int, 3>& nodes_a, const SurfaceParticle& a,
                            const std::array<int, 3>& nodes_b, const SurfaceParticle& b, double radius_sum,
                            bool crossing, bool flipped) {
  ContactMap m = contact_map(nodes_a, a, nodes_b, b);
  m.xi_a = a.xi, m.xi_b = b.xi;
  fill_axis_weights(m, a.xi, b.xi);
  m.axis_normal = true;
  m.free_a = crossing;
  m.free_b = true;
  m.radius_sum = radius_sum;
  m.side = flipped ? -1 : 1;
  return m;
}

namespace {

/// Gap, gradient and Hessian (on the 18 position DOFs: node i's r at 3 i) of the axis distance with
/// the free element coordinates at the closest point:
///     d²g/dq² = f_qq − f_qξ f_ξξ⁻¹ f_ξq,   f(q, ξ) = |u|, u = p_B(ξb) − p_A(ξa).
struct AxisGap {
  double gap = 0;
  Eigen::Vector3d normal;
  Eigen::Matrix<double, 18, 1> grad;
  Eigen::Matrix<double, 18, 18> hess;
};

AxisGap axis_gap(const ContactMap& map, const ContactVector& q, const Eigen::Vector3d& fallback,
                 bool with_hessian) {
  AxisGap out;
  // Re-find the free coordinates at the closest pair (Newton on f_ξ = 0 from the detected ones), so
  // that the residual is the one the tangent linearizes. A coordinate that reaches its element's end
  // stays there and is then held.
  ContactMap m = map;
  double xa = map.xi_a, xb = map.xi_b;
  bool hold_a = !map.free_a, hold_b = !map.free_b;
  for (int it = 0; it < 8; ++it) {
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), ua = Eigen::Vector3d::Zero(), ub = Eigen::Vector3d::Zero();
    Eigen::Vector3d uaa = Eigen::Vector3d::Zero(), ubb = Eigen::Vector3d::Zero();
    for (int i = 0; i < kContactNodes; ++i) {
      const Eigen::Vector3d r = q.segment<3>(9 * i);
      u += m.axis(i, 0) * r;
      (i < 3 ? ua : ub) += m.axis(i, 1) * r;
      (i < 3 ? uaa : ubb) += m.axis(i, 2) * r;
    }
    // Stationarity of |u|²/2.
    const double ga = hold_a ? 0 : u.dot(ua), gb = hold_b ? 0 : u.dot(ub);
    if (std::abs(ga) + std::abs(gb) <= 1e-14 * u.squaredNorm()) break;
    double da = 0, db = 0;
    if (!hold_a && !hold_b) {
      Eigen::Matrix2d H;
      H << ua.dot(ua) + u.dot(uaa), ua.dot(ub), ua.dot(ub), ub.dot(ub) + u.dot(ubb);
      if (!(H.determinant() > 0 && H(0, 0) > 0)) break;
      const Eigen::Vector2d d = H.inverse() * Eigen::Vector2d(ga, gb);
      da = d[0], db = d[1];
    } else if (!hold_a) {
      const double h = ua.dot(ua) + u.dot(uaa);
      if (!(h > 0)) break;
      da = ga / h;
    } else if (!hold_b) {
      const double h = ub.dot(ub) + u.dot(ubb);
      if (!(h > 0)) break;
      db = gb / h;
    } else {
      break;
    }
    xa = std::clamp(xa - da, map.xi_min_a, map.xi_max_a),
    xb = std::clamp(xb - db, map.xi_min_b, map.xi_max_b);
    if (xa == map.xi_min_a || xa == map.xi_max_a) hold_a = true;
    if (xb == map.xi_min_b || xb == map.xi_max_b) hold_b = true;
    fill_axis_weights(m, xa, xb);
  }
  m.free_a = !hold_a, m.free_b = !hold_b;
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), ua = Eigen::Vector3d::Zero(), ub = Eigen::Vector3d::Zero(),
                  uaa = Eigen::Vector3d::Zero(), ubb = Eigen::Vector3d::Zero();
  for (int i = 0; i < kContactNodes; ++i) {
    const Eigen::Vector3d r = q.segment<3>(9 * i);
    u += m.axis(i, 0) * r;
    (i < 3 ? ua : ub) += m.axis(i, 1) * r;
    (i < 3 ? uaa : ubb) += m.axis(i, 2) * r;
  }
  // f = side |u|: with side = −1 every derivative of f changes sign, n included.
  const double d = u.norm();
  if (!(d > 1e-6 * m.radius_sum)) {
    // The axes meet (a yarn started out through a rod, on its axis): the normal of detection, which
    // carries the imposed side, with the gap measured along it.
    out.normal = fallback;
    out.gap = fallback.dot(u) - m.radius_sum;
    for (int i = 0; i < kContactNodes; ++i)
      out.grad.segment<3>(3 * i) = m.axis(i, 0) * fallback;
    out.hess.setZero();
    return out;
  }
  const Eigen::Vector3d n = m.side * u / d;
  out.normal = n;
  out.gap = m.side * d - m.radius_sum;
  for (int i = 0; i < kContactNodes; ++i)
    out.grad.segment<3>(3 * i) = m.axis(i, 0) * n;
  if (!with_hessian) return out;
  const Eigen::Matrix3d P = m.side * (Eigen::Matrix3d::Identity() - n * n.transpose()) / d;
  for (int i = 0; i < kContactNodes; ++i)
    for (int j = 0; j < kContactNodes; ++j)
      out.hess.block<3, 3>(3 * i, 3 * j) = m.axis(i, 0) * m.axis(j, 0) * P;
  // Free coordinates: columns of u_ξ, u_ξξ and f_ξq.
  std::array<Eigen::Vector3d, 2> uxi{}, uxixi{};
  std::array<int, 2> side{};
  int nf = 0;
  if (m.free_a) uxi[nf] = ua, uxixi[nf] = uaa, side[nf++] = 0;
  if (m.free_b) uxi[nf] = ub, uxixi[nf] = ubb, side[nf++] = 1;
  if (nf == 0) return out;
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Matrix<double, 2, 18> B = Eigen::Matrix<double, 2, 18>::Zero();
  for (int k = 0; k < nf; ++k) {
    for (int l = 0; l < nf; ++l)
      A(k, l) = uxi[k].dot(P * uxi[l]);
    A(k, k) += n.dot(uxixi[k]);
    const Eigen::Vector3d Pu = P * uxi[k];
    for (int i = 0; i < kContactNodes; ++i) {
      Eigen::Vector3d b = m.axis(i, 0) * Pu;
      if ((i < 3 ? 0 : 1) == side[k]) b += m.axis(i, 1) * n;
      B.block<1, 3>(k, 3 * i) = b.transpose();
    }
  }
  // Only at a true minimum of the distance in ξ (f_ξξ / side positive definite) do the points follow.
  if (nf == 1) {
    if (m.side * A(0, 0) > 0) out.hess.noalias() -= (B.row(0).transpose() / A(0, 0)) * B.row(0);
  } else if (m.side * A(0, 0) > 0 && A.determinant() > 0) {
    out.hess -= B.transpose() * A.inverse() * B;
  }
  return out;
}

}  // namespace

ContactResponse contact_residual_tangent(const ContactMap& map, const Eigen::Vector3d& n,
                                         const ContactVector& q, const ContactVector& q_start,
                                         const Eigen::Vector3d& history_slip, const ContactLaws& laws,
                                         ContactVector& r, ContactMatrix* K) {
  ContactResponse out;
  r.setZero();  // K is written only for a closed contact (contact_element.hpp)
  const Eigen::Vector3d d = map.relative_position(q);
  ContactVector dg;
  NormalLawValue normal;
  if (map.axis_normal) {
    const AxisGap ag = axis_gap(map, q, n, K != nullptr);
    out.gap = ag.gap;
    normal = regularized_penalty(out.gap, laws.penalty, laws.regularization);
    out.normal_force = normal.force;
    if (normal.force <= 0) return out;
    dg.setZero();
    for (int i = 0; i < kContactNodes; ++i)
      dg.segment<3>(9 * i) = ag.grad.segment<3>(3 * i);
    r = -normal.force * dg;
    if (K) {
      *K = -normal.dforce_dgap * dg * dg.transpose();
      for (int i = 0; i < kContactNodes; ++i)
        for (int j = 0; j < kContactNodes; ++j)
          K->block<3, 3>(9 * i, 9 * j) -= normal.force * ag.hess.block<3, 3>(3 * i, 3 * j);
    }
  } else {
    out.gap = n.dot(d);
    normal = regularized_penalty(out.gap, laws.penalty, laws.regularization);
    out.normal_force = normal.force;
    if (normal.force <= 0) return out;  // open: no force, no stiffness, no friction
    dg = map.directional_gradient(n);
    r = -normal.force * dg;
    if (K) *K = -normal.dforce_dgap * dg * dg.transpose();
  }
  if (laws.friction <= 0) return out;

  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Vector3d slip = P * (d - map.relative_position(q_start));
  const FrictionLawValue f =
      laws.slip_length > 0
          ? regularized_coulomb_slip_length(history_slip + slip, normal.force, laws.friction,
                                            laws.slip_length)
          : regularized_coulomb(history_slip + slip, normal.force, laws.friction, laws.tangential_stiffness);
  out.friction_force = f.force;
  out.elastic_slip = f.elastic_slip;
  out.sliding = f.sliding;
  // ∂Δs/∂q = P C: the columns for direction e_k are the directional gradients of P e_k.
  Eigen::Matrix<double, 3, kContactDofs> S;
  for (int k = 0; k < 3; ++k)
    S.row(k) = map.directional_gradient(P.col(k)).transpose();
  r += S.transpose() * f.force;
  if (!K) return out;
  Eigen::Matrix3d dT_du = f.dforce_dslip;
  if (const Eigen::Vector3d u = history_slip + slip; f.sliding && laws.secant_slip_tangent && u.norm() > 0) {
    const Eigen::Vector3d t = u / u.norm();
    dT_du += (f.force.norm() / u.norm()) * t * t.transpose();
  }
  *K += S.transpose() * (dT_du * S + normal.dforce_dgap * f.dforce_dnormal * dg.transpose());
  return out;
}

}  // namespace heddle::full
