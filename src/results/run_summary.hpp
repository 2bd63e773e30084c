#pragma once
/// \file run_summary.hpp
/// The per-pick results and run figures of a run as `heddle simulate` writes them to summary.json
/// (docs/results.md), read back for the report.
///
/// Example:
///   RunSummary s = read_summary_json("out/single-heddle/summary.json");
///   bool blocked = !s.per_pick[0].heddles[0].reached;

#include <filesystem>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

namespace heddle::results {

struct HeddleAtPick {
  int heddle = 0, target = 0;
  double open_shed_force = 0, peak_force = 0, position_error = 0;  // [N], [N], [m]
  int peak_step = 0;
  bool reached = true;
  /// The closed-form top force at the target position with the heddle's own yarn alone and no
  /// friction (src/harness/isolated_heddle.hpp) [N]; NaN in a summary written without it.
  double isolated_force = std::numeric_limits<double>::quiet_NaN();
  /// Smallest margin of the yarn inside the eyelet over the pick (StepRecord::yarn_margin) [m]; NaN
  /// in a summary written without it.
  double yarn_margin = std::numeric_limits<double>::quiet_NaN();
};

struct PickResult {
  int pick = 0;
  std::vector<HeddleAtPick> heddles;  ///< in increasing order of heddle number, the same in every pick
};

struct RunSummary {
  std::string name, case_file, loom_card, failure;
  int heddles = 0, picks = 0, blocked = 0;
  /// The warp columns run (1-based); empty in a summary written without them.
  std::vector<int> columns;
  /// (pick, heddle) pairs whose yarn left the eyelet at some step; -1 in a summary written without it.
  int yarns_out_of_eyelet = -1;
  bool completed = false;
  double blocked_tolerance = 0;      // [m]
  std::vector<PickResult> per_pick;  ///< the finished picks
  double seconds = 0, assembly_seconds = 0, contact_seconds = 0, linear_solver_seconds = 0;
  int steps = 0, newton_iterations = 0, cutbacks = 0;
  /// The numbers of run.linear_solver when present (solver statistics, shown as they come).
  std::vector<std::pair<std::string, double>> linear_solver;
};

/// Throws InputError (source, field) when a field is missing or of the wrong type, or a pick's
/// heddles are missing, not in increasing order, or not those of the first pick.
RunSummary parse_summary(const nlohmann::json& j, const std::string& source);

/// Reads and parses the file: InputError with the line of a JSON syntax error.
RunSummary read_summary_json(const std::filesystem::path& path);

}  // namespace heddle::results
