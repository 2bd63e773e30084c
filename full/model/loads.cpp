#include "full/model/loads.hpp"

#include <stdexcept>

#include "full/beam/beam_element.hpp"

namespace heddle::full {

void NodalLoadTerm::assemble(const Eigen::VectorXd&, double load_factor, Eigen::VectorXd& r,
                             TangentScatter*) const {
  for (const NodalLoad& l : loads_)
    r[l.dof] -= l.value(load_factor);
}

EndMomentTerm::EndMomentTerm(std::vector<EndMoment> moments, const Eigen::VectorXd& reference) {
  for (EndMoment m : moments) {
    if (!(m.axis.norm() > 0)) throw std::invalid_argument("EndMoment: zero axis");
    m.axis.normalize();
    double w[2];
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d d = reference.segment<3>(kNodeDofs * m.node + 3 + 3 * i);
      w[i] = (d - d.dot(m.axis) * m.axis).squaredNorm();
    }
    if (!(w[0] + w[1] > 0)) throw std::invalid_argument("EndMoment: both directors parallel to the axis");
    moments_.push_back({m, {w[0] / (w[0] + w[1]), w[1] / (w[0] + w[1])}});
  }
}

void EndMomentTerm::assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                             TangentScatter* K) const {
  for (const Weighted& wm : moments_) {
    const Eigen::Vector3d& m = wm.moment.axis;
    Eigen::Matrix<double, kNodeDofs, kNodeDofs> Kn = Eigen::Matrix<double, kNodeDofs, kNodeDofs>::Zero();
    Eigen::Matrix3d skew;
    skew << 0, -m.z(), m.y(), m.z(), 0, -m.x(), -m.y(), m.x(), 0;
    for (int i = 0; i < 2; ++i) {
      if (wm.weight[i] == 0) continue;
      const int k = kNodeDofs * wm.moment.node + 3 + 3 * i;
      const Eigen::Vector3d d = x.segment<3>(k);
      const Eigen::Vector3d p = d - d.dot(m) * m;
      const double p2 = p.squaredNorm();
      if (!(p2 > 0)) continue;  // director along the axis: no lever arm
      const double c = load_factor * wm.moment.magnitude * wm.weight[i];
      const Eigen::Vector3d g = m.cross(d) / p2;  // ∂θ/∂d
      r.segment<3>(k) -= c * g;
      // ∂g/∂d = [m]x / |p|² − 2 (m × d) pᵀ / |p|⁴ (symmetric: θ has a potential)
      Kn.block<3, 3>(3 + 3 * i, 3 + 3 * i) -= c * (skew / p2 - 2 * g * p.transpose() / p2);
    }
    if (K) K->add_block(wm.moment.node, wm.moment.node, Kn);
  }
}

}  // namespace heddle::full
