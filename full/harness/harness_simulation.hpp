#pragma once
/// \file harness_simulation.hpp
/// The full reference simulation of a harness (seed §5 and §6): the finite element model built from
/// a layout, and the stage driver
///
///     settle (loads ramped on the starting configuration) → transition (offsets removed, default
///     10 steps) → pick 1 … N (each loom-card row, default 100 steps per shed)
///
/// with a heddle-top force for every heddle at every step.
///
/// Model: every layout beam becomes a beam of 3-node director elements; junctions are rigid
/// (JunctionTerm); contact between any two beams except two parts of one heddle (ContactTerm, μ of
/// the case); supports as in seed §4: heddle tops fully prescribed (position follows the lift,
/// directors held), heddle bottoms pulled by the spring towards its anchor, yarn fabric ends fully
/// held, let-off ends held in y and z under the warp tension along x.
///
/// Each step is one Newton solve from the previous state, cut back into sub-steps when it fails;
/// when even the smallest sub-step fails, the run stops with a report (stage, pick, step, residual
/// history) and `completed = false`.
///
/// Example:
///   HarnessSimulation sim(c, build_layout(c), {});
///   RunReport rep = sim.run([](const StepRecord& s) { print(s); });

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "full/contact/contact_term.hpp"
#include "full/harness/harness_terms.hpp"
#include "full/model/beam_model.hpp"
#include "full/model/beam_term.hpp"
#include "full/solver/load_path.hpp"
#include "full/solver/newton.hpp"
#include "src/core/stopwatch.hpp"
#include "src/harness/harness_case.hpp"
#include "src/harness/harness_layout.hpp"

namespace heddle::full {

/// How a step's Newton solves treat friction and the contact set (HarnessRunSettings).
struct SolveStrategy {
  int friction_secant_after = 8;  ///< ContactSettings::secant_slip_after (-1: never)
  int max_regenerations = 8;      ///< ContactSettings::max_regenerations (0: no limit)
  /// NewtonSettings::damping_after and damping (-1: the run's own), and the iteration limit
  /// (0: the run's own).
  int damping_after = -1;
  double damping = 1;
  int max_iterations = 0;
  /// StabilizationTerm's c [N/m] (0: none): a drag against each free node's motion over the solve.
  double stabilization = 0;
  /// NewtonSettings::stagnation_window (0: each solve runs to its iteration limit, as the retries
  /// do: the one that converges often creeps, at 39 iterations on column 1, pick 10, step 59).
  int stagnation_window = 0;
};

struct HarnessRunSettings {
  /// Residual within 1e-5 of the force scale, the spring force plus the warp tension unless
  /// newton.force_scale is set (a few 1e-5 N against heddle forces of 0.1 to 1 N, where
  /// the stiff steel parts leave a round-off floor near 1e-6 of it), increments within 10 nm.
  /// A solve stuck at the iteration limit within 10 times the residual criterion (a limit cycle of
  /// a few 1e-5 to 1e-4 N, from contact onset or a stick/slip switch on a fixed contact set) is
  /// accepted at its best iterate and counted in RunReport::relaxed_solves. 40 iterations: once the
  /// friction secant is on (friction_secant_after) a solve converges linearly, and 25 left some
  /// just above the relaxed level, to be finished by the next step (measured on column 8).
  /// A first try's solve that has not halved its smallest residual in 15 iterations stops there
  /// (NewtonSettings::stagnation_window; the retries run to the limit, SolveStrategy): where a
  /// contact set circles at a few 0.01 N it would not converge by its 40th either. Columns 1 and 3
  /// to pick 10: 5,924 and 6,869 Newton iterations instead of 6,529 and 7,759, forces within 1.4 mN
  /// (with a window of 10: 6,061 and 6,504, but 17 cut-backs instead of 13 on column 1; 20: 6,122
  /// and 7,097; 30: 6,469 and 7,677; docs/harness-model.md, eighteenth session).
  NewtonSettings newton{.max_iterations = 40,
                        .residual_tolerance = 1e-5,
                        .increment_tolerance = 1e-8,
                        .relaxed_acceptance = 10,
                        .stagnation_window = 15};
  int settle_steps = 4;           ///< load-ramp steps on the starting configuration
  int max_cutbacks_per_step = 8;  ///< sub-step halvings before a step is given up
  /// ... on its first try, after which the step goes to its retries (retry_strategies), which keep
  /// max_cutbacks_per_step. A first try that fails at the whole sub-step and at its half seldom
  /// converges at a smaller one: on interlock-28 at steps 59 and 62 of the picks where four heddles
  /// of a column go down together, it went on to 1/8 and failed there again after 144 to 238
  /// Newton iterations, and the retry without a limit on regenerations then converged in 33 to 161.
  /// Columns 1, 3, 5 and 7 to pick 10: 24,019 Newton iterations instead of 26,184, forces within
  /// 2.2 mN (0 beyond 1 mN on columns 1, 5 and 7; no cut-back at all on the first try: 6,010 and
  /// 7,383 on columns 1 and 5 instead of 5,702 and 7,045; two: 5,854 and 7,310). The whole card:
  /// 164,589 instead of 168,379, efforts within 2.5 mN (docs/harness-model.md, twenty-fourth session).
  int first_try_cutbacks = 1;
  /// ... or this many failed sub-steps in a row once a sub-step of the step has converged, and the
  /// step goes to its retries (StepSettings::max_failures_after_progress; 0: no such limit). On
  /// interlock-28's column 1, pick 10, steps 59 and 62 (heddles 1 to 4 going down together from all
  /// up), a sub-step converged at 1/8 of the step, and from there every try failed down to 1/256
  /// before its retry; with the limit at 2, those steps took 656 and 415 Newton iterations instead
  /// of 1,456 and 1,651, converged on the same retry and gave the same efforts.csv to the last
  /// digit (docs/harness-model.md, sixteenth session).
  int max_failures_after_progress = 2;
  /// Start each solve from the last converged state moved on by the stage's motion over its last
  /// step (the secant predictor, StepSettings::extrapolate), instead of from that state; a solve
  /// that fails from the predictor is tried once from the state itself before any cut-back.
  bool predictor = true;
  double blocked_tolerance = 5e-3;  ///< eyelet farther than this from its target: blocked [m]
  /// Largest prescribed motion of one solve [m]: a step that moves a heddle top or a yarn end
  /// farther is solved in that many sub-steps (outputs stay per step).
  double max_motion_per_solve = 1e-3;
  /// Contact search distance beyond the two radii [m]; 0: twice max_motion_per_solve, so that a part
  /// that moves through another within one Newton correction (capped at max_motion_per_solve plus
  /// the smallest radius) is still found, and pushed back to its remembered side (contact_term.hpp).
  double contact_margin = 0;
  /// Mixed-integration-point Newton for the beams (beam_term.hpp).
  bool mixed_newton = true;
  /// Contact regenerations per Newton solve before the set is kept (contact_term.hpp); 0: no limit.
  /// The limit stops Newton cycling between two sets that each call for the other. Without it,
  /// column 1's first 40 steps take about a third fewer Newton iterations and renew far fewer kept
  /// sets at convergence, but with interlock-28's own card column 1 then cycles at pick 2, step 1
  /// (the residual stuck at 0.40 N) where with the limit it goes on (docs/harness-model.md, eighth
  /// session).
  int max_regenerations = 8;
  /// Contact elements are regenerated at a Newton iteration only while the last correction moved
  /// some node by more than this fraction of the smallest radius (ContactSettings::settle_fraction;
  /// 2.5e-5 m for the 0.25 mm wires). At 1e-2, the contact term's default, the T = 1.5 N, H = 50 mm
  /// heddle check circled with period 3 between renewed sets at step 14 of 20; at 0.1 it completes,
  /// and the other checks give the same forces to 1e-5 N in fewer iterations (docs/verification.md,
  /// eleventh session). 0.2 (5e-5 m) since the twenty-second session: interlock-28's whole card
  /// (measured before that session's finer yarn zone) then takes 183,997 Newton iterations instead
  /// of 191,125 and 606 cut-backs instead of 651, its contact regeneration time falls by a sixth,
  /// and the paper comparison moves by at most 0.7 mN on the levels and 2 mN on the block totals
  /// (docs/harness-model.md, twenty-second session).
  double contact_settle_fraction = 0.2;
  /// Quadratic onset of the normal law, g0 / allowed penetration (contact_term.hpp). Over the whole
  /// allowed penetration (1) rather than a quarter of it: a light contact between two yarns of one
  /// column (a few 10 mN, where Newton's corrections are 20 to 30 μm) sat in a 6 μm onset and Newton
  /// circled open / 0.03 N / 0.8 N there, stopping interlock-28's column 8 in pick 4; single-heddle
  /// takes 12 % more iterations with it (docs/harness-model.md, seventh session).
  double regularization_fraction = 1;
  /// Penalty before adaptation [N/m] (0: the contact term's default, 1e-3 E_min R_min).
  double initial_penalty = 0;
  /// Friction's stick zone as a fraction of the pair's smaller radius (12.5 μm for the 0.25 mm
  /// steel wires): a contact point slides once it has slipped that far. With the tangential
  /// stiffness tied to the normal penalty instead (0 here), the stick zone was μ N / k, nanometres,
  /// and Newton turned round every change of slip direction (docs/harness-model.md, Status).
  double friction_slip_fraction = 0.05;
  /// From this Newton iteration of a solve on, friction's tangent in slip has the secant along the
  /// slip direction (ContactSettings::secant_slip_after): on column 1 a yarn resting in a heddle's
  /// ring flipped between slip one way and slip the other every iterate, the heddle swinging
  /// 0.13 mm along x. From the first iteration, the transition took 3 to 4 times the iterations.
  int friction_secant_after = 8;
  /// ... counted again from a renewal of the contact set at a converged iterate
  /// (ContactSettings::secant_restarts_at_refresh). Interlock-28's eight columns through pick 4:
  /// 14,136 Newton iterations instead of 14,859, forces within 1.5 mN (docs/harness-model.md,
  /// seventeenth session).
  bool friction_secant_restarts_at_refresh = true;
  /// A step that still fails after its cut-backs is tried again from its start with each of these
  /// in turn until one converges (RunReport::retried_steps, StepRecord::retried); one that does not
  /// differ from the first try in what the model uses is skipped (the secant without friction; set
  /// all to the first try's to turn retries off).
  /// Measured on interlock-28 (docs/harness-model.md, ninth session): friction's secant crawls where
  /// the true state slides with a slowly turning direction (column 1, pick 7, step 99: converged with
  /// the law's own tangent); some steps cycle between contact sets at 8 regenerations and converge
  /// at 16 (column 4, pick 29, step 98; column 1, pick 10, step 67), others not at 16 but at 32 or
  /// without a limit (column 4, pick 34, step 65; column 1, pick 10, step 69).
  /// The last, a relaxed Newton (corrections scaled by 0.3 from the 10th iteration, up to 300
  /// iterations): interlock-28's column 1 at pick 6, step 66, where yarns 2 and 3 lie side by side
  /// behind the eyelets along 80 contact points that open and close from one iterate to the next;
  /// the first three retries circle there at 0.01 to 3 N, damped it converges in 132 iterations
  /// (docs/harness-model.md, twelfth session).
  /// Two stabilized retries (StabilizationTerm, c = 1 and 10 N/m; each step's largest drag is
  /// reported): column 1 at pick 15, step 79 converged at 1 N/m (drag 8.5e-5 N), column 4 at pick
  /// 34, step 83 only at 10 N/m (drag 7.4e-3 N; docs/harness-model.md, thirteenth session).
  /// The one without a limit on regenerations comes first (since the seventeenth session; it was
  /// third): on the whole card it is the one that most often converges, and columns 1 and 3 to pick
  /// 10 then take 6,684 and 6,654 Newton iterations instead of 7,494 and 7,464, with the same
  /// efforts.csv to the last digit (docs/harness-model.md, seventeenth session).
  /// The stabilized ones come next (since the twenty-first session; they were last). On the whole
  /// card the steps that fail their first try took 58,038 Newton iterations in that order, 26 % of
  /// the card's: the secant-free and 16-regeneration retries converged 2 times in 42 tries, the
  /// damped one 15 times in 20 at 740 iterations each, and at the five steps 62 of picks 15 to 33
  /// every one failed (2,700 iterations) before the drag of 1 N/m converged in 5 to 7. In this order
  /// they take 30,184 and the card 191,125 instead of 219,283, with the same paper comparison to the
  /// printed digit (docs/harness-model.md, twenty-first session).
  std::array<SolveStrategy, 6> retry_strategies = {
      {{.friction_secant_after = 8, .max_regenerations = 0},
       {.friction_secant_after = 8, .max_regenerations = 8, .stabilization = 1},
       {.friction_secant_after = 8, .max_regenerations = 8, .stabilization = 10},
       {.friction_secant_after = -1, .max_regenerations = 8},
       {.friction_secant_after = 8, .max_regenerations = 16},
       {.friction_secant_after = 8,
        .max_regenerations = 8,
        .damping_after = 10,
        .damping = 0.3,
        .max_iterations = 300}}};
  /// After a stabilized retry converged, its drag is released at the step's end by at most this many
  /// more solves (pseudo-time continuation: the anchor follows the state, c halves; release_drag in
  /// harness_simulation.cpp), so that the step ends at an equilibrium; 0: the step keeps its drag.
  int stabilization_releases = 30;
  /// Keep contact sides at beam ends joined by a junction (the end zone without sides only at free
  /// ends; DetectionSettings::joined_ends). Off: with it column 1 keeps yarn 2 out of heddle 4's
  /// strut window, as it should, but interlock-28 stopped in its transition (column 2) and column 1
  /// took 1.7 times the iterations (docs/harness-model.md, fifth session).
  bool sides_at_joined_ends = false;
  /// Penalty growth per solve at most this factor (the contact term's default is 100). On
  /// interlock-28's column 1 the first solve of pick 2 found yarn 1 0.064 mm deep in heddle 1's
  /// lower ring; raising its penalty 13 times at once gave 290 N of residual and the run stopped.
  double max_penalty_growth = 2;
  /// Hold each heddle bottom in x and y at its hole (a lower guide board, as looms have under the
  /// harness); the spring still pulls it down. Without it a heddle is a pendulum whose sideways
  /// stiffness (spring force / length, a few N/m) Newton overshoots into the yarns.
  bool guide_bottoms = true;
  /// Hold the let-off end's directors, their twist only with yarn_ends_pinned (a creel that keeps
  /// the yarn from spinning about its axis).
  /// Free, the 0.85 m span behind the eyelets has a torsional stiffness of about 4e-7 N m/rad at the
  /// default torsion factor, the order of the frictional torques μ N r; on interlock-28's column 1
  /// Newton turned that end by ±0.15 rad between iterates (docs/harness-model.md, Status).
  bool hold_letoff_directors = true;
  /// At both yarn ends hold only the directors' twist about the yarn (seed §4: the ends' displacements
  /// are locked, not their rotations), instead of every director component. Clamped, each end has a
  /// bending boundary layer √(EI/T) long that the 50 mm far elements cannot follow: their nodal
  /// directors zigzag, and the check at an 80 mm lift over 200 mm read 1 % higher (+1.89 % against
  /// +0.92 % pinned, T = 0.8 N; docs/verification.md).
  bool yarn_ends_pinned = true;
  /// With guide_bottoms, also hold each bottom's directors (the guide stops the heddle spinning
  /// about its axis, which only the cord's torsion resists). With both holds two-heddles takes 495
  /// Newton iterations instead of 1,399 and single-heddle 3,263 instead of 4,284 (Status).
  bool hold_bottom_directors = true;
  /// Keep each yarn inside its heddle's eyelet: a contact normal between a yarn and its own
  /// heddle's rings that points against the outward direction from the eyelet's centre is flipped
  /// (DetectionSettings::enclosures), as a real closed eyelet keeps its yarn.
  bool enclose_yarns = true;
  int first_pick = 1, last_pick = -1;  ///< 1-based range of picks to run (-1: to the end)
};

/// One converged step.
struct StepRecord {
  int step = 0;  ///< counts transition and shedding steps from 1
  int pick = 0;  ///< 0 during the transition
  int step_in_stage = 0, stage_steps = 0;
  std::vector<int> target;           ///< per heddle: 1 up, 0 down (the current pick's row)
  std::vector<double> z_top;         ///< prescribed top height [m]
  std::vector<double> force;         ///< vertical reaction at the top [N]
  std::vector<double> eyelet_error;  ///< eyelet height minus where a free heddle would put it [m]
  /// Per heddle: how far inside the eyelet its yarn's axis is where it crosses the heddle, the
  /// smaller of its heights below the upper ring's crown and above the lower one's (axis to axis)
  /// [m]; negative when the yarn has left the eyelet (HarnessSimulation::yarn_eyelet_margin).
  std::vector<double> yarn_margin;
  int iterations = 0, cutbacks = 0, contacts = 0;
  int relaxed = 0;  ///< solves of this step accepted at the relaxed residual (NewtonSettings)
  /// The largest drag force of StabilizationTerm on one DOF at this step's converged state [N]; 0
  /// unless the step converged on a stabilized retry.
  double stabilization_force = 0;
  int retried = 0;  ///< 0: converged at the first try; k: on the k-th of HarnessRunSettings::retry_strategies
  double seconds = 0;
};

struct RunReport {
  bool completed = false;
  std::string failure;  ///< where and why the run stopped, with the residual history
  int steps = 0, iterations = 0, cutbacks = 0;
  int relaxed_solves = 0;  ///< solves accepted at the relaxed residual (NewtonSettings::relaxed_acceptance)
  int retried_steps = 0;   ///< steps that converged only on a retry (retry_strategies)
  /// A run split by warp column (split_simulation.hpp): the smallest surface distance between two
  /// columns over its recorded steps [m], capped at the distance looked at; -1: not split.
  double column_clearance = -1;
  double seconds = 0;
  double assembly_seconds = 0, contact_seconds = 0, factorization_seconds = 0;
  /// Linear-solver detail: symbolic analyses (a new sparsity pattern), numeric factorizations, and
  /// the split of factorization_seconds.
  int analyses = 0, factorizations = 0, krylov_iterations = 0, lu_fallbacks = 0;
  double analyze_seconds = 0, factorize_seconds = 0, solve_seconds = 0;
  int dofs = 0;
};

/// Everything a run carries from one recorded step to the next: with it, a new HarnessSimulation of
/// the same case continues exactly where the one that saved it was (checkpoint and resume).
struct SimulationState {
  int stage = 0;          ///< 0 settle, 1 transition, 2 + k: the k-th pick run
  int step_in_stage = 0;  ///< steps of that stage done
  int step_counter = 0;   ///< recorded steps so far (StepRecord::step of the last one)
  RunReport report;       ///< counters and timings so far
  Eigen::VectorXd x;
  /// The converged state one step before x in the same stage (empty at a stage's start): the
  /// stage's motion, for StabilizationTerm.
  Eigen::VectorXd x_previous;
  ContactMemory contact;
  /// A run split into independent parts (SplitHarnessSimulation): each part's state, in order;
  /// x and contact are then empty.
  std::vector<SimulationState> parts;
};

class HarnessSimulation {
 public:
  using StepCallback = std::function<void(const StepRecord&)>;
  using StateCallback = std::function<void(const SimulationState&)>;

  HarnessSimulation(const HarnessCase& c, const HarnessLayout& layout, HarnessRunSettings settings = {});
  ~HarnessSimulation();

  /// Runs every stage; calls `on_step` after each converged step, and `on_state` after every
  /// `state_every`-th recorded step (0: never) with the state to resume from.
  RunReport run(const StepCallback& on_step = {}, const StateCallback& on_state = {}, int state_every = 0);
  /// The next run() continues from `state` (a state of this case, from on_state) instead of the
  /// start. Throws std::invalid_argument when the state does not fit the model.
  void resume_from(const SimulationState& state);

  const BeamModel& model() const { return model_; }
  const Eigen::VectorXd& state() const { return x_; }
  const ContactTerm& contact() const { return *contact_; }
  /// Total steps the run will take (transition plus shedding).
  int planned_steps() const;
  /// For heddle k at state x: the height of its yarn's axis, where the yarn crosses the eyelet's
  /// x (linear between the yarn's nodes), below the upper ring's crown and above the lower ring's,
  /// whichever is smaller [m]. Negative: the yarn is above or below its eyelet.
  double yarn_eyelet_margin(int k, const Eigen::VectorXd& x) const;
  /// Heddle whose part beam b is (-1 for a yarn).
  int heddle_of_beam(int b) const { return heddle_of_beam_[b]; }
  /// Asks a run() in progress (on another thread) to stop before its next step; it then returns
  /// with completed = false and failure "stopped".
  void request_stop() { stop_ = true; }

 private:
  struct Stage;
  bool run_stage(Stage& stage, int first_step, RunReport& rep, const StepCallback& on_step);
  /// Holds a yarn end's directors: all of them, or only the twist (HarnessRunSettings::yarn_ends_pinned).
  void hold_yarn_end_directors(StaticProblem& p, int node) const;

  SimulationState resume_;  // stage 0, step 0: from the start
  int stage_index_ = 0;     // of the stage being run
  StateCallback on_state_;
  int state_every_ = 0;
  SteadyClock::time_point run_started_;

  const HarnessCase& case_;
  const HarnessLayout& layout_;
  HarnessRunSettings settings_;
  BeamModel model_;
  std::vector<Beam> beams_;
  std::vector<int> heddle_of_beam_;
  std::vector<int> top_node_, bottom_node_, crown_up_, crown_down_;
  std::vector<int> fabric_node_, letoff_node_;
  std::vector<int> yarn_of_heddle_;  // model beam of the yarn through each heddle (-1: none)
  std::unique_ptr<BeamTerm> beam_term_;
  std::unique_ptr<ContactTerm> contact_;
  std::unique_ptr<JunctionTerm> junctions_;
  Eigen::VectorXd x_;
  Eigen::VectorXd x_previous_;  // SimulationState::x_previous
  int step_counter_ = 0;
  std::atomic<bool> stop_{false};
  std::vector<double> eyelet_offset_;  // top height minus eyelet-centre height, reference [m]
};

}  // namespace heddle::full
