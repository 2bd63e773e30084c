#include "full/beam/director_strain.hpp"

namespace heddle::full {

namespace {
Eigen::Vector3d vec(const PointValues& v, int k) { return v.segment<3>(3 * k); }
}  // namespace

StrainVector director_strain(const PointValues& v) {
  StrainVector e;
  for (int m = 0; m < kStrains; ++m) {
    const StrainTerm& t = kStrainTerms[m];
    e[m] = t.coefficient * vec(v, t.a).dot(vec(v, t.b));
  }
  return e;
}

StrainJacobian director_strain_jacobian(const PointValues& v) {
  StrainJacobian B = StrainJacobian::Zero();
  for (int m = 0; m < kStrains; ++m) {
    const StrainTerm& t = kStrainTerms[m];
    B.block<1, 3>(m, 3 * t.a) += t.coefficient * vec(v, t.b).transpose();
    B.block<1, 3>(m, 3 * t.b) += t.coefficient * vec(v, t.a).transpose();
  }
  return B;
}

PointMatrix director_strain_hessian_contraction(const StrainVector& sigma) {
  // Only the scalar multiple of the identity per (a, b) pair matters; accumulate it, then expand.
  Eigen::Matrix<double, kPointVectors, kPointVectors> s = Eigen::Matrix<double, kPointVectors, kPointVectors>::Zero();
  for (int m = 0; m < kStrains; ++m) {
    const StrainTerm& t = kStrainTerms[m];
    s(t.a, t.b) += t.coefficient * sigma[m];
    s(t.b, t.a) += t.coefficient * sigma[m];
  }
  PointMatrix H = PointMatrix::Zero();
  for (int a = 0; a < kPointVectors; ++a)
    for (int b = 0; b < kPointVectors; ++b)
      if (s(a, b) != 0) H.block<3, 3>(3 * a, 3 * b).diagonal().setConstant(s(a, b));
  return H;
}

}  // namespace heddle::full
