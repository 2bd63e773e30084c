// External loads (full/model/loads.hpp): the end moment's director forces and tangent.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "full/beam/beam_element.hpp"
#include "full/model/loads.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

TEST_CASE("end moment does work M dθ on a rigid rotation of the directors", "[full][loads]") {
  Eigen::VectorXd X = Eigen::VectorXd::Zero(9);
  X.segment<3>(3) = Eigen::Vector3d::UnitY();
  X.segment<3>(6) = Eigen::Vector3d::UnitZ();
  const double M = 2.5;
  EndMomentTerm term({{0, Eigen::Vector3d::UnitZ(), M}}, X);
  // Rotate the directors by θ about z: the load's virtual work on dθ must be M dθ at any θ.
  for (double theta : {0.0, 1.0, 2.0, 3.0, 5.5}) {
    Eigen::VectorXd x = X;
    const Eigen::Matrix3d Q = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    x.segment<3>(3) = Q * X.segment<3>(3);
    x.segment<3>(6) = Q * X.segment<3>(6);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(9);
    term.assemble(x, 1.0, r, nullptr);
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(9);
    dx.segment<3>(3) = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(x.segment<3>(3)));
    dx.segment<3>(6) = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(x.segment<3>(6)));
    CHECK(-r.dot(dx) == Approx(M));
  }
}

TEST_CASE("end moment tangent matches central differences and is symmetric", "[full][loads][fd]") {
  Eigen::VectorXd X = Eigen::VectorXd::Zero(9);
  X.segment<3>(3) = Eigen::Vector3d(0.3, 1, 0.2).normalized();
  X.segment<3>(6) = Eigen::Vector3d(0.1, -0.2, 1).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 0.4, 1).normalized();
  EndMomentTerm term({{0, axis, 1.7}}, X);
  CouplingGraph g(1);
  g.add_clique(std::vector<int>{0});
  BlockSparsity pattern(g);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = X + heddle::test::random_vector<Eigen::Dynamic>(9, 0.2);
    BlockMatrix K(pattern);
    TangentScatter scatter(K);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(9);
    term.assemble(x, 0.8, r, &scatter);
    Eigen::MatrixXd Kfd(9, 9);
    for (int j = 0; j < 9; ++j) {
      Eigen::VectorXd xp = x, xm = x, rp = Eigen::VectorXd::Zero(9), rm = Eigen::VectorXd::Zero(9);
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      term.assemble(xp, 0.8, rp, nullptr);
      term.assemble(xm, 0.8, rm, nullptr);
      Kfd.col(j) = (rp - rm) / 2e-6;
    }
    const Eigen::MatrixXd Kd(K.to_sparse());
    CHECK((Kd - Kfd).norm() <= 1e-6 * Kd.norm());
    CHECK((Kd - Kd.transpose()).norm() <= 1e-12 * Kd.norm());
  }
}

TEST_CASE("nodal loads scale with the load factor", "[full][loads]") {
  NodalLoadTerm term({{4, 3.0}, {2, -1.0}});
  Eigen::VectorXd r = Eigen::VectorXd::Zero(9);
  term.assemble(Eigen::VectorXd::Zero(9), 0.5, r, nullptr);
  CHECK(r[4] == -1.5);
  CHECK(r[2] == 0.5);
}
