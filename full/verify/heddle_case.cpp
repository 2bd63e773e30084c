#include "full/verify/heddle_case.hpp"

#include <cmath>
#include <stdexcept>

#include "src/core/stopwatch.hpp"
#include "src/harness/case_reader.hpp"

namespace heddle::full {

HarnessCase heddle_check_case(const HeddleCheckSpec& spec) {
  if (!(spec.lift > 0) || !(spec.front > 0) || !(spec.back > 0) || !(spec.tension > 0) || spec.steps < 1)
    throw std::invalid_argument("verify heddle: need lift, front, back, tension > 0 and steps >= 1");
  HarnessCase c;
  c.name = "verify-heddle";
  // The heddle and yarn of a case file's defaults (docs/case-format.md), one heddle, μ = 0.
  c.heddle = default_heddle();
  c.yarn = default_yarn();
  const HeddleSpec& h = c.heddle;
  YarnSpec& y = c.yarn;
  y.tension = spec.tension;
  // The let-off end moves in as the legs lengthen (heddle_case.hpp): start it that much further back.
  const double H = spec.lift;
  const double draw_in = std::hypot(spec.front, H) - spec.front + std::hypot(spec.back, H) - spec.back;
  y.length = spec.front + spec.back + draw_in;
  c.holes = {{spec.front, 0}};
  c.heddles = {{.column = 0, .layer = 0, .hole = 0}};
  // Down position: the lower ring's crown (inner side) touches the yarn from below.
  c.shed.eyelet_z_down = 0.5 * h.eyelet_height - h.ring.radius - y.section.radius;
  c.shed.opening = spec.lift;
  c.shed.transition_steps = 2;
  c.shed.steps_per_shed = spec.steps;
  c.shed.friction = 0;
  c.card.rows = {{1}};
  c.card.source = "verify heddle";
  return c;
}

HeddleCheckResult run_heddle_check(const HeddleCheckSpec& spec) {
  const auto t0 = SteadyClock::now();
  HeddleCheckResult res;
  res.spec = spec;
  const HarnessCase c = heddle_check_case(spec);
  const HarnessLayout layout = build_layout(c);
  HarnessSimulation sim(c, layout);
  const LayoutHeddle& h = layout.heddles[0];
  const auto& ring = sim.model().beams()[h.ring_down].nodes;
  const int crown = ring[ring.size() / 2];
  double crown_down = 0;  // the crown's height in the down position, the spring's stretch included
  StepRecord last;
  const RunReport rep = sim.run([&](const StepRecord& s) {
    last = s;
    if (s.pick == 0) crown_down = sim.state()[9 * crown + 2];
  });
  res.steps = rep.steps, res.iterations = rep.iterations, res.cutbacks = rep.cutbacks;
  res.failure = rep.failure;
  const double a = std::atan(spec.lift / spec.front), g = std::atan(spec.lift / spec.back);
  res.reference = spec.tension * (std::sin(a) + std::sin(g));
  if (rep.completed && !last.force.empty()) {
    // The heddle's own equilibrium: top reaction = spring pull + the yarn's pull.
    const Eigen::VectorXd& x = sim.state();
    const int bottom = sim.model().beams()[h.rod_down].nodes.back();
    const Eigen::Vector3d d = x.segment<3>(9 * bottom) - h.spring_anchor;
    const double spring_z = c.heddle.spring_force * d.z() / d.norm();
    res.heddle_force = last.force[0] - spring_z;
    res.eyelet_lift = x[9 * crown + 2] - crown_down;
    for (int n : sim.model().beams()[layout.yarns[0].beam].nodes)
      res.yarn_nodes.push_back(x.segment<9>(9 * n));
    res.completed = true;
  }
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace heddle::full
