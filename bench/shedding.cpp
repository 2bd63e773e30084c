// Benchmark: the full reference simulation of a harness case (default cases/interlock-28), as
// `heddle simulate` runs it, with the figures of the run: wall time, steps, Newton iterations,
// cut-backs, and where the time goes (assembly, contact regeneration, linear solver split into
// analysis, factorization and solve). A run that stops early still prints its figures, with where
// it stopped. docs/benchmarks.md has the measured numbers.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "full/harness/harness_simulation.hpp"
#include "full/harness/split_simulation.hpp"
#include "src/core/input_error.hpp"
#include "src/core/stopwatch.hpp"
#include "src/harness/case_reader.hpp"
#include "src/harness/harness_layout.hpp"
#include "src/harness/loom_card.hpp"

using namespace heddle;

int main(int argc, char** argv) {
  CLI::App app{"heddle-bench-shedding: time the full shedding simulation of a case"};
  std::string case_file = "cases/interlock-28/case.toml";
  int last_pick = -1;
  bool progress = false, no_split = false;
  std::string unsymmetric = "automatic";
  app.add_option("case", case_file, "case file")->capture_default_str();
  app.add_option("--last-pick", last_pick, "stop after this pick (default: the whole card)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--progress", progress, "a line per step on stderr");
  app.add_option("--unsymmetric", unsymmetric,
                 "unsymmetric tangents: automatic (block LU on the 9 x 9 node blocks, KLU where it cannot "
                 "pivot), gmres (on the symmetric part's LDLt), klu or umfpack")
      ->check(CLI::IsMember({"automatic", "gmres", "klu", "umfpack"}))
      ->capture_default_str();
  app.add_flag("--no-split", no_split,
               "one model for a case of several warp columns (default: one per column, side by side, as "
               "heddle simulate runs it)");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto t0 = SteadyClock::now();
    HarnessCase c = read_case(case_file);
    c.card = read_loom_card(c.loom_card_path);
    check_card_heddles(c.card, c.heddle_count());
    full::HarnessRunSettings settings;
    settings.last_pick = last_pick;
    using Unsymmetric = full::SparseLinearSolver::Unsymmetric;
    settings.newton.unsymmetric_solver = unsymmetric == "gmres"     ? Unsymmetric::gmres_on_symmetric_part
                                         : unsymmetric == "klu"     ? Unsymmetric::klu
                                         : unsymmetric == "umfpack" ? Unsymmetric::umfpack
                                                                    : Unsymmetric::automatic;
    const bool split = !no_split && warp_columns(c).size() > 1;
    const HarnessLayout layout = split ? HarnessLayout{} : build_layout(c);
    std::unique_ptr<full::HarnessSimulation> whole;
    std::unique_ptr<full::SplitHarnessSimulation> parts;
    if (split)
      parts = std::make_unique<full::SplitHarnessSimulation>(c, settings);
    else
      whole = std::make_unique<full::HarnessSimulation>(c, layout, settings);
    const int planned = split ? parts->planned_steps() : whole->planned_steps();
    const double setup = seconds_since(t0);
    auto on_step = [&](const full::StepRecord& s) {
      if (progress)
        std::fprintf(stderr, "step %d (pick %d) %d iterations %d cut-backs %.1f s\n", s.step, s.pick,
                     s.iterations, s.cutbacks, s.seconds);
    };
    const full::RunReport r = split ? parts->run(on_step) : whole->run(on_step);
    const double wall = seconds_since(t0);
    std::printf("case %s: %d heddles, %d DOFs, %d planned steps (transition + %d picks x %d)\n",
                c.name.c_str(), c.heddle_count(), r.dofs, planned,
                planned / std::max(1, c.shed.steps_per_shed), c.shed.steps_per_shed);
    if (split)
      std::printf(
          "split into %d warp columns solved side by side; smallest clearance between columns %.3f mm\n",
          parts->parts(), 1e3 * r.column_clearance);
    std::printf("completed: %s%s%s\n", r.completed ? "yes" : "no", r.completed ? "" : ", ",
                r.failure.c_str());
    std::printf("wall time %.1f s (set-up %.2f s), recorded steps %d, Newton iterations %d, cut-backs %d\n",
                wall, setup, r.steps, r.iterations, r.cutbacks);
    std::printf("per iteration %.1f ms; per step %.2f s\n", 1e3 * r.seconds / std::max(1, r.iterations),
                r.seconds / std::max(1, r.steps));
    std::printf(
        "assembly %.1f s, contact regeneration %.1f s, linear solver %.1f s (analysis %.1f s in %d, "
        "factorization %.1f s in %d, solve %.1f s with %d GMRES iterations, %d LU fallbacks)\n",
        r.assembly_seconds, r.contact_seconds, r.factorization_seconds, r.analyze_seconds, r.analyses,
        r.factorize_seconds, r.factorizations, r.solve_seconds, r.krylov_iterations, r.lu_fallbacks);
    return r.completed ? 0 : 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "heddle-bench-shedding: %s\n", e.what());
    return 2;
  }
}
