#include "full/contact/contact_element.hpp"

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

ContactResponse contact_residual_tangent(const ContactMap& map, const Eigen::Vector3d& n,
                                         const ContactVector& q, const ContactVector& q_start,
                                         const Eigen::Vector3d& history_slip, const ContactLaws& laws,
                                         ContactVector& r, ContactMatrix* K) {
  ContactResponse out;
  r.setZero();
  if (K) K->setZero();
  const Eigen::Vector3d d = map.relative_position(q);
  out.gap = n.dot(d);
  const NormalLawValue normal = regularized_penalty(out.gap, laws.penalty, laws.regularization);
  out.normal_force = normal.force;
  if (normal.force <= 0) return out;  // open: no force, no stiffness, no friction

  const ContactVector dg = map.directional_gradient(n);
  r = -normal.force * dg;
  if (K) *K = -normal.dforce_dgap * dg * dg.transpose();
  if (laws.friction <= 0) return out;

  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Vector3d slip = P * (d - map.relative_position(q_start));
  const FrictionLawValue f =
      regularized_coulomb(history_slip + slip, normal.force, laws.friction, laws.tangential_stiffness);
  out.friction_force = f.force;
  out.elastic_slip = f.elastic_slip;
  out.sliding = f.sliding;
  // ∂Δs/∂q = P C: the columns for direction e_k are the directional gradients of P e_k.
  Eigen::Matrix<double, 3, kContactDofs> S;
  for (int k = 0; k < 3; ++k)
    S.row(k) = map.directional_gradient(P.col(k)).transpose();
  r += S.transpose() * f.force;
  if (K) *K += S.transpose() * (f.dforce_dslip * S + normal.dforce_dgap * f.dforce_dnormal * dg.transpose());
  return out;
}

}  // namespace heddle::full
