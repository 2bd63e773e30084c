#include "full/beam/section.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace heddle::full {

SectionMoments SectionMoments::ellipse(double a, double b) {
  if (!(a > 0) || !(b > 0))
    throw std::invalid_argument("SectionMoments::ellipse: need a > 0 and b > 0, got a = " + std::to_string(a) +
                                ", b = " + std::to_string(b));
  constexpr double pi = std::numbers::pi;
  SectionMoments s;
  s.a = a;
  s.b = b;
  s.area = pi * a * b;
  s.I1 = pi * a * a * a * b / 4;
  s.I2 = pi * a * b * b * b / 4;
  s.J11 = pi * a * a * a * a * a * b / 8;
  s.J22 = pi * a * b * b * b * b * b / 8;
  s.J12 = pi * a * a * a * b * b * b / 24;
  return s;
}

}  // namespace heddle::full
