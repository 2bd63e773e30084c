#pragma once
/// \file isolated_heddle.hpp
/// The closed-form force on a heddle top when the heddle's own yarn is the only thing it touches and
/// there is no friction: the level that the effort curves would show without congestion (seed §6.1,
/// Fig. 15), for comparison with the full model's open-shed forces.
///
/// With the yarn straight from its fabric end F to where it rests on the eyelet, E, and from there to
/// its let-off end L, both segments under the warp tension T, the yarn pushes the eyelet down by
///
///     P = T ((z_E − z_F) / |E − F| + (z_E − z_L) / |E − L|)        (T (sin α + sin γ) in the paper)
///
/// and the top must hold the spring return force F_s (its anchor is straight below the guided
/// bottom) plus P. E is on the yarn's straight line in y, at the heddle's depth x_k. With the eyelet
/// centre at z_c and the rings' centreline semi-axis a along z, the yarn rests on the lower ring's
/// crown, z_E = z_c − (a − r_ring − r_yarn), when that is above the straight line from F to L; on
/// the upper ring's crown, z_E = z_c + (a − r_ring − r_yarn), when that is below it; otherwise the
/// line clears both crowns and P = 0.
///
/// Example:
///   IsolatedHeddle iso = isolated_heddle(c, build_layout(c), 0);
///   double excess = open_shed_force - (target ? iso.force_up : iso.force_down);

#include "src/harness/harness_case.hpp"
#include "src/harness/harness_layout.hpp"

namespace heddle {

struct IsolatedHeddle {
  double force_up = 0, force_down = 0;  ///< top force, eyelet up / down [N]
  double yarn_up = 0, yarn_down = 0;    ///< P, the yarn's downward push on the eyelet [N]
};

/// For heddle k (0-based) of case c laid out as `layout` (build_layout(c)).
IsolatedHeddle isolated_heddle(const HarnessCase& c, const HarnessLayout& layout, int k);

}  // namespace heddle
