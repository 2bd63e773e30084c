#include "full/verify/beam_cases.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "full/model/beam_model.hpp"
#include "full/model/beam_term.hpp"
#include "full/model/loads.hpp"
#include "src/core/stopwatch.hpp"

namespace heddle::full {

namespace {

constexpr double kLength = 1.0;
constexpr double kYoung = 210e9;

struct StraightBeam {
  BeamModel model;
  int root = 0, tip = 0;
  double EI = 0;
};

StraightBeam straight_beam(int elements, double slenderness, double poisson) {
  if (elements < 1) throw std::invalid_argument("elements must be >= 1");
  if (!(slenderness > 1)) throw std::invalid_argument("slenderness must be > 1");
  StraightBeam b;
  const SectionMoments s = SectionMoments::circle(kLength / slenderness);
  const int p = b.model.add_property("beam", s, {.young = kYoung, .poisson = poisson});
  const Beam beam = b.model.add_straight_beam("beam", {0, 0, 0}, {kLength, 0, 0}, {0, 1, 0}, elements, p);
  b.root = beam.nodes.front();
  b.tip = beam.nodes.back();
  b.EI = equivalent_stiffness(b.model.properties()[p].material, s).EI1;
  return b;
}

void clamp(StaticProblem& problem, const BeamModel& model, int node) {
  for (int c = 0; c < kNodeDofs; ++c)
    problem.prescribe(BeamModel::dof(node, c), model.reference()[BeamModel::dof(node, c)]);
}

NewtonSettings verification_newton() {
  NewtonSettings s;
  s.residual_tolerance = 1e-10;
  s.increment_tolerance = 1e-10;
  return s;
}

}  // namespace

CantileverResult run_cantilever(const CantileverSpec& spec) {
  if (!(spec.load > 0) || spec.load > kMaxElasticaLoad)
    throw std::invalid_argument("load K must be in (0, " + std::to_string(kMaxElasticaLoad) + "]");
  const auto t0 = std::chrono::steady_clock::now();
  CantileverResult res;
  res.spec = spec;
  res.reference = cantilever_elastica(spec.load);

  StraightBeam b = straight_beam(spec.elements, spec.slenderness, spec.poisson);
  const double P = spec.load * b.EI / (kLength * kLength);
  BeamTerm internal(b.model);
  NodalLoadTerm load({{BeamModel::dof(b.tip, 1), P}});
  StaticProblem problem(b.model.dof_count(), kLength);
  problem.add_term(internal);
  problem.add_term(load);
  clamp(problem, b.model, b.root);

  NewtonSolver newton(problem, verification_newton());
  LoadPath path(newton, {.initial_step = 0.1, .max_step = 0.25});
  Eigen::VectorXd x = b.model.reference();
  res.path = path.follow(x, 0, 1);

  const Eigen::Vector3d r = x.segment<3>(BeamModel::dof(b.tip, 0));
  const Eigen::Vector3d d1 = x.segment<3>(BeamModel::dof(b.tip, 3));
  res.fe = {r.y() / kLength, (kLength - r.x()) / kLength, std::atan2(-d1.x(), d1.y())};
  res.seconds = heddle::seconds_since(t0);
  return res;
}

RollupResult run_rollup(const RollupSpec& spec) {
  if (!(spec.fraction > 0) || spec.fraction > 1.5)
    throw std::invalid_argument("fraction F must be in (0, 1.5]");
  const auto t0 = std::chrono::steady_clock::now();
  RollupResult res;
  res.spec = spec;
  res.reference = rollup_circle(spec.fraction);

  StraightBeam b = straight_beam(spec.elements, spec.slenderness, spec.poisson);
  const double M = spec.fraction * 2 * std::numbers::pi * b.EI / kLength;
  BeamTerm internal(b.model);
  EndMomentTerm moment({{b.tip, Eigen::Vector3d::UnitZ(), M}}, b.model.reference());
  StaticProblem problem(b.model.dof_count(), kLength);
  problem.add_term(internal);
  problem.add_term(moment);
  clamp(problem, b.model, b.root);

  NewtonSolver newton(problem, verification_newton());
  // Keep each step under ~30° of tip rotation so the predictor stays useful.
  LoadPath path(newton, {.initial_step = 0.05, .max_step = 0.08 / spec.fraction});
  Eigen::VectorXd x = b.model.reference();
  res.path = path.follow(x, 0, 1);

  const Eigen::Vector3d r = x.segment<3>(BeamModel::dof(b.tip, 0));
  res.x_over_L = r.x() / kLength;
  res.y_over_L = r.y() / kLength;
  res.tip_error_over_L =
      std::hypot(res.x_over_L - res.reference.x_over_L, res.y_over_L - res.reference.y_over_L);
  res.seconds = heddle::seconds_since(t0);
  return res;
}

}  // namespace heddle::full
