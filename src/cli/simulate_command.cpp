#include "src/cli/simulate_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "full/harness/harness_checkpoint.hpp"
#include "full/harness/harness_simulation.hpp"
#include "full/harness/harness_vtu.hpp"
#include "full/harness/split_simulation.hpp"
#include "src/core/atomic_file.hpp"
#include "src/core/input_error.hpp"
#include "src/core/read_file.hpp"
#include "src/core/stopwatch.hpp"
#include "src/harness/case_reader.hpp"
#include "src/harness/harness_layout.hpp"
#include "src/harness/isolated_heddle.hpp"
#include "src/harness/loom_card.hpp"
#include "src/results/report_html.hpp"

namespace heddle::cli {

namespace {

using nlohmann::json;

struct SimulateOptions {
  std::string case_file;
  std::string out_dir;
  std::string loom_card;
  std::string resume;  // folder of a run to continue
  bool quiet = false;
  bool trace_newton = false;  // DIR/newton-trace.tsv
  bool no_split = false;      // one model even when the case has several warp columns
  std::string columns;        // --columns: the warp columns to run, "1,4" or "2-5" (empty: all)
  int first_pick = 1, last_pick = -1;
  int checkpoint_every = 20;
  int vtu_every = 10;  // 0: no ParaView series
};

constexpr const char* kCheckpointName = "checkpoint.bin";

/// `--trace-newton`: one line per Newton iterate, streamed (a log, like the progress on stderr):
/// where the residual is largest, which node the last correction moved farthest, and which contact
/// point's forces changed most since the last iterate. Solves are numbered from 1; iteration 0 is a
/// solve's starting point. docs/simulate.md reads one.
class NewtonTrace {
 public:
  void open(const std::filesystem::path& path, const full::BeamModel& model,
            const full::ContactTerm& contact) {
    file_.reset(std::fopen(path.c_str(), "w"));
    if (!file_) throw std::runtime_error("cannot write " + path.string());
    model_ = &model;
    contact_ = &contact;
    beam_of_node_.assign(model.node_count(), 0);
    for (std::size_t b = 0; b < model.beams().size(); ++b)
      for (int n : model.beams()[b].nodes)
        beam_of_node_[n] = static_cast<int>(b);
    std::fprintf(file_.get(),
                 "solve\titeration\tresidual_N\tlargest_node_force_N\tat_beam\tat_x_mm\tat_z_mm\t"
                 "correction_mm\tcorrection_beam\tcontact_change_N\tcontact_pair\tcontact_x_mm\t"
                 "contact_gap_um\tcontact_N\tcontact_sliding\n");
  }
  void operator()(int iteration, const Eigen::VectorXd& x, const Eigen::VectorXd& r) {
    if (!file_) return;
    if (iteration == 0) ++solve_, previous_ = x;
    int worst = 0, moved = 0;
    double force = 0, move = 0;
    for (int n = 0; n < model_->node_count(); ++n) {
      const double f = r.segment<3>(9 * n).norm(), d = (x - previous_).segment<3>(9 * n).norm();
      if (f > force) force = f, worst = n;
      if (d > move) move = d, moved = n;
    }
    std::fprintf(file_.get(), "%d\t%d\t%.6e\t%.6e\t%s\t%.3f\t%.3f\t%.6f\t%s\t", solve_, iteration, r.norm(),
                 force, name_of(worst), 1e3 * x[9 * worst], 1e3 * x[9 * worst + 2], 1e3 * move,
                 iteration == 0 ? "-" : name_of(moved));
    write_contact_change(iteration, x);
    previous_ = x;
  }

 private:
  // The point whose normal plus friction force changed most since the last iterate of the solve;
  // "-" at a solve's start and where the contact set changed in between (no pairing).
  void write_contact_change(int iteration, const Eigen::VectorXd& x) {
    std::vector<full::ContactState> now = contact_->states(x);
    const std::uint64_t revision = contact_->coupling_revision();
    std::size_t best = now.size();
    double change = -1;
    if (iteration > 0 && revision == revision_ && now.size() == before_.size())
      for (std::size_t i = 0; i < now.size(); ++i) {
        const double d = std::abs(now[i].normal_force - before_[i].normal_force) +
                         (now[i].friction_force - before_[i].friction_force).norm();
        if (d > change) change = d, best = i;
      }
    if (best == now.size()) {
      std::fprintf(file_.get(), "-\t-\t-\t-\t-\t-\n");
    } else {
      const full::ContactState& c = now[best];
      const auto& beams = model_->beams();
      std::fprintf(file_.get(), "%.6e\t%s / %s\t%.3f\t%.3f\t%.6e\t%d\n", change, beams[c.beam_a].name.c_str(),
                   beams[c.beam_b].name.c_str(), 1e3 * c.point.x(), 1e6 * c.gap, c.normal_force,
                   c.sliding ? 1 : 0);
    }
    before_ = std::move(now);
    revision_ = revision;
  }
  const char* name_of(int node) const { return model_->beams()[beam_of_node_[node]].name.c_str(); }
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file_;
  const full::BeamModel* model_ = nullptr;
  const full::ContactTerm* contact_ = nullptr;
  std::vector<int> beam_of_node_;
  Eigen::VectorXd previous_;
  std::vector<full::ContactState> before_;
  std::uint64_t revision_ = 0;
  int solve_ = 0;
};

/// efforts.csv, steps.csv, summary.json and report.html (the page from the same data as `heddle report DIR`;
/// none without a step), each atomically.
void write_results(const std::filesystem::path& out, const std::string& efforts, const std::string& steps,
                   const json& summary) {
  write_file_atomically(out / "efforts.csv", efforts);
  write_file_atomically(out / "steps.csv", steps);
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  if (efforts.find('\n') + 1 == efforts.size()) return;  // the header alone
  write_file_atomically(out / "report.html",
                        results::report_html(results::parse_efforts_csv(efforts, "efforts.csv"),
                                             results::parse_summary(summary, "summary.json")));
}

/// Per pick and heddle: the force at the open shed (last step of the pick), the largest force
/// during the change, and whether the eyelet got where the top says.
struct PickHeddle {
  double open_force = 0, peak_force = -INFINITY, position_error = 0;
  double yarn_margin = INFINITY;  // smallest over the pick's steps [m]
  int peak_step = 0;
};

/// One row per step and heddle, the heddle by its number in the case (a run of some warp columns
/// keeps the case's numbers).
std::string efforts_csv(const HarnessCase& c, const std::vector<full::StepRecord>& steps) {
  std::ostringstream out;
  out.precision(10);
  out << "step,pick,heddle,target,z_top_m,force_N\n";
  for (const full::StepRecord& s : steps)
    for (std::size_t k = 0; k < s.force.size(); ++k)
      out << s.step << ',' << s.pick << ',' << c.heddle_number(static_cast<int>(k)) << ',' << s.target[k]
          << ',' << s.z_top[k] << ',' << s.force[k] << '\n';
  return out.str();
}

/// One row per step: what the solver needed for it (docs/results.md). For a run split by warp
/// column the counts are summed over the columns, retried is the largest retry of any column, and
/// seconds is the wall time from the step before to this one.
std::string steps_csv(const std::vector<full::StepRecord>& steps) {
  std::ostringstream out;
  out.precision(6);
  out << "step,pick,step_in_pick,iterations,cutbacks,retried,relaxed,contacts,stabilization_force_N,"
         "seconds\n";
  for (const full::StepRecord& s : steps)
    out << s.step << ',' << s.pick << ',' << s.step_in_stage << ',' << s.iterations << ',' << s.cutbacks
        << ',' << s.retried << ',' << s.relaxed << ',' << s.contacts << ',' << s.stabilization_force << ','
        << s.seconds << '\n';
  return out.str();
}

/// `--columns`: a comma-separated list of warp column numbers (1-based) and ranges "a-b", each one
/// the case has; returned ascending without repeats.
std::vector<int> parse_columns(const std::string& text, const std::vector<int>& available) {
  std::string have;
  for (int col : available)
    have += (have.empty() ? "" : " ") + std::to_string(col + 1);
  auto fail = [&](const std::string& why) {
    throw InputError("", 0, "--columns",
                     "\"" + text + "\": " + why + " (the case has warp columns " + have + ")");
  };
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      fail("\"" + s + "\" is not a column number");
    return std::stoi(s);
  };
  std::vector<int> out;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    const auto dash = item.find('-');
    const int a = number(item.substr(0, dash));
    const int b = dash == std::string::npos ? a : number(item.substr(dash + 1));
    if (b < a) fail("the range " + item + " runs backwards");
    for (int col = a; col <= b; ++col) {
      if (std::find(available.begin(), available.end(), col - 1) == available.end())
        fail("no warp column " + std::to_string(col));
      out.push_back(col);
    }
  }
  if (out.empty() || text.back() == ',') fail("give one or more column numbers, as in 1,4 or 2-5");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Each heddle's isolated level (isolated_heddle.hpp), once per run: summary.json is rewritten at
/// every checkpoint.
std::vector<IsolatedHeddle> isolated_levels(const HarnessCase& c, const HarnessLayout& layout) {
  std::vector<IsolatedHeddle> out;
  for (int k = 0; k < c.heddle_count(); ++k)
    out.push_back(isolated_heddle(c, layout, k));
  return out;
}

/// "warp columns 2, 5" / "warp column 4" / "all warp columns".
std::string columns_text(const std::vector<int>& columns) {
  if (columns.empty()) return "all warp columns";
  std::string s = columns.size() == 1 ? "warp column" : "warp columns";
  for (std::size_t k = 0; k < columns.size(); ++k)
    s += (k ? ", " : " ") + std::to_string(columns[k]);
  return s;
}

/// The warp columns the run's case carries, 1-based.
json columns_json(const HarnessCase& c) {
  json out = json::array();
  for (int col : warp_columns(c))
    out.push_back(col + 1);
  return out;
}

json summary_json(const HarnessCase& c, const std::vector<IsolatedHeddle>& isolated,
                  const std::vector<full::StepRecord>& steps, const full::RunReport& rep,
                  double blocked_tolerance) {
  const int nh = c.heddle_count();
  std::vector<std::vector<PickHeddle>> picks(c.card.picks() + 1, std::vector<PickHeddle>(nh));
  std::vector<bool> finished(c.card.picks() + 1, false);  // the pick's last step converged
  std::vector<double> drag(c.card.picks() + 1, 0.0);      // largest stabilization force [N]
  int stabilized = 0;
  for (const full::StepRecord& s : steps) {
    finished[s.pick] = finished[s.pick] || s.step_in_stage == s.stage_steps;
    drag[s.pick] = std::max(drag[s.pick], s.stabilization_force);
    stabilized += s.stabilization_force > 0;
    for (int k = 0; k < nh; ++k) {
      PickHeddle& p = picks[s.pick][k];
      if (s.force[k] > p.peak_force) p.peak_force = s.force[k], p.peak_step = s.step;
      if (k < static_cast<int>(s.yarn_margin.size()))
        p.yarn_margin = std::min(p.yarn_margin, s.yarn_margin[k]);
      if (s.step_in_stage == s.stage_steps) p.open_force = s.force[k], p.position_error = s.eyelet_error[k];
    }
  }
  json per_pick = json::array();
  int blocked = 0, out_of_eyelet = 0;
  for (int pick = 1; pick <= c.card.picks(); ++pick) {
    if (!finished[pick]) continue;
    json heddles = json::array();
    for (int k = 0; k < nh; ++k) {
      const PickHeddle& p = picks[pick][k];
      const bool reached = std::abs(p.position_error) <= blocked_tolerance;
      blocked += !reached;
      out_of_eyelet += p.yarn_margin < 0;
      heddles.push_back(
          {{"heddle", c.heddle_number(k)},
           {"target", c.card.rows[pick - 1][k]},
           {"open_shed_force_N", p.open_force},
           {"peak_force_N", p.peak_force},
           {"isolated_force_N", c.card.rows[pick - 1][k] ? isolated[k].force_up : isolated[k].force_down},
           {"peak_step", p.peak_step},
           {"reached", reached},
           {"position_error_m", p.position_error},
           {"yarn_margin_m", std::isfinite(p.yarn_margin) ? json(p.yarn_margin) : json(nullptr)}});
    }
    per_pick.push_back({{"pick", pick}, {"stabilization_force_N", drag[pick]}, {"heddles", heddles}});
  }
  return {{"case", c.name},
          {"case_file", c.file},
          {"loom_card", c.card.source},
          {"heddles", nh},
          {"columns", columns_json(c)},
          {"picks", c.card.picks()},
          {"completed", rep.completed},
          {"failure", rep.failure},
          {"blocked_tolerance_m", blocked_tolerance},
          {"blocked", blocked},
          {"yarns_out_of_eyelet", out_of_eyelet},
          {"stabilized_steps", stabilized},
          {"per_pick", per_pick},
          {"run",
           {{"seconds", rep.seconds},
            {"steps", rep.steps},
            {"newton_iterations", rep.iterations},
            {"cutbacks", rep.cutbacks},
            {"relaxed_solves", rep.relaxed_solves},
            {"retried_steps", rep.retried_steps},
            {"column_clearance_m", rep.column_clearance >= 0 ? json(rep.column_clearance) : json(nullptr)},
            {"assembly_seconds", rep.assembly_seconds},
            {"contact_seconds", rep.contact_seconds},
            {"linear_solver_seconds", rep.factorization_seconds},
            {"linear_solver",
             {{"dofs", rep.dofs},
              {"analyses", rep.analyses},
              {"factorizations", rep.factorizations},
              {"krylov_iterations", rep.krylov_iterations},
              {"lu_fallbacks", rep.lu_fallbacks},
              {"analyze_seconds", rep.analyze_seconds},
              {"factorize_seconds", rep.factorize_seconds},
              {"solve_seconds", rep.solve_seconds}}}}}};
}

int run_simulate(const SimulateOptions& opt) {
  SimulateOptions o = opt;
  namespace fs = std::filesystem;
  // --resume DIR: the case, card, pick range and output folder come from DIR's checkpoint; a CASE,
  // --loom-card or --out given as well must agree with it.
  std::optional<full::HarnessCheckpoint> ck;
  if (!o.resume.empty()) {
    const fs::path file = fs::path(o.resume) / kCheckpointName;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError(file.string(), 0, "--resume",
                       "no checkpoint here (a run writes one every --checkpoint-every steps)");
    ck = full::decode_checkpoint(read_file_bytes(file, "--resume", "checkpoint"), file.string());
    if (!o.out_dir.empty() && fs::weakly_canonical(o.out_dir) != fs::weakly_canonical(o.resume))
      throw InputError("", 0, "--out", "a resumed run writes into its own folder " + o.resume);
    if (!o.case_file.empty() && fs::weakly_canonical(o.case_file) != fs::weakly_canonical(ck->case_file))
      throw InputError(o.case_file, 0, "case", "the checkpoint in " + o.resume + " is of " + ck->case_file);
    if (!o.loom_card.empty() && fs::weakly_canonical(o.loom_card) != fs::weakly_canonical(ck->card_file))
      throw InputError(o.loom_card, 0, "--loom-card",
                       "the checkpoint in " + o.resume + " ran " + ck->card_file);
    o.out_dir = o.resume, o.case_file = ck->case_file, o.loom_card = ck->card_file;
    o.first_pick = ck->first_pick, o.last_pick = ck->last_pick;
  }
  if (o.case_file.empty()) throw InputError("", 0, "case", "give a case file, or --resume DIR");
  if (o.out_dir.empty()) throw InputError("", 0, "--out", "give the output folder");

  const std::string case_bytes = read_file_bytes(o.case_file, "case", "case file");
  HarnessCase c = read_case_text(case_bytes, o.case_file);
  const fs::path card_file = o.loom_card.empty() ? fs::path(c.loom_card_path) : fs::path(o.loom_card);
  c.card = read_loom_card(card_file);
  check_card_heddles(c.card, c.heddle_count());
  if (o.last_pick > c.card.picks())
    throw InputError("", 0, "--last-pick",
                     "the card has " + std::to_string(c.card.picks()) + " picks, asked for " +
                         std::to_string(o.last_pick));
  const std::uint64_t case_hash = full::content_hash(case_bytes);
  // The card by its rows (whatever its format and comments): what the run depends on.
  const std::uint64_t card_hash = full::content_hash(loom_card_csv(c.card));
  if (ck && (ck->case_hash != case_hash || ck->card_hash != card_hash))
    throw InputError(ck->case_hash != case_hash ? o.case_file : card_file.string(), 0, "--resume",
                     "the file changed since the checkpoint in " + o.resume + " was written");
  // --columns: the case cut down to those warp columns' heddles and yarns, the board and the
  // meshing of the whole case kept (column_case), so each column solves as in the whole run.
  std::vector<int> columns =
      o.columns.empty() ? std::vector<int>{} : parse_columns(o.columns, warp_columns(c));
  if (ck) {
    if (!o.columns.empty() && columns != ck->columns)
      throw InputError("", 0, "--columns",
                       "the checkpoint in " + o.resume + " ran " + columns_text(ck->columns));
    columns = ck->columns;
  }
  if (!columns.empty()) {
    std::vector<int> index;
    for (int col : columns)
      index.push_back(col - 1);
    c = columns_case(c, index);
  }
  // Several warp columns: one model per column, solved side by side (split_simulation.hpp), unless
  // --no-split; a resumed run keeps the way it was started.
  const bool split = ck ? !ck->state.parts.empty() : (!o.no_split && warp_columns(c).size() > 1);
  const HarnessLayout layout = split ? HarnessLayout{} : build_layout(c);
  const std::vector<IsolatedHeddle> isolated = isolated_levels(c, split ? build_layout(c) : layout);

  full::HarnessRunSettings settings;
  settings.first_pick = o.first_pick, settings.last_pick = o.last_pick;
  std::unique_ptr<full::HarnessSimulation> whole;
  std::unique_ptr<full::SplitHarnessSimulation> parts;
  std::vector<NewtonTrace> traces(split ? warp_columns(c).size() : 1);
  if (split) {
    parts = std::make_unique<full::SplitHarnessSimulation>(c, settings);
    if (o.trace_newton)
      for (int k = 0; k < parts->parts(); ++k)
        parts->set_trace(k, std::ref(traces[k]));
  } else {
    if (o.trace_newton) settings.newton.trace = std::ref(traces[0]);
    whole = std::make_unique<full::HarnessSimulation>(c, layout, settings);
  }
  const int dofs = split ? parts->dof_count() : whole->model().dof_count();
  if (ck && ck->dofs != dofs)
    throw InputError(
        o.resume + "/" + kCheckpointName, 0, "--resume",
        "the checkpoint has " + std::to_string(ck->dofs) + " DOFs, this case builds " + std::to_string(dofs));
  fs::create_directories(o.out_dir);
  const fs::path out(o.out_dir);
  if (o.trace_newton) {
    if (!split) traces[0].open(out / "newton-trace.tsv", whole->model(), whole->contact());
    for (int k = 0; split && k < parts->parts(); ++k)
      traces[k].open(out / ("newton-trace-column-" + std::to_string(parts->column(k) + 1) + ".tsv"),
                     parts->part(k).model(), parts->part(k).contact());
  }

  std::vector<full::StepRecord> steps;
  if (ck) {
    steps = ck->records;
    if (split)
      parts->resume_from(ck->state);
    else
      whole->resume_from(ck->state);
    // A kill during an atomic write leaves its temporary behind (the result itself is intact).
    remove_stale_temporaries(out);
    remove_stale_temporaries(out / "vtu");
  }
  const int planned = split ? parts->planned_steps() : whole->planned_steps();
  const int first_step = steps.empty() ? 0 : steps.back().step;
  // ParaView series: every vtu_every-th step and the last one (kept aside until a later step
  // replaces it, so that a run that stops still ends its series on its last converged step). A
  // resumed run lists the files already written up to its checkpoint's step.
  results::VtuSeries series = ck ? results::resume_series(out, first_step) : results::VtuSeries{.dir = out};
  std::optional<results::PolylineMesh> unsaved;
  int unsaved_step = 0;
  const auto t0 = SteadyClock::now();
  const bool tty = isatty(fileno(stderr)) != 0;
  if (ck && !o.quiet)
    std::fprintf(stderr, "%s: resuming after step %d of %d from %s\n", c.name.c_str(), first_step, planned,
                 (out / kCheckpointName).c_str());
  auto on_step = [&](const full::StepRecord& s) {
    steps.push_back(s);
    if (o.vtu_every > 0) {
      const auto tv = SteadyClock::now();
      results::PolylineMesh mesh = split ? full::harness_mesh(*parts, s.step, s.pick)
                                         : full::harness_mesh(*whole, layout, s.step, s.pick);
      if (s.step % o.vtu_every == 0 || s.step == planned) {
        append_to_series(series, s.step, s.step, mesh);
        unsaved.reset();
      } else {
        unsaved = std::move(mesh), unsaved_step = s.step;
        series.seconds += seconds_since(tv);
      }
    }
    if (o.quiet) return;
    // On a terminal one line rewritten in place; in a log a line every 10 steps, at stage ends, and
    // for every step that was retried or took more than kSlowStep (where a long run spends its time).
    constexpr double kSlowStep = 30;  // [s]
    const bool notable = s.retried > 0 || s.seconds > kSlowStep;
    if (!tty && s.step % 10 != 0 && s.step_in_stage != s.stage_steps && !notable) return;
    const double elapsed = seconds_since(t0);
    const double left = elapsed / std::max(1, s.step - first_step) * (planned - s.step);
    std::string extra;
    if (notable) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "; this step %.0f s", s.seconds);
      extra = buf;
      if (s.retried > 0) {
        std::snprintf(buf, sizeof buf, ", retry %d", s.retried);
        extra += buf;
      }
      if (s.stabilization_force > 0) {
        std::snprintf(buf, sizeof buf, ", drag left %.1e N", s.stabilization_force);
        extra += buf;
      }
    }
    std::fprintf(
        stderr,
        tty ? "\r%s step %d/%d (%s %d/%d): %d iterations, %d cut-backs%s, %.0f s, about %.0f s left   "
            : "%s step %d/%d (%s %d/%d): %d iterations, %d cut-backs%s, %.0f s, about %.0f s left\n",
        c.name.c_str(), s.step, planned, s.pick == 0 ? "transition" : "pick",
        s.pick == 0 ? s.step_in_stage : s.pick, s.pick == 0 ? s.stage_steps : c.card.picks(), s.iterations,
        s.cutbacks, extra.c_str(), elapsed, left);
  };
  // Every checkpoint also refreshes the results so far, so a long run can be looked at while it goes.
  auto on_state = [&](const full::SimulationState& state) {
    full::HarnessCheckpoint now{.case_file = fs::absolute(o.case_file).string(),
                                .case_hash = case_hash,
                                .card_file = fs::absolute(card_file).string(),
                                .card_hash = card_hash,
                                .first_pick = o.first_pick,
                                .last_pick = o.last_pick,
                                .columns = columns,
                                .dofs = dofs,
                                .state = state,
                                .records = steps};
    write_file_atomically(out / kCheckpointName, full::encode_checkpoint(now));
    full::RunReport partial = state.report;
    partial.failure = "running: checkpoint after step " + std::to_string(state.step_counter);
    write_results(out, efforts_csv(c, steps), steps_csv(steps),
                  summary_json(c, isolated, steps, partial, settings.blocked_tolerance));
  };
  if (split && !o.quiet && !ck)
    std::fprintf(stderr, "%s: %d warp columns solved side by side, %d DOFs in all (--no-split: one model)\n",
                 c.name.c_str(), parts->parts(), dofs);
  if (split) parts->keep_meshes(o.vtu_every > 0);
  const full::RunReport rep = split ? parts->run(on_step, on_state, o.checkpoint_every)
                                    : whole->run(on_step, on_state, o.checkpoint_every);
  if (!o.quiet && tty) std::fprintf(stderr, "\n");
  if (unsaved) append_to_series(series, unsaved_step, unsaved_step, *unsaved);
  const auto tr = SteadyClock::now();
  write_results(out, efforts_csv(c, steps), steps_csv(steps),
                summary_json(c, isolated, steps, rep, settings.blocked_tolerance));
  if (!o.quiet && !steps.empty())
    std::fprintf(stderr, "report: %s (%.2f s)\n", (out / "report.html").c_str(), seconds_since(tr));
  if (!o.quiet && !series.entries.empty())
    std::fprintf(stderr, "ParaView series: %s, %zu steps, %.1f MB, %.1f s to build and write\n",
                 (out / series.pvd_name).c_str(), series.entries.size(), series.bytes_written / 1e6,
                 series.seconds);
  if (!rep.completed) {
    std::fprintf(stderr,
                 "heddle simulate: the run stopped: %s\n(results up to the last converged step are in %s)\n",
                 rep.failure.c_str(), o.out_dir.c_str());
    return kExitFailure;
  }
  std::error_code ec;
  fs::remove(out / kCheckpointName, ec);  // finished: nothing to resume
  if (!o.quiet)
    std::fprintf(stderr, "%s: %d steps, %d Newton iterations, %d cut-backs in %.1f s; results in %s\n",
                 c.name.c_str(), rep.steps, rep.iterations, rep.cutbacks, rep.seconds, o.out_dir.c_str());
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, int* status) {
  auto* sim =
      app.add_subcommand("simulate", "Full reference simulation of a harness case: heddle efforts per step");
  auto o = std::make_shared<SimulateOptions>();
  sim->add_option("case", o->case_file, "case file (TOML, docs/case-format.md); not needed with --resume");
  sim->add_option(
      "--out,-o", o->out_dir,
      "output folder (efforts.csv, steps.csv, summary.json, report.html, shed.pvd, checkpoint.bin; "
      "docs/results.md)");
  sim->add_option("--loom-card", o->loom_card,
                  "loom card replacing the case's own (CSV, the paper's table, or WIF)");
  sim->add_option("--first-pick", o->first_pick, "first pick to run (1-based)")->check(CLI::PositiveNumber);
  sim->add_option("--last-pick", o->last_pick, "last pick to run (default: the whole card)")
      ->check(CLI::PositiveNumber);
  sim->add_option("--checkpoint-every", o->checkpoint_every,
                  "write DIR/checkpoint.bin (and the results so far) every N steps; 0: never")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sim->add_option("--resume", o->resume,
                  "continue the run whose folder is DIR from its checkpoint (same case, card and picks)");
  sim->add_option("--vtu-every", o->vtu_every,
                  "ParaView series shed.pvd + vtu/step-NNNNNN.vtu: every N-th step and the last (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sim->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  sim->add_flag("--no-split", o->no_split,
                "solve a case of several warp columns as one model (default: one model per column, side by "
                "side, checked for contact between columns at every step)");
  sim->add_option("--columns", o->columns,
                  "run only these warp columns, as in 4 or 1,3 or 2-5 (heddles keep their numbers; each "
                  "column solves as in the whole run while the columns keep apart)");
  sim->add_flag("--trace-newton", o->trace_newton,
                "write DIR/newton-trace.tsv: every Newton iterate's residual, where it is largest, and "
                "the largest correction (diagnosing a run that stops)");
  sim->callback([=] { *status = run_simulate(*o); });
}

}  // namespace heddle::cli
