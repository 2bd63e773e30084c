// Section law (full/beam/section_law.hpp): positive definiteness, Poisson condensation, factors.

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "full/beam/section_law.hpp"

using namespace heddle::full;

TEST_CASE("section stiffness is symmetric positive definite", "[full][section_law]") {
  for (double fb : {1.0, 1e-3}) {
    for (double ft : {1.0, 1e-3}) {
      const BeamMaterial m{.young = 1e9, .poisson = 0.45, .bending_factor = fb, .torsion_factor = ft};
      const SectionStiffness D = section_stiffness(m, SectionMoments::ellipse(0.3, 0.1));
      CHECK((D - D.transpose()).norm() == 0);
      Eigen::SelfAdjointEigenSolver<SectionStiffness> es(D);
      CHECK(es.eigenvalues().minCoeff() > 0);
    }
  }
}

TEST_CASE("bending uses Young's modulus, not lambda + 2 mu (Poisson locking removed)",
          "[full][section_law]") {
  const BeamMaterial m{.young = 2e9, .poisson = 0.3};
  const SectionMoments s = SectionMoments::circle(0.01);
  const SectionStiffness D = section_stiffness(m, s);
  CHECK(D(6, 6) == Approx(m.young * s.I1));  // ξ1 E33: E I1
  CHECK(D(9, 9) == Approx(m.young * s.I2));
  // Torsion: twist τ gives E23 ξ1 = τ ξ1 / 2 and E13 ξ2 = −τ ξ2 / 2, energy ½ μ J τ².
  const double tau = 0.7;
  StrainVector e = StrainVector::Zero();
  e[8] = 0.5 * tau;
  e[10] = -0.5 * tau;
  CHECK(0.5 * e.dot(D * e) == Approx(0.5 * m.shear_modulus() * s.polar() * tau * tau));
}

TEST_CASE("bad materials are rejected with the field named", "[full][section_law]") {
  const SectionMoments s = SectionMoments::circle(1);
  CHECK_THROWS_WITH(section_stiffness({.young = -1, .poisson = 0.3}, s), Catch::Contains("young"));
  CHECK_THROWS_WITH(section_stiffness({.young = 1, .poisson = 0.5}, s), Catch::Contains("poisson"));
  CHECK_THROWS_WITH(section_stiffness({.young = 1, .poisson = 0.3, .bending_factor = 0}, s),
                    Catch::Contains("bending_factor"));
  CHECK_THROWS_WITH(section_stiffness({.young = 1, .poisson = 0.3, .torsion_factor = 2}, s),
                    Catch::Contains("torsion_factor"));
}
