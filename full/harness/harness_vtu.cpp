#include "full/harness/harness_vtu.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace heddle::full {

namespace {

Eigen::Vector3d position(const Eigen::VectorXd& x, int node) {
  return x.segment<3>(BeamModel::dof(node, 0));
}

int nearest_node(const Beam& beam, const Eigen::VectorXd& x, const Eigen::Vector3d& p) {
  int best = beam.nodes.front();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int n : beam.nodes) {
    const double d2 = (position(x, n) - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = n;
  }
  return best;
}

}  // namespace

NodeContacts node_contacts(const BeamModel& model, const Eigen::VectorXd& x,
                           const std::vector<ContactState>& states) {
  const int nn = model.node_count();
  NodeContacts c{.force = std::vector<Eigen::Vector3d>(nn, Eigen::Vector3d::Zero()),
                 .normal_force = std::vector<double>(nn, 0.0),
                 .gap = std::vector<double>(nn, std::numeric_limits<double>::quiet_NaN()),
                 .count = std::vector<int>(nn, 0)};
  const int nb = static_cast<int>(model.beams().size());
  for (const ContactState& s : states) {
    if (s.beam_a < 0 || s.beam_a >= nb || s.beam_b < 0 || s.beam_b >= nb)
      throw std::invalid_argument("node_contacts: a contact state names a beam the model does not have");
    const Eigen::Vector3d on_b = s.normal_force * s.normal + s.friction_force;
    const int na = nearest_node(model.beams()[s.beam_a], x, s.point);
    const int nb_node = nearest_node(model.beams()[s.beam_b], x, s.point);
    for (const auto& [node, f] : {std::pair{na, Eigen::Vector3d(-on_b)}, std::pair{nb_node, on_b}}) {
      c.force[node] += f;
      c.normal_force[node] += s.normal_force;
      c.gap[node] = std::isnan(c.gap[node]) ? s.gap : std::min(c.gap[node], s.gap);
      ++c.count[node];
    }
  }
  return c;
}

results::PolylineMesh harness_mesh(const BeamModel& model, const HarnessLayout& layout,
                                   const Eigen::VectorXd& x, const std::vector<ContactState>& states,
                                   int step, int pick) {
  if (layout.beams.size() != model.beams().size() || x.size() != model.dof_count())
    throw std::invalid_argument("harness_mesh: layout, model and state do not match");
  const int nn = model.node_count();
  const Eigen::VectorXd& X = model.reference();
  const NodeContacts c = node_contacts(model, x, states);

  results::PolylineMesh m;
  m.comment = " heddle harness, step " + std::to_string(step) + ", pick " + std::to_string(pick) + ". part:";
  for (PartKind k : {PartKind::cord, PartKind::rod, PartKind::strut, PartKind::ring, PartKind::yarn})
    m.comment.append(" ").append(std::to_string(static_cast<int>(k))).append(" ").append(to_string(k));
  m.comment += "; heddle and yarn 1-based, -1 when not one (docs/results.md) ";
  results::DataArray radius{.name = "radius"}, displacement{.name = "displacement", .components = 3};
  results::DataArray force{.name = "contact_force", .components = 3};
  results::DataArray normal{.name = "contact_normal_force"}, gap{.name = "contact_gap"};
  results::DataArray count{.name = "contact_count", .int32 = true};
  m.points.resize(nn);
  radius.values.resize(nn), displacement.values.resize(3 * nn), force.values.resize(3 * nn);
  for (int n = 0; n < nn; ++n) {
    m.points[n] = position(x, n);
    for (int k = 0; k < 3; ++k) {
      displacement.values[3 * n + k] = x[BeamModel::dof(n, k)] - X[BeamModel::dof(n, k)];
      force.values[3 * n + k] = c.force[n][k];
    }
  }
  normal.values = c.normal_force, gap.values = c.gap;
  count.values.assign(c.count.begin(), c.count.end());

  results::DataArray beam_id{.name = "beam", .int32 = true}, heddle{.name = "heddle", .int32 = true};
  results::DataArray yarn{.name = "yarn", .int32 = true}, part{.name = "part", .int32 = true};
  for (std::size_t b = 0; b < layout.beams.size(); ++b) {
    const LayoutBeam& lb = layout.beams[b];
    const Beam& beam = model.beams()[b];
    m.lines.push_back(beam.nodes);
    for (int n : beam.nodes)
      radius.values[n] = lb.spec.radius;
    beam_id.values.push_back(static_cast<double>(b));
    heddle.values.push_back(lb.heddle >= 0 ? lb.heddle + 1 : -1);
    yarn.values.push_back(lb.yarn >= 0 ? lb.yarn + 1 : -1);
    part.values.push_back(static_cast<int>(lb.kind));
  }
  for (results::DataArray* a : {&radius, &displacement, &force, &normal, &gap, &count})
    m.point_data.push_back(std::move(*a));
  for (results::DataArray* a : {&beam_id, &heddle, &yarn, &part})
    m.cell_data.push_back(std::move(*a));
  m.field_data = {{.name = "step", .values = {static_cast<double>(step)}, .int32 = true},
                  {.name = "pick", .values = {static_cast<double>(pick)}, .int32 = true},
                  {.name = "TimeValue", .values = {static_cast<double>(step)}}};
  return m;
}

results::PolylineMesh harness_mesh(const HarnessSimulation& sim, const HarnessLayout& layout, int step,
                                   int pick) {
  return harness_mesh(sim.model(), layout, sim.state(), sim.contact().states(sim.state()), step, pick);
}

results::PolylineMesh harness_mesh(const SplitHarnessSimulation& sim, int step, int pick) {
  results::PolylineMesh all;
  int beams = 0;
  for (int k = 0; k < sim.parts(); ++k) {
    const results::PolylineMesh* kept = sim.reported_mesh(k);
    results::PolylineMesh m = kept ? *kept : harness_mesh(sim.part(k), sim.layout(k), step, pick);
    const int offset = static_cast<int>(all.points.size());
    for (results::DataArray& a : m.cell_data)
      for (double& v : a.values)
        if (a.name == "beam")
          v += beams;
        else if ((a.name == "heddle" || a.name == "yarn") && v > 0)
          v = sim.heddles(k)[static_cast<int>(v) - 1] + 1;
    beams += static_cast<int>(m.lines.size());
    for (std::vector<int>& line : m.lines) {
      for (int& p : line)
        p += offset;
      all.lines.push_back(std::move(line));
    }
    all.points.insert(all.points.end(), m.points.begin(), m.points.end());
    if (k == 0) {
      all.point_data = std::move(m.point_data), all.cell_data = std::move(m.cell_data);
      all.field_data = std::move(m.field_data), all.comment = std::move(m.comment);
      continue;
    }
    for (std::size_t a = 0; a < m.point_data.size(); ++a)
      all.point_data[a].values.insert(all.point_data[a].values.end(), m.point_data[a].values.begin(),
                                      m.point_data[a].values.end());
    for (std::size_t a = 0; a < m.cell_data.size(); ++a)
      all.cell_data[a].values.insert(all.cell_data[a].values.end(), m.cell_data[a].values.begin(),
                                     m.cell_data[a].values.end());
  }
  return all;
}

}  // namespace heddle::full
