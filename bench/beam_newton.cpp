// Benchmark: Newton solve of a long cantilever (default 2,000 elements) under large deflection.
// Prints assembly time per element, factorization and solve times, iterations (docs/benchmarks.md).

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "full/model/beam_model.hpp"
#include "full/model/beam_term.hpp"
#include "full/model/loads.hpp"
#include "full/solver/load_path.hpp"

using namespace heddle::full;

int main(int argc, char** argv) {
  CLI::App app{"heddle-bench-beam: Newton solve of a long cantilever under a large dead tip load"};
  int elements = 2000;
  double K = 10;
  bool displacement_newton = false;
  app.add_option("--elements,-N", elements, "3-node elements")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--load,-K", K, "K = P L^2 / (E I)")->check(CLI::Range(1e-3, 100.0))->capture_default_str();
  app.add_flag("--displacement-newton", displacement_newton, "plain Newton instead of the mixed (MIP) tangent");
  CLI11_PARSE(app, argc, argv);

  BeamModel model;
  const double L = 1.0;
  const SectionMoments s = SectionMoments::circle(1e-3);
  const int p = model.add_property("beam", s, {.young = 210e9, .poisson = 0.3});
  const Beam beam = model.add_straight_beam("beam", {0, 0, 0}, {L, 0, 0}, {0, 1, 0}, elements, p);
  BeamTerm internal(model, !displacement_newton);
  NodalLoadTerm load({{BeamModel::dof(beam.nodes.back(), 1), K * 210e9 * s.I1 / (L * L)}});
  StaticProblem problem(model.dof_count(), L);
  problem.add_term(internal);
  problem.add_term(load);
  for (int c = 0; c < kNodeDofs; ++c) problem.prescribe(c, model.reference()[c]);
  NewtonSolver newton(problem, {.max_iterations = 60});
  LoadPath path(newton, {.initial_step = 0.1, .max_step = 0.25});

  Eigen::VectorXd x = model.reference();
  const auto t0 = std::chrono::steady_clock::now();
  const PathResult res = path.follow(x, 0, 1);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const SolverTimings& t = newton.timings();
  const SparseLinearSolver& ls = newton.linear_solver();
  std::printf("cantilever: %d elements, %d DOFs, K = %g, %s Newton\n", elements, model.dof_count(), K,
              displacement_newton ? "displacement" : "mixed (MIP)");
  std::printf("  completed            %s\n", res.completed ? "yes" : "NO");
  std::printf("  load steps           %d (cut-backs %d)\n", res.steps, res.cutbacks);
  std::printf("  Newton iterations    %d\n", res.iterations);
  std::printf("  wall time            %.3f s\n", wall);
  std::printf("  assembly             %.3f s total, %.3f us per element per assembly (%d assemblies)\n",
              t.assembly_seconds, 1e6 * t.assembly_seconds / (double(t.assemblies) * elements), t.assemblies);
  std::printf("  symbolic analysis    %.4f s (%d)\n", ls.analyze_seconds, ls.analyses);
  std::printf("  factorization        %.4f s total, %.3f ms each (%d, %s)\n", ls.factorize_seconds,
              1e3 * ls.factorize_seconds / std::max(1, ls.factorizations), ls.factorizations, ls.method());
  std::printf("  solve                %.4f s total, %.3f ms each\n", ls.solve_seconds,
              1e3 * ls.solve_seconds / std::max(1, ls.factorizations));
  std::printf("  tip w/L              %.6f\n", x[BeamModel::dof(beam.nodes.back(), 1)] / L);
  return res.completed ? 0 : 1;
}
