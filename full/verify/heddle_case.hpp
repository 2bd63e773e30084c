#pragma once
/// \file heddle_case.hpp
/// `heddle verify heddle`: one heddle lifting one frictionless yarn (seed §6.1, Fig. 15).
///
/// The yarn runs straight along x from its fabric end (x = 0, z = 0, held) to its let-off end
/// (x = L1 + L2 + s, z = 0, y and z held, tension T along x); the heddle hangs at x = L1 with its
/// lower ring's crown touching the yarn from below. Lifting the heddle top by H lifts the yarn at the
/// eyelet by H and draws the let-off end in by the legs' growth s = √(L1² + H²) − L1 + √(L2² + H²) − L2,
/// so that at the lift it is L2 behind the eyelet, as a let-off roller fixed in space would be.
/// Frictionless, the tension is T on both legs, and the yarn pulls the heddle down by
///
///     F = T (sin α + sin γ),   α = atan(H / L1),   γ = atan(H / L2).
///
/// The simulated force is the vertical top reaction minus the spring's pull on the bottom (the
/// heddle's own equilibrium), so it is measured at the support, as a load cell would.

#include "full/harness/harness_simulation.hpp"

namespace heddle::full {

struct HeddleCheckSpec {
  double lift = 0.05;    ///< H [m]
  double front = 0.158;  ///< L1, fabric end to eyelet [m]
  double back = 0.853;   ///< L2, eyelet to let-off end [m]
  double tension = 0.5;  ///< T [N]
  int steps = 20;        ///< lift steps
};

struct HeddleCheckResult {
  HeddleCheckSpec spec;
  bool completed = false;
  std::string failure;
  double heddle_force = 0;  ///< [N]
  double reference = 0;     ///< T (sin α + sin γ) [N]
  double eyelet_lift = 0;   ///< rise of the lower crown from the down position [m]
  int steps = 0, iterations = 0, cutbacks = 0;
  double seconds = 0;
  /// The yarn's nodes from the fabric end to the let-off end at the last step: positions and
  /// directors (d1, d2), 9 values each [m, -].
  std::vector<Eigen::Matrix<double, 9, 1>> yarn_nodes;
  double relative_error() const { return (heddle_force - reference) / reference; }
};

/// The case the check runs (also a small harness for tests): one heddle, one yarn, μ = 0.
HarnessCase heddle_check_case(const HeddleCheckSpec& spec);
HeddleCheckResult run_heddle_check(const HeddleCheckSpec& spec);

}  // namespace heddle::full
