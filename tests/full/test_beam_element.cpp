// Residual and tangent of the 3-node director beam element (full/beam/beam_element.hpp).

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "full/beam/beam_element.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;
using heddle::test::uniform;

namespace {

// A straight element along x from 0 to L with d1 = e_y, d2 = e_z.
ElementVector straight_reference(double L) {
  ElementVector X;
  for (int n = 0; n < 3; ++n) {
    X.segment<3>(9 * n) = Eigen::Vector3d(0.5 * L * n, 0, 0);
    X.segment<3>(9 * n + 3) = Eigen::Vector3d::UnitY();
    X.segment<3>(9 * n + 6) = Eigen::Vector3d::UnitZ();
  }
  return X;
}

// A curved element: an arc of radius rho through three nodes, directors normal/binormal.
ElementVector curved_reference(double rho, double angle) {
  ElementVector X;
  for (int n = 0; n < 3; ++n) {
    const double a = angle * (n - 1) / 2;
    X.segment<3>(9 * n) = Eigen::Vector3d(rho * std::sin(a), rho * (1 - std::cos(a)), 0);
    X.segment<3>(9 * n + 3) = Eigen::Vector3d(-std::sin(a), std::cos(a), 0);
    X.segment<3>(9 * n + 6) = Eigen::Vector3d::UnitZ();
  }
  return X;
}

SectionStiffness yarn_like_stiffness() {
  BeamMaterial m{.young = 2e9, .poisson = 0.3, .bending_factor = 0.3, .torsion_factor = 0.5};
  return section_stiffness(m, SectionMoments::ellipse(0.02, 0.012));
}

ElementVector perturbed(const ElementVector& X, double amplitude) {
  return X + heddle::test::random_vector<kElementDofs>(kElementDofs, amplitude);
}

ElementVector rigid_motion(const ElementVector& X, const Eigen::Matrix3d& Q, const Eigen::Vector3d& c) {
  ElementVector x;
  for (int n = 0; n < 3; ++n) {
    x.segment<3>(9 * n) = Q * X.segment<3>(9 * n) + c;
    x.segment<3>(9 * n + 3) = Q * X.segment<3>(9 * n + 3);
    x.segment<3>(9 * n + 6) = Q * X.segment<3>(9 * n + 6);
  }
  return x;
}

}  // namespace

TEST_CASE("residual is the gradient of the energy at random states", "[full][beam_element][fd]") {
  const SectionStiffness D = yarn_like_stiffness();
  for (const ElementVector& X : {straight_reference(0.3), curved_reference(0.2, 0.8)}) {
    const BeamElementReference ref = beam_element_reference(X);
    for (int trial = 0; trial < 5; ++trial) {
      const ElementVector x = perturbed(X, 0.05);
      ElementVector f;
      beam_element_residual_tangent(x, ref, D, f, nullptr);
      const ElementVector g = heddle::test::fd_gradient<ElementVector>(
          [&](const ElementVector& y) { return beam_element_energy(y, ref, D); }, x, 1e-6);
      INFO("trial " << trial);
      CHECK((f - g).norm() <= 1e-6 * f.norm());
    }
  }
}

TEST_CASE("tangent is the derivative of the residual at random states", "[full][beam_element][fd]") {
  const SectionStiffness D = yarn_like_stiffness();
  for (const ElementVector& X : {straight_reference(0.3), curved_reference(0.2, 0.8)}) {
    const BeamElementReference ref = beam_element_reference(X);
    for (int trial = 0; trial < 5; ++trial) {
      const ElementVector x = perturbed(X, 0.05);
      ElementVector f;
      ElementMatrix K;
      beam_element_residual_tangent(x, ref, D, f, &K);
      ElementMatrix Kfd;
      const double h = 1e-6;
      for (int j = 0; j < kElementDofs; ++j) {
        ElementVector xp = x, xm = x, fp, fm;
        xp[j] += h;
        xm[j] -= h;
        beam_element_residual_tangent(xp, ref, D, fp, nullptr);
        beam_element_residual_tangent(xm, ref, D, fm, nullptr);
        Kfd.col(j) = (fp - fm) / (2 * h);
      }
      INFO("trial " << trial);
      CHECK((K - Kfd).norm() <= 1e-6 * K.norm());
      CHECK((K - K.transpose()).norm() <= 1e-12 * K.norm());
    }
  }
}

TEST_CASE("rigid motions give zero residual", "[full][beam_element][invariance]") {
  const SectionStiffness D = yarn_like_stiffness();
  for (const ElementVector& X : {straight_reference(0.3), curved_reference(0.2, 0.8)}) {
    const BeamElementReference ref = beam_element_reference(X);
    ElementVector f;
    beam_element_residual_tangent(X, ref, D, f, nullptr);
    CHECK(f.norm() == Approx(0).margin(1e-9));
    // Large rotations: 2.5 rad about a random axis, and a half turn.
    for (double angle : {2.5, 3.14159}) {
      const Eigen::Vector3d axis = heddle::test::random_vector<3>().normalized();
      const Eigen::Matrix3d Q = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const ElementVector x = rigid_motion(X, Q, {0.3, -1.2, 7.0});
      beam_element_residual_tangent(x, ref, D, f, nullptr);
      // Scale: the residual of a unit strain is ~ D(0,0); a rigid motion must give round-off only.
      CHECK(f.norm() <= 1e-12 * D.norm());
      CHECK(beam_element_energy(x, ref, D) <= 1e-20 * D.norm());
    }
  }
}

TEST_CASE("uniform stretch matches the Saint Venant-Kirchhoff closed form", "[full][beam_element][svk]") {
  // Uniaxial stress in SVK: S33 = E E33, E11 = E22 = -ν E33, the axial force N = A λ S33 with
  // λ the stretch. Build the state with λ and the lateral stretch λ_t = sqrt(1 - 2 ν E33), check the
  // residual on the directors vanishes (free section) and the end force is N.
  const double E = 3e9, nu = 0.35, L = 0.4, R = 0.01;
  const BeamMaterial mat{.young = E, .poisson = nu};
  const SectionMoments sec = SectionMoments::circle(R);
  const SectionStiffness D = section_stiffness(mat, sec);
  const ElementVector X = straight_reference(L);
  const BeamElementReference ref = beam_element_reference(X);
  const double lambda = uniform(1.01, 1.2);
  const double E33 = 0.5 * (lambda * lambda - 1);
  const double lt = std::sqrt(1 - 2 * nu * E33);
  ElementVector x = X;
  for (int n = 0; n < 3; ++n) {
    x[9 * n] *= lambda;
    x.segment<3>(9 * n + 3) *= lt;
    x.segment<3>(9 * n + 6) *= lt;
  }
  ElementVector f;
  beam_element_residual_tangent(x, ref, D, f, nullptr);
  const double N = sec.area * lambda * E * E33;
  CHECK(f[18] == Approx(N).epsilon(1e-12));  // end node pulled by +N
  CHECK(f[0] == Approx(-N).epsilon(1e-12));
  CHECK(std::abs(f[9]) <= 1e-9 * N);  // middle node in equilibrium
  for (int n = 0; n < 3; ++n)
    CHECK(f.segment<6>(9 * n + 3).norm() <= 1e-9 * N);  // section free
}

TEST_CASE("bending and torsion stiffness follow their factors", "[full][beam_element][yarn]") {
  // Pure bending of curvature κ about d2 and pure twist τ: W per length = ½ f_b E I κ², ½ f_t μ J τ².
  const double L = 0.2, R = 0.005, kappa = 0.05, tau = 0.08;
  const SectionMoments sec = SectionMoments::circle(R);
  const ElementVector X = straight_reference(L);
  const BeamElementReference ref = beam_element_reference(X);
  for (double fb : {1.0, 0.01}) {
    for (double ft : {1.0, 0.02}) {
      const BeamMaterial m{.young = 1e9, .poisson = 0.3, .bending_factor = fb, .torsion_factor = ft};
      const SectionStiffness D = section_stiffness(m, sec);
      ElementVector bent, twisted;
      for (int n = 0; n < 3; ++n) {
        const double s = 0.5 * L * n;
        // Bending in the x-y plane: tangent (cos θ, sin θ), d1 = (-sin θ, cos θ), θ = κ s.
        const double th = kappa * s;
        bent.segment<3>(9 * n) = Eigen::Vector3d(std::sin(th), 1 - std::cos(th), 0) / kappa;
        bent.segment<3>(9 * n + 3) = Eigen::Vector3d(-std::sin(th), std::cos(th), 0);
        bent.segment<3>(9 * n + 6) = Eigen::Vector3d::UnitZ();
        const double ph = tau * s;
        twisted.segment<3>(9 * n) = Eigen::Vector3d(s, 0, 0);
        twisted.segment<3>(9 * n + 3) = Eigen::Vector3d(0, std::cos(ph), std::sin(ph));
        twisted.segment<3>(9 * n + 6) = Eigen::Vector3d(0, -std::sin(ph), std::cos(ph));
      }
      const auto eq = equivalent_stiffness(m, sec);
      // Interpolation of the arc is not exact; the energy converges as (κ L)²: 1 % here.
      CHECK(beam_element_energy(bent, ref, D) == Approx(0.5 * eq.EI1 * kappa * kappa * L).epsilon(1e-2));
      CHECK(beam_element_energy(twisted, ref, D) == Approx(0.5 * eq.GJ * tau * tau * L).epsilon(1e-2));
    }
  }
}
