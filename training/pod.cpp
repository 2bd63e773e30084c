#include "training/pod.hpp"

#include <Eigen/SVD>
#include <stdexcept>

namespace heddle::training {

PodResult proper_orthogonal_decomposition(const Eigen::MatrixXd& S, double energy) {
  if (!(energy > 0 && energy <= 1)) throw std::invalid_argument("POD: energy must be in (0, 1]");
  if (S.size() == 0) throw std::invalid_argument("POD: empty snapshot matrix");
  Eigen::BDCSVD<Eigen::MatrixXd> svd(S, Eigen::ComputeThinU);
  PodResult r;
  r.singular_values = svd.singularValues();
  const double total = r.singular_values.squaredNorm();
  Eigen::Index k = 0;
  double kept = 0;
  while (k < r.singular_values.size() && (total == 0 ? k == 0 : kept < energy * total)) {
    kept += r.singular_values[k] * r.singular_values[k];
    ++k;
  }
  r.basis = svd.matrixU().leftCols(k);
  r.kept_energy = total > 0 ? kept / total : 1;
  return r;
}

}  // namespace heddle::training
