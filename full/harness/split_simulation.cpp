#include "full/harness/split_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "full/contact/broad_phase.hpp"
#include "full/harness/harness_vtu.hpp"

namespace heddle::full {

namespace {

using Eigen::Vector3d;

Vector3d node_position(const Eigen::VectorXd& x, int n) {
  return x.segment<3>(BeamModel::dof(n, 0));
}

/// Closest points of segments [p0, p1] and [q0, q1]: parameters s, t in [0, 1] minimizing
/// |p(s) − q(t)|, by the stationarity conditions clamped to the square (edges tried in turn when
/// the free minimum lies outside; parallel segments handled by fixing s = 0 first).
std::pair<double, double> closest_parameters(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                                             const Vector3d& q1) {
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0 && e <= 0) return {0, 0};
  if (a <= 0) return {0, std::clamp(f / e, 0.0, 1.0)};
  const double c = d1.dot(r);
  if (e <= 0) return {std::clamp(-c / a, 0.0, 1.0), 0};
  const double b = d1.dot(d2), denom = a * e - b * b;
  double s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0)
    t = 0, s = std::clamp(-c / a, 0.0, 1.0);
  else if (t > 1)
    t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
  return {s, t};
}

/// Adds a part's counters and timings to `to`; steps are those of the part (all parts record the
/// same steps) and seconds are left to the caller (the parts run side by side).
void add_counters(RunReport& to, const RunReport& r) {
  to.steps = r.steps;
  to.iterations += r.iterations, to.cutbacks += r.cutbacks, to.relaxed_solves += r.relaxed_solves;
  to.retried_steps += r.retried_steps;
  to.assembly_seconds += r.assembly_seconds, to.contact_seconds += r.contact_seconds;
  to.factorization_seconds += r.factorization_seconds;
  to.analyses += r.analyses, to.factorizations += r.factorizations;
  to.krylov_iterations += r.krylov_iterations, to.lu_fallbacks += r.lu_fallbacks;
  to.analyze_seconds += r.analyze_seconds, to.factorize_seconds += r.factorize_seconds;
  to.solve_seconds += r.solve_seconds;
  to.dofs += r.dofs;
}

}  // namespace

PartClearance part_clearance(const std::vector<const BeamModel*>& models,
                             const std::vector<const Eigen::VectorXd*>& states, double within) {
  // Every node-to-node segment of every part, numbered over all parts; the broad phase (boxes
  // grown by radius + within / 2) then gives every pair of segments closer than `within`.
  std::vector<AxisSegment> segments;
  std::vector<int> part_of;  // per beam, numbered over all parts
  std::vector<const Beam*> beam_of;
  for (std::size_t p = 0; p < models.size(); ++p) {
    for (const Beam& b : models[p]->beams()) {
      const int id = static_cast<int>(beam_of.size());
      const double r = models[p]->properties()[b.property].section.outer_radius();
      for (std::size_t m = 0; m + 1 < b.nodes.size(); ++m)
        segments.push_back({node_position(*states[p], b.nodes[m]), node_position(*states[p], b.nodes[m + 1]),
                            r, id, static_cast<int>(m)});
      beam_of.push_back(&b), part_of.push_back(static_cast<int>(p));
    }
  }
  PartClearance best{.distance = within, .beam_a = {}, .beam_b = {}};
  const auto pairs = find_candidate_pairs(segments, {.margin = 0.5 * within},
                                          [&](int a, int b) { return part_of[a] == part_of[b]; });
  for (const SegmentPair& pair : pairs) {
    const AxisSegment &sa = segments[pair.first], &sb = segments[pair.second];
    const auto [s, t] = closest_parameters(sa.a, sa.b, sb.a, sb.b);
    const Vector3d pa = sa.a + s * (sa.b - sa.a), pb = sb.a + t * (sb.b - sb.a);
    const double d = (pb - pa).norm() - sa.radius - sb.radius;
    if (d < best.distance) best = {d, beam_of[sa.beam]->name, beam_of[sb.beam]->name, 0.5 * (pa + pb)};
  }
  return best;
}

SplitHarnessSimulation::SplitHarnessSimulation(const HarnessCase& c, HarnessRunSettings settings) : case_(c) {
  for (int column : warp_columns(c)) {
    auto part = std::make_unique<Part>();
    part->column = column;
    part->c = column_case(c, column, &part->heddles);
    part->layout = build_layout(part->c);
    part->settings = settings;
    part->settings.newton.trace = {};
    parts_.push_back(std::move(part));
  }
  if (parts_.empty()) throw std::invalid_argument("SplitHarnessSimulation: the case has no heddles");
  for (auto& p : parts_)
    p->sim = std::make_unique<HarnessSimulation>(p->c, p->layout, p->settings);
}

SplitHarnessSimulation::~SplitHarnessSimulation() = default;

void SplitHarnessSimulation::set_trace(
    int part, std::function<void(int, const Eigen::VectorXd&, const Eigen::VectorXd&)> trace) {
  Part& p = *parts_.at(part);
  p.settings.newton.trace = std::move(trace);
  p.sim = std::make_unique<HarnessSimulation>(p.c, p.layout, p.settings);
}

int SplitHarnessSimulation::dof_count() const {
  int n = 0;
  for (const auto& p : parts_)
    n += p->sim->model().dof_count();
  return n;
}

void SplitHarnessSimulation::resume_from(const SimulationState& state) {
  if (state.parts.size() != parts_.size())
    throw std::invalid_argument("resume: the state has " + std::to_string(state.parts.size()) +
                                " parts, this split " + std::to_string(parts_.size()) + " columns");
  for (std::size_t k = 0; k < parts_.size(); ++k)
    parts_[k]->sim->resume_from(state.parts[k]);
  resumed_seconds_ = state.report.seconds;
  resumed_step_ = state.step_counter;
  min_clearance_ = state.report.column_clearance >= 0 ? state.report.column_clearance : kClearanceWithin;
}

RunReport SplitHarnessSimulation::run(const StepCallback& on_step, const StateCallback& on_state,
                                      int state_every) {
  const auto t0 = SteadyClock::now();
  const int n = parts();
  const int nh = case_.heddle_count();
  // What a part hands over at each recorded step, kept until every part has that step.
  struct Snapshot {
    StepRecord record;
    Eigen::VectorXd x;                     // for the clearance check
    std::optional<SimulationState> state;  // at the steps that are states (state_every)
    std::optional<results::PolylineMesh> mesh;
  };
  std::vector<std::deque<Snapshot>> queues(n);
  std::vector<StepRecord> last_record(n);  // a part's record, from its on_step to its on_state
  std::vector<int> last_pushed(n, resumed_step_);
  std::vector<RunReport> reports(n);
  std::vector<std::exception_ptr> errors(n);
  std::string check_failure;
  std::exception_ptr callback_error;
  // All guarded by `mutex`. halted: the clearance check or a callback stopped the run, or a part
  // threw; nothing more is merged. stop_at: a part failed after this step; the others run up to
  // it (as far as it got) and stop there.
  std::mutex mutex;
  std::condition_variable merged_cv;
  bool halted = false;
  int stop_at = std::numeric_limits<int>::max();
  int merged_step = resumed_step_;
  auto halt = [&] {
    halted = true;
    for (auto& p : parts_)
      p->sim->request_stop();
    merged_cv.notify_all();
  };
  auto last_merge = SteadyClock::now();
  if (keep_meshes_) merged_meshes_.assign(n, {});

  // With `mutex` held: merges every step that all parts have.
  auto merge_ready = [&] {
    while (!halted) {
      for (const auto& q : queues)
        if (q.empty()) return;
      const int step = queues.front().front().record.step;
      if (step > stop_at) return;
      std::vector<Snapshot> snaps;
      for (auto& q : queues) {
        if (q.front().record.step != step)
          throw std::logic_error("split run: parts recorded different steps");
        snaps.push_back(std::move(q.front()));
        q.pop_front();
      }
      merged_step = step;
      merged_cv.notify_all();
      try {
        StepRecord m;
        const StepRecord& r0 = snaps.front().record;
        m.step = r0.step, m.pick = r0.pick, m.step_in_stage = r0.step_in_stage,
        m.stage_steps = r0.stage_steps;
        m.target.assign(nh, 0), m.z_top.assign(nh, 0), m.force.assign(nh, 0), m.eyelet_error.assign(nh, 0);
        m.yarn_margin.assign(nh, 0);
        for (int k = 0; k < n; ++k) {
          const StepRecord& r = snaps[k].record;
          for (std::size_t i = 0; i < parts_[k]->heddles.size(); ++i) {
            const int g = parts_[k]->heddles[i];
            m.target[g] = r.target[i], m.z_top[g] = r.z_top[i], m.force[g] = r.force[i];
            m.eyelet_error[g] = r.eyelet_error[i], m.yarn_margin[g] = r.yarn_margin[i];
          }
          m.iterations += r.iterations, m.cutbacks += r.cutbacks, m.contacts += r.contacts;
          m.relaxed += r.relaxed, m.retried = std::max(m.retried, r.retried);
          m.stabilization_force = std::max(m.stabilization_force, r.stabilization_force);
        }
        m.seconds = seconds_since(last_merge);
        last_merge = SteadyClock::now();

        std::vector<const BeamModel*> models;
        std::vector<const Eigen::VectorXd*> xs;
        for (int k = 0; k < n; ++k)
          models.push_back(&parts_[k]->sim->model()), xs.push_back(&snaps[k].x);
        const PartClearance gap = part_clearance(models, xs, kClearanceWithin);
        min_clearance_ = std::min(min_clearance_, gap.distance);
        if (gap.distance <= 0) {
          std::ostringstream msg;
          msg << "step " << m.step << ": " << gap.beam_a << " and " << gap.beam_b
              << " of different warp columns touch (surface distance " << gap.distance * 1e3 << " mm at x "
              << gap.point.x() * 1e3 << ", y " << gap.point.y() * 1e3 << ", z " << gap.point.z() * 1e3
              << " mm): the columns are no longer independent; run the whole model (--no-split)";
          check_failure = msg.str();
          halt();
          return;
        }
        if (keep_meshes_)
          for (int k = 0; k < n; ++k)
            merged_meshes_[k] = std::move(*snaps[k].mesh);
        if (on_step) on_step(m);
        if (on_state && state_every > 0 && m.step % state_every == 0) {
          SimulationState st;
          const SimulationState& s0 = *snaps.front().state;
          st.stage = s0.stage, st.step_in_stage = s0.step_in_stage, st.step_counter = s0.step_counter;
          for (const Snapshot& sn : snaps)
            add_counters(st.report, sn.state->report), st.parts.push_back(std::move(*sn.state));
          st.report.seconds = resumed_seconds_ + seconds_since(t0);
          st.report.column_clearance = min_clearance_;
          on_state(st);
        }
      } catch (...) {
        callback_error = std::current_exception();
        halt();
      }
    }
  };

  std::vector<std::thread> threads;
  for (int k = 0; k < n; ++k)
    threads.emplace_back([&, k] {
      Part& part = *parts_[k];
      try {
        reports[k] = part.sim->run(
            [&](const StepRecord& r) { last_record[k] = r; },
            [&](const SimulationState& s) {
              Snapshot snap{.record = std::move(last_record[k]), .x = s.x, .state = {}, .mesh = {}};
              if (state_every > 0 && s.step_counter % state_every == 0) snap.state = s;
              if (keep_meshes_)  // built here, in this part's thread, from its state
                snap.mesh = harness_mesh(*part.sim, part.layout, s.step_counter, snap.record.pick);
              std::unique_lock lock(mutex);
              merged_cv.wait(lock, [&] {
                return halted || s.step_counter > stop_at || s.step_counter - merged_step <= kLeadSteps;
              });
              if (halted || s.step_counter > stop_at) {
                part.sim->request_stop();
                return;
              }
              queues[k].push_back(std::move(snap));
              last_pushed[k] = s.step_counter;
              if (s.step_counter >= stop_at) part.sim->request_stop();
              merge_ready();
            },
            1);
      } catch (...) {
        errors[k] = std::current_exception();
        reports[k].completed = false;
        std::lock_guard lock(mutex);
        halt();
        return;
      }
      if (reports[k].completed || reports[k].failure == "stopped") return;
      // This part failed after its last recorded step: the others go on to it, then stop.
      std::lock_guard lock(mutex);
      stop_at = std::min(stop_at, last_pushed[k]);
      for (int j = 0; j < n; ++j)
        if (last_pushed[j] >= stop_at) parts_[j]->sim->request_stop();
      merged_cv.notify_all();
      merge_ready();
    });
  for (std::thread& t : threads)
    t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  if (callback_error) std::rethrow_exception(callback_error);

  RunReport rep;
  rep.completed = check_failure.empty();
  rep.failure = check_failure;
  // The part that failed first (at the earliest step) says why; the others only stopped because of it.
  int first_failed = -1;
  for (int k = 0; k < n; ++k)
    if (!reports[k].completed && reports[k].failure != "stopped" &&
        (first_failed < 0 || last_pushed[k] < last_pushed[first_failed]))
      first_failed = k;
  for (int k = 0; k < n; ++k) {
    const RunReport& r = reports[k];
    rep.completed = rep.completed && r.completed;
    if (k == first_failed && rep.failure.empty()) {
      std::ostringstream msg;
      msg << "warp column " << parts_[k]->column + 1 << " (heddles";
      for (int g : parts_[k]->heddles)
        msg << ' ' << case_.heddle_number(g);
      msg << "): " << r.failure;
      rep.failure = msg.str();
    }
    const int steps = rep.steps;
    add_counters(rep, r);
    rep.steps = k == 0 ? r.steps : std::min(steps, r.steps);
  }
  if (!rep.completed && rep.failure.empty()) rep.failure = "stopped";
  rep.seconds = resumed_seconds_ + seconds_since(t0);
  rep.column_clearance = min_clearance_;
  return rep;
}

}  // namespace heddle::full
