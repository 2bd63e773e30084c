#include "reduced/reduced_basis.hpp"

#include <stdexcept>

namespace heddle::reduced {

ReducedBasis::ReducedBasis(Eigen::MatrixXd phi) : phi_(std::move(phi)) {
  const Eigen::MatrixXd gram = phi_.transpose() * phi_;
  const double defect = (gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff();
  if (phi_.cols() > 0 && !(defect <= 1e-10))
    throw std::invalid_argument("ReducedBasis: columns are not orthonormal (max |PhiT Phi - I| = " +
                                std::to_string(defect) + ")");
}

}  // namespace heddle::reduced
