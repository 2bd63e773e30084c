#include "full/solver/static_problem.hpp"

#include <stdexcept>
#include <string>

namespace heddle::full {

StaticProblem::StaticProblem(int dof_count, double length_scale)
    : dof_count_(dof_count), length_scale_(length_scale), prescribed_index_(dof_count, -1) {
  if (dof_count <= 0) throw std::invalid_argument("StaticProblem: dof_count must be > 0");
  if (!(length_scale > 0)) throw std::invalid_argument("StaticProblem: length_scale must be > 0");
}

void StaticProblem::prescribe(int dof, double start, double end) {
  if (dof < 0 || dof >= dof_count_)
    throw std::out_of_range("StaticProblem::prescribe: DOF " + std::to_string(dof) + " out of range");
  if (prescribed_index_[dof] >= 0) {
    prescribed_[prescribed_index_[dof]] = {dof, start, end};
    return;
  }
  prescribed_index_[dof] = static_cast<int>(prescribed_.size());
  prescribed_.push_back({dof, start, end});
}

void StaticProblem::release(int dof) {
  const int k = prescribed_index_.at(dof);
  if (k < 0) return;
  prescribed_index_[prescribed_.back().dof] = k;
  prescribed_[k] = prescribed_.back();
  prescribed_.pop_back();
  prescribed_index_[dof] = -1;
}

bool StaticProblem::symmetric() const {
  for (const Term* t : terms_)
    if (!t->symmetric()) return false;
  return true;
}

void StaticProblem::apply_prescribed(Eigen::VectorXd& x, double lambda) const {
  for (const PrescribedDof& p : prescribed_)
    x[p.dof] = p.value(lambda);
}

Eigen::VectorXd StaticProblem::residual(const Eigen::VectorXd& x, double lambda) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(dof_count_);
  for (const Term* t : terms_)
    t->assemble(x, lambda, r, nullptr);
  return r;
}

}  // namespace heddle::full
