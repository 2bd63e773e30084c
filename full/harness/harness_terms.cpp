#include "full/harness/harness_terms.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace heddle::full {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

JunctionTerm::JunctionTerm(const BeamModel& model, std::vector<Junction> junctions)
    : junctions_(std::move(junctions)) {
  // Stiffest element at each node: 10 E A / ℓ and 10 E A ℓ.
  std::vector<double> k_pos(model.node_count(), 0), k_dir(model.node_count(), 0);
  const Eigen::VectorXd& X = model.reference();
  for (const BeamElement& e : model.elements()) {
    const BeamProperty& p = model.property_of(e);
    const double len = (X.segment<3>(9 * e.nodes[2]) - X.segment<3>(9 * e.nodes[0])).norm();
    const double EA = p.material.young * p.section.area;
    for (int n : e.nodes) {
      k_pos[n] = std::max(k_pos[n], 10 * EA / len);
      k_dir[n] = std::max(k_dir[n], 10 * EA * len);
    }
  }
  for (Junction& j : junctions_) {
    if (j.position_penalty <= 0) j.position_penalty = std::max(k_pos[j.node_a], k_pos[j.node_b]);
    if (j.director_penalty <= 0) j.director_penalty = std::max(k_dir[j.node_a], k_dir[j.node_b]);
    const Eigen::Vector3d D1a = X.segment<3>(9 * j.node_a + 3), D2a = X.segment<3>(9 * j.node_a + 6);
    Eigen::Matrix3d M0;
    M0 << D1a, D2a, D1a.cross(D2a);
    const Eigen::Matrix3d M0inv = M0.inverse();
    Eigen::Matrix<double, 3, 2> q;
    q.col(0) = M0inv * X.segment<3>(9 * j.node_b + 3);
    q.col(1) = M0inv * X.segment<3>(9 * j.node_b + 6);
    q_.push_back(q);
  }
}

void JunctionTerm::declare_coupling(CouplingGraph& graph) const {
  for (const Junction& j : junctions_) {
    const std::array<int, 2> nodes{j.node_a, j.node_b};
    graph.add_clique(nodes);
  }
}

void JunctionTerm::assemble(const Eigen::VectorXd& x, double, Eigen::VectorXd& r, TangentScatter* K) const {
  using Mat18 = Eigen::Matrix<double, 18, 18>;
  using Mat3 = Eigen::Matrix3d;
  for (std::size_t t = 0; t < junctions_.size(); ++t) {
    const Junction& jn = junctions_[t];
    const int a = jn.node_a, b = jn.node_b;
    const double kr = jn.position_penalty, kd = jn.director_penalty;
    Eigen::Matrix<double, 18, 1> f = Eigen::Matrix<double, 18, 1>::Zero();
    Mat18 Ke = Mat18::Zero();
    // Position: blocks rA (0), rB (9).
    const Eigen::Vector3d er = x.segment<3>(9 * b) - x.segment<3>(9 * a);
    f.segment<3>(0) -= kr * er;
    f.segment<3>(9) += kr * er;
    Ke.block<3, 3>(0, 0) += kr * Mat3::Identity();
    Ke.block<3, 3>(9, 9) += kr * Mat3::Identity();
    Ke.block<3, 3>(0, 9) -= kr * Mat3::Identity();
    Ke.block<3, 3>(9, 0) -= kr * Mat3::Identity();
    // Directors: d1A at 3, d2A at 6, djB at 12 + 3 (j - 1).
    const Eigen::Vector3d d1 = x.segment<3>(9 * a + 3), d2 = x.segment<3>(9 * a + 6);
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector3d q = q_[t].col(j);
      const int ob = 12 + 3 * j;
      const Eigen::Vector3d w = q[0] * d1 + q[1] * d2 + q[2] * d1.cross(d2);
      const Eigen::Vector3d e = x.segment<3>(9 * b + 3 + 3 * j) - w;
      const std::array<int, 3> off{3, 6, ob};
      const std::array<Mat3, 3> J{-(q[0] * Mat3::Identity() - q[2] * skew(d2)),
                                  -(q[1] * Mat3::Identity() + q[2] * skew(d1)), Mat3::Identity()};
      for (int m = 0; m < 3; ++m) {
        f.segment<3>(off[m]) += kd * J[m].transpose() * e;
        for (int n = 0; n < 3; ++n)
          Ke.block<3, 3>(off[m], off[n]) += kd * J[m].transpose() * J[n];
      }
      // Second derivative of −k_d q_3 e·(d1A × d2A) at fixed e.
      Ke.block<3, 3>(3, 6) += kd * q[2] * skew(e);
      Ke.block<3, 3>(6, 3) -= kd * q[2] * skew(e);
    }
    r.segment<9>(9 * a) += f.head<9>();
    r.segment<9>(9 * b) += f.tail<9>();
    if (K) {
      const std::array<int, 2> nodes{a, b};
      K->add(nodes, Ke);
    }
  }
}

void AnchorSpringTerm::assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                                TangentScatter* K) const {
  for (const AnchorSpring& s : springs_) {
    const Eigen::Vector3d d = x.segment<3>(9 * s.node) - s.anchor;
    const double len = d.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d n = d / len;
    const double F = s.value(load_factor);
    r.segment<3>(9 * s.node) += F * n;
    if (K) {
      Eigen::Matrix<double, 9, 9> block = Eigen::Matrix<double, 9, 9>::Zero();
      block.topLeftCorner<3, 3>() = F / len * (Eigen::Matrix3d::Identity() - n * n.transpose());
      K->add_block(s.node, s.node, block);
    }
  }
}

void StabilizationTerm::assemble(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r,
                                 TangentScatter* K) const {
  lambda_seen_ = lambda;
  if (c_ <= 0 || committed_.size() != x.size()) return;
  Eigen::Matrix<double, kNodeDofs, kNodeDofs> block;
  for (int i : dofs_) {
    r[i] += c_ * (x[i] - anchor(i, lambda));
    if (!K) continue;
    block.setZero();
    block(i % kNodeDofs, i % kNodeDofs) = c_;
    K->add_block(i / kNodeDofs, i / kNodeDofs, block);
  }
}

double StabilizationTerm::largest_force(const Eigen::VectorXd& x, double lambda) const {
  double f = 0;
  if (c_ <= 0 || committed_.size() != x.size()) return 0;
  for (int i : dofs_)
    f = std::max(f, c_ * std::abs(x[i] - anchor(i, lambda)));
  return f;
}

double StabilizationTerm::force_norm(const Eigen::VectorXd& x, double lambda) const {
  double sum = 0;
  if (c_ <= 0 || committed_.size() != x.size()) return 0;
  for (int i : dofs_)
    sum += std::pow(c_ * (x[i] - anchor(i, lambda)), 2);
  return std::sqrt(sum);
}

double release_drag(NewtonSolver& newton, StabilizationTerm& stabilization, double c, double lambda,
                    int max_releases, Eigen::VectorXd& x, int& iterations) {
  // Released until the drag, summed as the residual test sums forces (a 2-norm), is within that
  // test: a per-DOF bound let 1e-5 N on each of a yarn's hundreds of creeping nodes add up to
  // 2 mN on its heddle (docs/verification.md).
  double drag = stabilization.largest_committed_norm();
  const NewtonSettings& ns = newton.settings();
  const double tolerance = ns.residual_tolerance * (ns.force_scale > 0 ? ns.force_scale : 1.0);
  for (int k = 0; k < max_releases && drag > tolerance; ++k) {
    stabilization.set_coefficient(c);
    stabilization.begin_step(x, lambda, Eigen::VectorXd());
    Eigen::VectorXd trial = x;
    const NewtonResult nr = newton.solve(trial, lambda);
    iterations += nr.iterations;
    if (nr.status != NewtonStatus::converged) {
      c *= 2;
      continue;
    }
    x = trial;
    newton.commit_step(x);
    drag = stabilization.largest_committed_norm();
    c *= 0.5;
  }
  stabilization.set_coefficient(0);
  return stabilization.largest_committed_force();
}

}  // namespace heddle::full
