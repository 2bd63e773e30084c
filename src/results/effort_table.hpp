#pragma once
/// \file effort_table.hpp
/// The heddle efforts of a run as `heddle simulate` writes them to efforts.csv (docs/results.md):
/// header `step,pick,heddle,target,z_top_m,force_N`, then per step one row per heddle in increasing
/// order of its number: 1..n for a whole case, the case's own numbers for a run of some of its warp
/// columns (`heddle simulate --columns`).
///
/// Example:
///   EffortTable t = read_efforts_csv("out/single-heddle/efforts.csv");
///   double f = t.force[0][t.steps() - 1];   // heddle 1, last step [N]

#include <filesystem>
#include <string>
#include <vector>

namespace heddle::results {

struct EffortTable {
  int heddles = 0;
  std::vector<int> number;                 // per heddle: its number in the case (the row's `heddle`)
  std::vector<int> step, pick;             // per recorded step
  std::vector<std::vector<int>> target;    // [heddle][step index]: 1 up, 0 down
  std::vector<std::vector<double>> force;  // [heddle][step index] [N]
  std::vector<std::vector<double>> z_top;  // [heddle][step index] [m]
  int steps() const { return static_cast<int>(step.size()); }
};

/// Parses the text of an efforts.csv; `source` names it in errors. Throws InputError (source, line,
/// field) on a wrong header, a row without 6 fields, a field that is not a number, heddle numbers
/// not increasing within a step or not those of the first step, steps not increasing, picks going back, or no
/// rows at all.
EffortTable parse_efforts_csv(const std::string& text, const std::string& source);

/// The same from a file (InputError when it cannot be read).
EffortTable read_efforts_csv(const std::filesystem::path& path);

}  // namespace heddle::results
