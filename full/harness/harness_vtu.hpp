#pragma once
/// \file harness_vtu.hpp
/// The harness at one step as a polyline mesh for ParaView (src/results/vtu_writer.hpp): one
/// polyline cell per beam through its nodes, with the arrays docs/results.md lists.
///
/// Contact at the nodes: each contact element (ContactTerm::states) acts on its two beams at the
/// point between its particles; it is given, on each of the two beams, to the node of that beam
/// nearest to that point. A node then carries the sum of the contact forces (normal and friction)
/// acting on its beam from the elements given to it, the sum of their normal forces, the smallest
/// of their gaps (NaN when none), and their count. Summed over all nodes the forces cancel
/// (action and reaction), and over one beam they are the beam's total contact force.
///
/// Example:
///   VtuSeries series{.dir = out};
///   sim.run([&](const StepRecord& s) {
///     append_to_series(series, s.step, s.step, harness_mesh(sim, layout, s.step, s.pick));
///   });

#include <Eigen/Core>
#include <vector>

#include "full/contact/contact_term.hpp"
#include "full/harness/harness_simulation.hpp"
#include "full/harness/split_simulation.hpp"
#include "full/model/beam_model.hpp"
#include "src/harness/harness_layout.hpp"
#include "src/results/vtu_writer.hpp"

namespace heddle::full {

struct NodeContacts {
  std::vector<Eigen::Vector3d> force;  ///< on the node's beam [N]
  std::vector<double> normal_force;    ///< sum of N >= 0 [N]
  std::vector<double> gap;             ///< smallest gap [m], NaN without contact element
  std::vector<int> count;              ///< contact elements given to the node
};

/// Contact per node of the model at positions x (the rule above).
NodeContacts node_contacts(const BeamModel& model, const Eigen::VectorXd& x,
                           const std::vector<ContactState>& states);

/// The mesh of state x: beams of `layout` (same order as the model's beams), contact `states`;
/// field data step and pick.
results::PolylineMesh harness_mesh(const BeamModel& model, const HarnessLayout& layout,
                                   const Eigen::VectorXd& x, const std::vector<ContactState>& states,
                                   int step, int pick);

/// The same for the simulation's current (last converged) state.
results::PolylineMesh harness_mesh(const HarnessSimulation& sim, const HarnessLayout& layout, int step,
                                   int pick);

/// The whole harness of a split run: its columns' meshes one after the other, with `heddle` and
/// `yarn` numbered as in the whole case and `beam` counted over all columns.
results::PolylineMesh harness_mesh(const SplitHarnessSimulation& sim, int step, int pick);

}  // namespace heddle::full
