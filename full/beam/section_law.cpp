#include "full/beam/section_law.hpp"

#include <stdexcept>
#include <string>

namespace heddle::full {

namespace {
void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("BeamMaterial: " + what);
}
}  // namespace

SectionStiffness section_stiffness(const BeamMaterial& m, const SectionMoments& s) {
  check(m.young > 0, "young must be > 0");
  check(m.poisson >= 0 && m.poisson < 0.5, "poisson must be in [0, 0.5)");
  check(m.bending_factor > 0 && m.bending_factor <= 1, "bending_factor must be in (0, 1]");
  check(m.torsion_factor > 0 && m.torsion_factor <= 1, "torsion_factor must be in (0, 1]");
  check(s.area > 0, "section area must be > 0");

  const double lam = m.lame_lambda();
  const double mu = m.shear_modulus();
  const double fb = m.bending_factor;
  const double ft = m.torsion_factor;
  SectionStiffness D = SectionStiffness::Zero();

  // Section-constant strains (E11, E22, E33, E12, E13, E23): tensor components, so the shear
  // entries carry 4μ (W = λ/2 (tr E)² + μ E:E counts E12 and E21).
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D(i, j) = s.area * lam;
    D(i, i) += s.area * 2 * mu;
    D(3 + i, 3 + i) = s.area * 4 * mu;
  }
  // Linear in ξ1 (6, 7, 8) and ξ2 (9, 10, 11): Poisson-condensed normal modulus E.
  const double I[2] = {s.I1, s.I2};
  for (int alpha = 0; alpha < 2; ++alpha) {
    const int k = 6 + 3 * alpha;
    D(k, k) = fb * I[alpha] * m.young;
    D(k + 1, k + 1) = ft * I[alpha] * 4 * mu;
    D(k + 2, k + 2) = ft * I[alpha] * 4 * mu;
  }
  // Quadratic in ξ (12: ξ1², 13: ξ1ξ2, 14: ξ2²), all E33, full 3D law.
  const double c33 = lam + 2 * mu;
  D(12, 12) = fb * c33 * s.J11;
  D(14, 14) = fb * c33 * s.J22;
  D(13, 13) = fb * c33 * s.J12;
  D(12, 14) = D(14, 12) = fb * c33 * s.J12;
  // Coupling constant normal strains with the quadratic E33 terms through ∫ ξα² dA.
  for (int i = 0; i < 3; ++i) {
    const double c = (i == 2) ? c33 : lam;
    D(i, 12) = D(12, i) = fb * c * s.I1;
    D(i, 14) = D(14, i) = fb * c * s.I2;
  }
  return D;
}

EquivalentStiffness equivalent_stiffness(const BeamMaterial& m, const SectionMoments& s) {
  return {m.young * s.area, m.bending_factor * m.young * s.I1, m.bending_factor * m.young * s.I2,
          m.torsion_factor * m.shear_modulus() * s.polar()};
}

}  // namespace heddle::full
