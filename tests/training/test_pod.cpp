// POD (training/pod.hpp): a rank-r snapshot set is reproduced by r modes.

#include "training/pod.hpp"

#include <catch2/catch.hpp>

TEST_CASE("POD of a rank-3 snapshot set keeps 3 modes and reproduces it", "[training][pod]") {
  const Eigen::MatrixXd S = Eigen::MatrixXd::Random(50, 3) * Eigen::MatrixXd::Random(3, 20);
  const auto pod = heddle::training::proper_orthogonal_decomposition(S, 1 - 1e-12);
  CHECK(pod.basis.cols() == 3);
  const Eigen::MatrixXd P = pod.basis * (pod.basis.transpose() * S);
  CHECK((P - S).norm() <= 1e-10 * S.norm());
  CHECK_THROWS(heddle::training::proper_orthogonal_decomposition(S, 0));
}
