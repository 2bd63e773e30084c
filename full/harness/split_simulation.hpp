#pragma once
/// \file split_simulation.hpp
/// A harness run split by warp column: each column (its heddles and their yarns) is its own
/// HarnessSimulation, and the columns are solved side by side, one thread each. A column may run up
/// to kLeadSteps steps ahead of the slowest: where one column has a hard step (a minute of retries)
/// the others go on instead of waiting for it, so the cores stay busy (with one thread per column
/// meeting at every step, a quarter of the cores' time went idle on interlock-28, measured).
/// Steps are merged, checked and reported in order once every column has them.
///
/// Why it is exact: two parts that do not touch exchange no force, so while no part of one column
/// touches a part of another, the whole harness's residual is block-diagonal over the columns and
/// its solution is the columns' solutions side by side. The mesh is the same: a column case keeps
/// the whole board, so its yarns are meshed as in the whole case (column_case). What the split saves:
/// a column's difficult step is cut back alone instead of with every other column, each Newton
/// iteration factorizes a column's matrix instead of the whole harness's, and the columns run on
/// all cores.
///
/// What is checked: at every recorded step (from the columns' states at that step), the smallest surface
/// distance between any two beams of different columns (node polylines, bounding boxes first). The run stops,
/// with a report naming the two beams and the point, when it is not positive: from there the split no longer
/// describes the harness, and the whole model must be run (`heddle simulate --no-split`).
/// RunReport::column_clearance gives the smallest distance seen.
///
/// Example:
///   SplitHarnessSimulation sim(c, {});
///   RunReport rep = sim.run([](const StepRecord& s) { print(s); });   // s has every heddle

#include <memory>
#include <string>
#include <vector>

#include "full/harness/harness_simulation.hpp"
#include "src/harness/harness_case.hpp"
#include "src/harness/harness_layout.hpp"
#include "src/results/vtu_writer.hpp"

namespace heddle::full {

/// The closest approach of two beams of different parts.
struct PartClearance {
  double distance = 0;  ///< surface to surface [m] (negative: overlapping)
  std::string beam_a, beam_b;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< midpoint of the two axis points [m]
};

/// Smallest surface distance between beams of different models at states x, looking only at pairs
/// of node-polyline segments closer than `within` [m] (otherwise distance = within, no names).
PartClearance part_clearance(const std::vector<const BeamModel*>& models,
                             const std::vector<const Eigen::VectorXd*>& states, double within);

class SplitHarnessSimulation {
 public:
  using StepCallback = HarnessSimulation::StepCallback;
  using StateCallback = HarnessSimulation::StateCallback;

  /// One part per warp column of c (warp_columns). Throws InputError when a column's starting
  /// configuration cannot be built (build_layout).
  SplitHarnessSimulation(const HarnessCase& c, HarnessRunSettings settings = {});
  /// Per part: the Newton settings' trace for that part (settings.newton.trace is not shared
  /// between threads). Call before run().
  void set_trace(int part, std::function<void(int, const Eigen::VectorXd&, const Eigen::VectorXd&)> trace);
  ~SplitHarnessSimulation();

  /// As HarnessSimulation::run, with records and states of the whole harness (a state's parts
  /// hold the columns' states), each once every column has that step. When a column fails, the
  /// others run on to its last step and stop there; the records and states are then the same as
  /// if the columns had gone in lockstep, but the report's counters also hold what the columns that
  /// were ahead did past that step.
  RunReport run(const StepCallback& on_step = {}, const StateCallback& on_state = {}, int state_every = 0);
  /// Continues from a state of this split (its parts, one per column). Throws std::invalid_argument
  /// when it does not fit.
  void resume_from(const SimulationState& state);

  int parts() const { return static_cast<int>(parts_.size()); }
  const HarnessSimulation& part(int k) const { return *parts_[k]->sim; }
  const HarnessLayout& layout(int k) const { return parts_[k]->layout; }
  /// Indices in the whole case of part k's heddles, in the part's order.
  const std::vector<int>& heddles(int k) const { return parts_[k]->heddles; }
  int column(int k) const { return parts_[k]->column; }
  int planned_steps() const { return parts_.front()->sim->planned_steps(); }
  int dof_count() const;
  /// With `on`, each column builds its mesh (harness_mesh) at every step in its own thread, and
  /// harness_mesh(split, ...) gives the mesh of the step being reported instead of the columns'
  /// current states (which may be ahead). Call before run().
  void keep_meshes(bool on) { keep_meshes_ = on; }
  /// Column k's mesh at the step last reported, or null (keep_meshes off, or before the first step).
  const results::PolylineMesh* reported_mesh(int k) const {
    return k < static_cast<int>(merged_meshes_.size()) && !merged_meshes_[k].lines.empty()
               ? &merged_meshes_[k]
               : nullptr;
  }
  /// How many steps a column may be ahead of the slowest one.
  static constexpr int kLeadSteps = 100;
  /// Smallest surface distance between two columns over the recorded steps so far [m], or
  /// kClearanceWithin when never closer.
  double min_clearance() const { return min_clearance_; }
  static constexpr double kClearanceWithin = 5e-3;

 private:
  struct Part {
    int column = 0;
    std::vector<int> heddles;
    HarnessCase c;
    HarnessLayout layout;
    HarnessRunSettings settings;
    std::unique_ptr<HarnessSimulation> sim;
  };
  const HarnessCase& case_;
  std::vector<std::unique_ptr<Part>> parts_;
  double resumed_seconds_ = 0;
  int resumed_step_ = 0;  // the step a resumed run starts after
  bool keep_meshes_ = false;
  std::vector<results::PolylineMesh> merged_meshes_;  // per column, at the step last reported
  double min_clearance_ = kClearanceWithin;
};

}  // namespace heddle::full
