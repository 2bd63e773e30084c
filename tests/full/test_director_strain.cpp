// Generalized strains of the director beam (full/beam/director_strain.hpp).

#include <catch2/catch.hpp>

#include "full/beam/director_strain.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

TEST_CASE("strain Jacobian matches central differences", "[full][director_strain][fd]") {
  for (int trial = 0; trial < 5; ++trial) {
    const PointValues v = heddle::test::random_vector<kPointDofs>();
    const StrainJacobian B = director_strain_jacobian(v);
    const double h = 1e-6;
    for (int j = 0; j < kPointDofs; ++j) {
      PointValues vp = v, vm = v;
      vp[j] += h;
      vm[j] -= h;
      const StrainVector col = (director_strain(vp) - director_strain(vm)) / (2 * h);
      CHECK((B.col(j) - col).norm() <= 1e-8);
    }
  }
}

TEST_CASE("Hessian contraction matches differences of the Jacobian", "[full][director_strain][fd]") {
  const PointValues v = heddle::test::random_vector<kPointDofs>();
  const StrainVector sigma = heddle::test::random_vector<kStrains>();
  const PointMatrix H = director_strain_hessian_contraction(sigma);
  const double h = 1e-6;
  for (int j = 0; j < kPointDofs; ++j) {
    PointValues vp = v, vm = v;
    vp[j] += h;
    vm[j] -= h;
    const PointValues col = (director_strain_jacobian(vp).transpose() * sigma -
                             director_strain_jacobian(vm).transpose() * sigma) /
                            (2 * h);
    CHECK((H.col(j) - col).norm() <= 1e-8);
  }
  CHECK((H - H.transpose()).norm() == 0);
}

TEST_CASE("reference straight beam strains are the metric coefficients", "[full][director_strain]") {
  PointValues v = PointValues::Zero();
  v.segment<3>(0) << 0, 0, 1;  // r' = e3
  v.segment<3>(3) << 1, 0, 0;  // d1
  v.segment<3>(6) << 0, 1, 0;  // d2
  const StrainVector e = director_strain(v);
  StrainVector expected = StrainVector::Zero();
  expected[0] = expected[1] = expected[2] = 0.5;  // ½ g_i·g_i
  CHECK((e - expected).norm() == 0);
}
