// One heddle lifting one frictionless yarn (full/verify/heddle_case.hpp) against the closed form
// F = T (sin α + sin γ) of seed §6.1, at geometries drawn away from the paper's.

#include <catch2/catch.hpp>
#include <cmath>

#include "full/verify/heddle_case.hpp"

using namespace heddle::full;

TEST_CASE("heddle: the yarn pulls the heddle with T (sin a + sin g)", "[full][harness][verify][heddle]") {
  struct Geometry {
    double lift, front, back, tension;
  };
  // Away from the paper's 158/853 mm and 0.5 N; crown forces 0.06 to 0.22 N, which run in seconds.
  // Larger ones (to 0.6 N: 80 mm over 200 / 600 mm at T = 1.2 N) are in docs/verification.md's
  // sweep, and the 80 mm lift is the test below.
  for (const Geometry g :
       {Geometry{0.025, 0.21, 0.74, 0.37}, Geometry{0.045, 0.25, 0.6, 0.4}, Geometry{0.035, 0.3, 0.5, 1.2}}) {
    const HeddleCheckResult r =
        run_heddle_check({.lift = g.lift, .front = g.front, .back = g.back, .tension = g.tension});
    INFO("lift " << g.lift << " front " << g.front << " back " << g.back << " tension " << g.tension << ": "
                 << r.failure);
    REQUIRE(r.completed);
    const double reference =
        g.tension * (std::sin(std::atan(g.lift / g.front)) + std::sin(std::atan(g.lift / g.back)));
    CHECK(r.reference == Approx(reference).epsilon(1e-14));
    CHECK(std::abs(r.relative_error()) < 0.02);
    // The eyelet (and so the yarn) rose by the lift: the heddle is rigid against these forces.
    CHECK(r.eyelet_lift == Approx(g.lift).epsilon(1e-3));
  }
}

namespace {

// Least-squares line z = k x + c through the yarn nodes with x in (a, b).
struct Line {
  double slope = 0, z_at_0 = 0;
  int points = 0;
};
Line fit_line(const std::vector<Eigen::Matrix<double, 9, 1>>& nodes, double a, double b) {
  double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
  for (const auto& q : nodes)
    if (q[0] > a && q[0] < b) n += 1, sx += q[0], sz += q[2], sxx += q[0] * q[0], sxz += q[0] * q[2];
  Line l;
  l.points = static_cast<int>(n);
  l.slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
  l.z_at_0 = (sz - l.slope * sx) / n;
  return l;
}

}  // namespace

TEST_CASE("heddle: an 80 mm lift over 200 mm, with pinned yarn ends and the let-off drawn in",
          "[full][harness][verify][heddle]") {
  // The geometry that showed the yarn ends' clamping (docs/verification.md, twenty-third session):
  // the front leg rises at 22°, the yarn slides 21 mm, bending length √(EI/T) = 1.3 mm at 0.3 N.
  const HeddleCheckSpec spec{.lift = 0.08, .front = 0.2, .back = 0.6, .tension = 0.3};
  const HeddleCheckResult r = run_heddle_check(spec);
  INFO(r.failure);
  REQUIRE(r.completed);
  CHECK(std::abs(r.relative_error()) < 0.02);
  const auto& y = r.yarn_nodes;
  REQUIRE(y.size() > 10);
  // The let-off end was started further back by the legs' growth, so at the lift it is L2 behind
  // the hole (the eyelet is pulled toward it by a few mm, which changes the legs' total length by
  // far less than 1 mm; without the draw-in it would be 21 mm short).
  CHECK(std::abs(y.back()[0] - (spec.front + spec.back)) < 1e-3);
  // Pinned, not clamped: the front leg is straight right up to the fabric end, whose director turned
  // with it (a clamped end has a boundary layer that puts the leg's line 0.43 mm below the end here).
  const Line front = fit_line(y, 0.05 * spec.front, 0.6 * spec.front);
  REQUIRE(front.points >= 2);
  CHECK(std::abs(front.z_at_0) < 1e-5);
  const Eigen::Vector3d t = Eigen::Vector3d(1, 0, front.slope).normalized();
  CHECK(std::abs(y.front().segment<3>(3).normalized().dot(t)) < 1e-6);
  // Equilibrium: the heddle carries what the yarn's straight legs carry. The let-off end is pulled
  // by T along x with y and z held, so the axial force is N = T / cos γ' with γ' the back leg's
  // angle, and the vertical pull N (sin α' + sin γ'), with the legs' own angles.
  const double L = y.back()[0];
  const Line back = fit_line(y, spec.front + 0.3 * (L - spec.front), spec.front + 0.9 * (L - spec.front));
  REQUIRE(back.points >= 2);
  const double sin_a = front.slope / std::hypot(1.0, front.slope);
  const double sin_g = -back.slope / std::hypot(1.0, back.slope);
  const double N = spec.tension * std::hypot(1.0, back.slope);
  CHECK(r.heddle_force == Approx(N * (sin_a + sin_g)).epsilon(5e-4));
}
