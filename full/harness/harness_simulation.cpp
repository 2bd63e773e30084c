#include "full/harness/harness_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "full/model/loads.hpp"
#include "src/core/stopwatch.hpp"

namespace heddle::full {

/// One stage: prescribed tops and yarn ends move linearly from `from` to `to` over `steps` steps
/// (λ from 0 to 1), loads ramp by `load_from` → `load_to` of their full values.
struct HarnessSimulation::Stage {
  std::string name;
  int pick = 0;
  int steps = 1;
  bool record = true;
  std::vector<double> top_from, top_to;  // z per heddle
  bool move_yarn_ends = false;           // transition: start → nominal
  bool yarn_ends_nominal = false;        // ends at nominal (after the transition)
  double load_from = 1, load_to = 1;
  std::vector<int> target;
};

namespace {

BeamMaterial material_of(const PartSpec& p) {
  return {.young = p.material.young,
          .poisson = p.material.poisson,
          .bending_factor = p.material.bending_factor,
          .torsion_factor = p.material.torsion_factor};
}

}  // namespace

HarnessSimulation::HarnessSimulation(const HarnessCase& c, const HarnessLayout& layout,
                                     HarnessRunSettings settings)
    : case_(c), layout_(layout), settings_(settings) {
  for (const LayoutBeam& lb : layout.beams) {
    const int prop =
        model_.add_property(lb.name, SectionMoments::circle(lb.spec.radius), material_of(lb.spec));
    beams_.push_back(model_.add_beam_through(lb.name, lb.points, lb.d1_hints, prop));
    heddle_of_beam_.push_back(lb.heddle);
  }
  for (const LayoutHeddle& h : layout.heddles) {
    top_node_.push_back(beams_[h.cord].nodes.front());
    bottom_node_.push_back(beams_[h.rod_down].nodes.back());
    const auto& up = beams_[h.ring_up].nodes;
    const auto& down = beams_[h.ring_down].nodes;
    crown_up_.push_back(up[up.size() / 2]);
    crown_down_.push_back(down[down.size() / 2]);
    eyelet_offset_.push_back(h.top_start.z() - h.eyelet_start.z());
  }
  yarn_of_heddle_.assign(layout.heddles.size(), -1);
  for (const LayoutYarn& y : layout.yarns) {
    yarn_of_heddle_[y.heddle] = y.beam;
    fabric_node_.push_back(beams_[y.beam].nodes.front());
    letoff_node_.push_back(beams_[y.beam].nodes.back());
  }
  std::vector<Junction> ties;
  for (const LayoutJunction& j : layout.junctions)
    ties.push_back({.node_a = beams_[j.beam_a].nodes[j.node_a], .node_b = beams_[j.beam_b].nodes[j.node_b]});
  junctions_ = std::make_unique<JunctionTerm>(model_, std::move(ties));
  beam_term_ = std::make_unique<BeamTerm>(model_, settings_.mixed_newton);

  ContactSettings cs{.friction = c.shed.friction,
                     .penetration_fraction = c.shed.penetration_fraction,
                     .regularization_fraction = settings.regularization_fraction,
                     .slip_length_fraction = settings.friction_slip_fraction,
                     .secant_slip_after = settings.friction_secant_after,
                     .secant_restarts_at_refresh = settings.friction_secant_restarts_at_refresh,
                     .initial_penalty = settings.initial_penalty,
                     .settle_fraction = settings.contact_settle_fraction,
                     .max_regenerations = settings.max_regenerations,
                     .penalty_adaptation = PenaltyAdaptation::at_convergence,
                     .max_penalty_growth = settings.max_penalty_growth,
                     .detection = {}};
  std::vector<int> owner = heddle_of_beam_;
  const double step_motion = settings_.max_motion_per_solve;
  cs.detection.margin = settings_.contact_margin > 0 ? settings_.contact_margin : 2 * step_motion;
  if (settings_.sides_at_joined_ends)
    for (const LayoutJunction& j : layout.junctions)
      for (const auto& [beam, node] : {std::pair{j.beam_a, j.node_a}, std::pair{j.beam_b, j.node_b}}) {
        const int last = static_cast<int>(layout.beams[beam].points.size()) - 1;
        if (node == 0 || node == last) cs.detection.joined_ends.insert({beam, node == 0 ? 0 : 1});
      }
  // One correction moves no node farther than max_motion_per_solve, half the search margin, so
  // nothing moves past a part it has not been paired with; and the contact term keeps parts that
  // are paired from moving relative to each other by more than their smaller radius (no yarn goes
  // through a ring in one iterate). A heddle swinging with its yarn (the frictional drag against a
  // lateral stiffness of about 10 N/m) is not held back: measured on cases/single-heddle, 4,284
  // Newton iterations instead of 7,201 with the 0.25 mm absolute cap alone (docs/benchmarks.md).
  if (settings_.newton.max_correction == 0) settings_.newton.max_correction = settings_.max_motion_per_solve;
  // The residual is judged against the loads the case applies, not against a solve's first
  // residual: moving a heddle top 1 mm on its steel rod starts a solve at about 500 N, which made
  // the test 5e-3 N (5e-2 N relaxed), a quarter of a yarn's pull on its heddle; interlock-28's
  // column 4 accepted a step at 0.02 N with its top yarn halfway through a ring's wire.
  if (settings_.newton.force_scale == 0)
    settings_.newton.force_scale = c.heddle.spring_force + c.yarn.tension;
  cs.detection.skip = [owner](int a, int b) { return owner[a] >= 0 && owner[a] == owner[b]; };
  // Each yarn is threaded through its heddle's eyelet, the two rings, round the eyelet's centre
  // (midway between the crowns). Without it a yarn pushed down on by a lowering ring could end up
  // on top of the ring's wire: interlock-28's columns 1 and 4 each lost a yarn that way
  // (docs/harness-model.md, eleventh session).
  if (settings_.enclose_yarns)
    for (const LayoutYarn& y : layout.yarns) {
      const LayoutHeddle& h = layout.heddles[y.heddle];
      cs.detection.enclosures.push_back({.inner_beam = y.beam,
                                         .loop_beams = {h.ring_up, h.ring_down},
                                         .centre_node_a = crown_up_[y.heddle],
                                         .centre_node_b = crown_down_[y.heddle]});
    }
  contact_ = std::make_unique<ContactTerm>(model_, cs);
  for (const LayoutSide& s : layout.sides)
    contact_->impose_side(s.part_beam, s.yarn_beam, s.direction);
  x_ = model_.reference();
}

HarnessSimulation::~HarnessSimulation() = default;

double HarnessSimulation::yarn_eyelet_margin(int k, const Eigen::VectorXd& x) const {
  const int b = yarn_of_heddle_[k];
  if (b < 0) return std::numeric_limits<double>::infinity();
  auto at = [&x](int node, int c) { return x[BeamModel::dof(node, c)]; };
  const double cx = 0.5 * (at(crown_up_[k], 0) + at(crown_down_[k], 0));
  const std::vector<int>& nodes = beams_[b].nodes;
  // The yarn runs along x: the node interval that holds the crowns' x, or the nearest node.
  double z = at(nodes.front(), 2), nearest = std::abs(at(nodes.front(), 0) - cx);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double d = std::abs(at(nodes[i], 0) - cx);
    if (d < nearest) nearest = d, z = at(nodes[i], 2);
    if (i + 1 == nodes.size()) break;
    const double x0 = at(nodes[i], 0), x1 = at(nodes[i + 1], 0);
    if ((x0 - cx) * (x1 - cx) <= 0 && x0 != x1) {
      const double t = (cx - x0) / (x1 - x0);
      z = (1 - t) * at(nodes[i], 2) + t * at(nodes[i + 1], 2);
      break;
    }
  }
  return std::min(at(crown_up_[k], 2) - z, z - at(crown_down_[k], 2));
}

int HarnessSimulation::planned_steps() const {
  const int last =
      settings_.last_pick < 0 ? case_.card.picks() : std::min(settings_.last_pick, case_.card.picks());
  return case_.shed.transition_steps +
         std::max(0, last - settings_.first_pick + 1) * case_.shed.steps_per_shed;
}

void HarnessSimulation::resume_from(const SimulationState& state) {
  if (state.x.size() != x_.size())
    throw std::invalid_argument("resume: the state has " + std::to_string(state.x.size()) +
                                " DOFs, the model " + std::to_string(x_.size()));
  if (state.x_previous.size() != 0 && state.x_previous.size() != x_.size())
    throw std::invalid_argument("resume: the state's previous step has " +
                                std::to_string(state.x_previous.size()) + " DOFs, the model " +
                                std::to_string(x_.size()));
  resume_ = state;
}

void HarnessSimulation::hold_yarn_end_directors(StaticProblem& p, int node) const {
  const Eigen::VectorXd& X = model_.reference();
  if (!settings_.yarn_ends_pinned) {
    for (int c = 3; c < 9; ++c)
      p.prescribe(BeamModel::dof(node, c), X[BeamModel::dof(node, c)]);
    return;
  }
  // A twist δφ about the yarn turns d1 along d2 (δd1 = ±δφ d2): holding d1's component on the
  // global axis where d2 is largest stops it. A bending rotation about d1 leaves d1 alone, one about
  // d2 moves d1 along the yarn, which is nearly normal to that axis (the small remainder asks a
  // twist of the torsionally soft yarn, not a moment). d2 turning about the yarn against d1 is the
  // cross-section's shear, which is elastic.
  const Eigen::Vector3d d2 = X.segment<3>(BeamModel::dof(node, 6));
  Eigen::Index axis = 0;
  d2.cwiseAbs().maxCoeff(&axis);
  const int dof = BeamModel::dof(node, 3 + static_cast<int>(axis));
  p.prescribe(dof, X[dof]);
}

bool HarnessSimulation::run_stage(Stage& st, int first_step, RunReport& rep, const StepCallback& on_step) {
  const int nh = case_.heddle_count();
  if (first_step == 1) x_previous_.resize(0);  // another stage moves the supports another way
  StaticProblem p(model_.dof_count(), layout_.size);
  std::vector<NodalLoad> tension;
  std::vector<AnchorSpring> springs;
  for (int k = 0; k < nh; ++k) {
    const double T = case_.yarn.tension;
    tension.push_back(
        {.dof = BeamModel::dof(letoff_node_[k], 0), .end = T * st.load_to, .start = T * st.load_from});
    const double F = case_.heddle.spring_force;
    springs.push_back({.node = bottom_node_[k],
                       .anchor = layout_.heddles[k].spring_anchor,
                       .start = F * st.load_from,
                       .end = F * st.load_to});
  }
  NodalLoadTerm loads(std::move(tension));
  AnchorSpringTerm spring_term(std::move(springs));
  p.add_term(*beam_term_), p.add_term(*junctions_), p.add_term(*contact_), p.add_term(loads),
      p.add_term(spring_term);

  const Eigen::VectorXd& X = model_.reference();
  std::vector<int> top_z_dof(nh);
  for (int k = 0; k < nh; ++k) {
    const int n = top_node_[k];
    const LayoutHeddle& h = layout_.heddles[k];
    p.prescribe(BeamModel::dof(n, 0), h.top_start.x());
    p.prescribe(BeamModel::dof(n, 1), h.top_start.y());
    p.prescribe(BeamModel::dof(n, 2), st.top_from[k], st.top_to[k]);
    for (int c = 3; c < 9; ++c)
      p.prescribe(BeamModel::dof(n, c), X[BeamModel::dof(n, c)]);
    top_z_dof[k] = BeamModel::dof(n, 2);
    if (settings_.guide_bottoms) {
      p.prescribe(BeamModel::dof(bottom_node_[k], 0), h.top_start.x());
      p.prescribe(BeamModel::dof(bottom_node_[k], 1), h.top_start.y());
      if (settings_.hold_bottom_directors)
        for (int c = 3; c < 9; ++c)
          p.prescribe(BeamModel::dof(bottom_node_[k], c), X[BeamModel::dof(bottom_node_[k], c)]);
    }
    const LayoutYarn& y = layout_.yarns[k];
    const Eigen::Vector3d f0 = st.yarn_ends_nominal ? y.fabric_nominal : y.fabric_start;
    const Eigen::Vector3d f1 = st.move_yarn_ends || st.yarn_ends_nominal ? y.fabric_nominal : y.fabric_start;
    const Eigen::Vector3d l0 = st.yarn_ends_nominal ? y.letoff_nominal : y.letoff_start;
    const Eigen::Vector3d l1 = st.move_yarn_ends || st.yarn_ends_nominal ? y.letoff_nominal : y.letoff_start;
    for (int c = 0; c < 3; ++c)
      p.prescribe(BeamModel::dof(fabric_node_[k], c), f0[c], f1[c]);
    hold_yarn_end_directors(p, fabric_node_[k]);
    for (int c = 1; c < 3; ++c)
      p.prescribe(BeamModel::dof(letoff_node_[k], c), l0[c], l1[c]);
    if (settings_.hold_letoff_directors) hold_yarn_end_directors(p, letoff_node_[k]);
  }
  std::vector<int> reaction_index(nh, -1);
  for (std::size_t i = 0; i < p.prescribed().size(); ++i)
    for (int k = 0; k < nh; ++k)
      if (p.prescribed()[i].dof == top_z_dof[k]) reaction_index[k] = static_cast<int>(i);

  std::vector<int> free_positions;
  for (int n = 0; n < model_.node_count(); ++n)
    for (int c = 0; c < 3; ++c)
      if (!p.is_prescribed(BeamModel::dof(n, c))) free_positions.push_back(BeamModel::dof(n, c));
  StabilizationTerm stabilization(std::move(free_positions));
  p.add_term(stabilization);
  NewtonSolver newton(p, settings_.newton);
  const double h = 1.0 / st.steps;
  // Sub-steps: the largest prescribed motion of the stage over one step, in max_motion_per_solve.
  double motion = 0;
  for (const PrescribedDof& d : p.prescribed())
    if (d.dof % kNodeDofs < 3) motion = std::max(motion, std::abs(d.end - d.start) * h);
  const double sub = h / std::max(1.0, std::ceil(motion / settings_.max_motion_per_solve - 1e-9));
  const StepSettings retry_steps{.initial_step = sub,
                                 .min_step = sub / std::pow(2.0, settings_.max_cutbacks_per_step),
                                 .max_step = sub,
                                 .growth = 2,
                                 .max_failures_after_progress = settings_.max_failures_after_progress,
                                 .extrapolate = settings_.predictor};
  // Timings go into the report however the stage ends.
  auto add_timings_to = [&](RunReport& to) {
    to.assembly_seconds += newton.timings().assembly_seconds;
    const SparseLinearSolver& ls = newton.linear_solver();
    to.factorization_seconds += ls.factorize_seconds + ls.analyze_seconds + ls.solve_seconds;
    to.analyze_seconds += ls.analyze_seconds, to.factorize_seconds += ls.factorize_seconds;
    to.solve_seconds += ls.solve_seconds;
    to.analyses += ls.analyses, to.factorizations += ls.factorizations;
    to.krylov_iterations += ls.krylov_iterations, to.lu_fallbacks += ls.lu_fallbacks;
  };
  auto add_timings = [&] { add_timings_to(rep); };
  // The strategies a failed step is tried again with, from its start: those that differ from the
  // first try in what this model uses (without friction the secant does not matter).
  std::vector<const SolveStrategy*> retries;
  for (const SolveStrategy& r : settings_.retry_strategies)
    if (r.max_regenerations != settings_.max_regenerations ||
        (!contact_->symmetric() && r.friction_secant_after != settings_.friction_secant_after) ||
        (r.damping_after >= 0 && r.damping != 1) ||
        (r.max_iterations > 0 && r.max_iterations != settings_.newton.max_iterations) || r.stabilization > 0)
      retries.push_back(&r);
  // The first try gives up sooner where retries follow it (first_try_cutbacks).
  StepSettings first_steps = retry_steps;
  if (!retries.empty())
    first_steps.min_step =
        sub / std::pow(2.0, std::min(settings_.first_try_cutbacks, settings_.max_cutbacks_per_step));
  LoadPath first_try(newton, first_steps), retry_path(newton, retry_steps);
  for (int s = first_step; s <= st.steps; ++s) {
    if (stop_) {
      rep.failure = "stopped";
      add_timings();
      return false;
    }
    const auto t0 = SteadyClock::now();
    const Eigen::VectorXd x_before = x_;  // the step's start, for the retries (x and the contact
    ContactMemory memory_before;          // memory are the whole state a step starts from)
    if (!retries.empty()) memory_before = contact_->memory();
    // The predictor goes on with the stage's motion over its last step (none at a stage's start).
    const Eigen::VectorXd* last_step_start = x_previous_.size() == x_.size() ? &x_previous_ : nullptr;
    PathResult res = first_try.follow(x_, (s - 1) * h, s * h, {}, last_step_start, h);
    int retried = 0;
    double stabilization_force = 0;
    for (std::size_t k = 0; !res.completed && k < retries.size(); ++k) {
      // From the step's start, not from its last converged sub-step: after the cut-backs that state
      // has slipped its way into where the first try failed (measured: from there the retry cycled
      // too, from the start it converged at once).
      x_ = x_before;
      contact_->restore(memory_before);
      const SolveStrategy& retry = *retries[k];
      contact_->set_strategy(retry.friction_secant_after, retry.max_regenerations);
      NewtonSettings& ns = newton.settings();
      ns.stagnation_window = retry.stagnation_window;
      if (retry.damping_after >= 0) ns.damping_after = retry.damping_after, ns.damping = retry.damping;
      if (retry.max_iterations > 0) ns.max_iterations = retry.max_iterations;
      stabilization.set_coefficient(retry.stabilization);
      if (retry.stabilization > 0)  // with the stage's motion per unit load factor over its last step
        stabilization.begin_step(
            x_, (s - 1) * h,
            x_previous_.size() == x_.size() ? Eigen::VectorXd((x_ - x_previous_) / h) : Eigen::VectorXd());
      PathResult again = retry_path.follow(x_, (s - 1) * h, s * h, {}, last_step_start, h);
      if (again.completed) stabilization_force = stabilization.largest_committed_force();
      if (again.completed && retry.stabilization > 0)
        stabilization_force = release_drag(newton, stabilization, retry.stabilization, s * h,
                                           settings_.stabilization_releases, x_, again.iterations);
      stabilization.set_coefficient(0);
      contact_->set_strategy(settings_.friction_secant_after, settings_.max_regenerations);
      ns = settings_.newton;
      res.iterations += again.iterations, res.cutbacks += again.cutbacks, res.relaxed += again.relaxed;
      res.lambda = again.lambda, res.completed = again.completed;
      if (!again.completed) res.failure = again.failure;
      if (again.completed) retried = static_cast<int>(k) + 1;
    }
    rep.retried_steps += retried > 0;
    rep.iterations += res.iterations;
    rep.cutbacks += res.cutbacks;
    rep.relaxed_solves += res.relaxed;
    if (!res.completed) {
      std::ostringstream msg;
      msg << st.name << ", step " << s << " of " << st.steps << ": Newton " << to_string(res.failure.status)
          << " at load factor " << res.lambda << " after " << res.cutbacks << " cut-backs"
          << (retries.empty() ? ""
                              : " (and " + std::to_string(retries.size()) + " retries from the step's start)")
          << "; residual history";
      for (double r : res.failure.residual_history)
        msg << ' ' << r;
      rep.failure = msg.str();
      add_timings();
      return false;
    }
    x_previous_ = x_before;
    if (!st.record) continue;
    ++rep.steps;
    StepRecord rec;
    rec.step = ++step_counter_;
    rec.pick = st.pick;
    rec.step_in_stage = s;
    rec.stage_steps = st.steps;
    rec.target = st.target;
    rec.iterations = res.iterations;
    rec.cutbacks = res.cutbacks;
    rec.relaxed = res.relaxed;
    rec.retried = retried;
    rec.stabilization_force = stabilization_force;
    rec.contacts = static_cast<int>(contact_->element_count());
    const Eigen::VectorXd react = newton.reactions(x_, s * h);
    for (int k = 0; k < nh; ++k) {
      rec.z_top.push_back(x_[top_z_dof[k]]);
      rec.force.push_back(react[reaction_index[k]]);
      const double eyelet =
          0.5 * (x_[BeamModel::dof(crown_up_[k], 2)] + x_[BeamModel::dof(crown_down_[k], 2)]);
      rec.eyelet_error.push_back(eyelet - (x_[top_z_dof[k]] - eyelet_offset_[k]));
      rec.yarn_margin.push_back(yarn_eyelet_margin(k, x_));
    }
    rec.seconds = seconds_since(t0);
    if (on_step) on_step(rec);
    if (on_state_ && state_every_ > 0 && rec.step % state_every_ == 0) {
      RunReport so_far = rep;
      add_timings_to(so_far);
      so_far.contact_seconds = resume_.report.contact_seconds + contact_->regeneration_seconds();
      so_far.seconds = resume_.report.seconds + seconds_since(run_started_);
      so_far.dofs = model_.dof_count();
      on_state_({.stage = stage_index_,
                 .step_in_stage = s,
                 .step_counter = step_counter_,
                 .report = so_far,
                 .x = x_,
                 .x_previous = x_previous_,
                 .contact = contact_->memory(),
                 .parts = {}});
    }
  }
  add_timings();
  return true;
}

RunReport HarnessSimulation::run(const StepCallback& on_step, const StateCallback& on_state,
                                 int state_every) {
  const auto t0 = SteadyClock::now();
  run_started_ = t0;
  on_state_ = on_state, state_every_ = state_every;
  RunReport rep;
  const bool resuming = resume_.stage > 0 || resume_.step_in_stage > 0;
  if (resuming) {
    rep = resume_.report;
    x_ = resume_.x;
    x_previous_ = resume_.x_previous;
    contact_->restore(resume_.contact);
    step_counter_ = resume_.step_counter;
  }
  const double seconds_before = rep.seconds;
  const int nh = case_.heddle_count();
  std::vector<double> start(nh), down(nh), up(nh);
  for (int k = 0; k < nh; ++k) {
    start[k] = layout_.heddles[k].top_start.z();
    down[k] = layout_.heddles[k].top_down.z();
    up[k] = down[k] + layout_.heddles[k].lift;
  }
  auto finish = [&](bool ok) {
    rep.completed = ok;
    rep.dofs = model_.dof_count();
    rep.contact_seconds = resume_.report.contact_seconds + contact_->regeneration_seconds();
    rep.seconds = seconds_before + seconds_since(t0);
    return rep;
  };
  // Stage k runs from step first(k) + 1: all of it, the rest of it when resuming there, none before.
  auto first = [&](int k) {
    return k < resume_.stage ? -1 : (k == resume_.stage ? resume_.step_in_stage : 0);
  };
  auto run_indexed = [&](Stage& st, int k) {
    stage_index_ = k;
    if (first(k) < 0 || first(k) >= st.steps) return true;
    return run_stage(st, first(k) + 1, rep, on_step);
  };
  Stage settle{.name = "settle",
               .steps = settings_.settle_steps,
               .record = false,
               .top_from = start,
               .top_to = start,
               .load_from = 0,
               .load_to = 1,
               .target = std::vector<int>(nh, 0)};
  if (!run_indexed(settle, 0)) return finish(false);
  Stage transition{.name = "transition",
                   .steps = case_.shed.transition_steps,
                   .top_from = start,
                   .top_to = down,
                   .move_yarn_ends = true,
                   .target = std::vector<int>(nh, 0)};
  if (!run_indexed(transition, 1)) return finish(false);
  contact_->clear_imposed_sides();  // every yarn is on its side now; normals follow the geometry

  std::vector<double> current = down;
  const int last =
      settings_.last_pick < 0 ? case_.card.picks() : std::min(settings_.last_pick, case_.card.picks());
  for (int pick = settings_.first_pick; pick <= last; ++pick) {
    const std::vector<int>& row = case_.card.rows[pick - 1];
    std::vector<double> next(nh);
    for (int k = 0; k < nh; ++k)
      next[k] = row[k] ? up[k] : down[k];
    Stage shed{.name = "pick " + std::to_string(pick),
               .pick = pick,
               .steps = case_.shed.steps_per_shed,
               .top_from = current,
               .top_to = next,
               .yarn_ends_nominal = true,
               .target = row};
    if (!run_indexed(shed, 2 + pick - settings_.first_pick)) return finish(false);
    current = next;
  }
  return finish(true);
}

}  // namespace heddle::full
