#include "src/results/run_summary.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/core/input_error.hpp"

namespace heddle::results {

namespace {

using nlohmann::json;

const json& field(const json& j, const char* key, const std::string& source, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(source, 0, where + key, "missing");
  return j.at(key);
}

template <class T>
T get(const json& j, const char* key, const std::string& source, const std::string& where = "") {
  const json& v = field(j, key, source, where);
  const bool ok = std::is_same_v<T, bool>          ? v.is_boolean()
                  : std::is_same_v<T, std::string> ? v.is_string()
                  : std::is_integral_v<T>          ? v.is_number_integer()
                                                   : v.is_number();
  if (!ok) throw InputError(source, 0, where + key, "has the wrong type: " + v.dump());
  return v.get<T>();
}

}  // namespace

RunSummary parse_summary(const json& j, const std::string& src) {
  RunSummary s;
  s.name = get<std::string>(j, "case", src);
  s.case_file = get<std::string>(j, "case_file", src);
  s.loom_card = get<std::string>(j, "loom_card", src);
  s.failure = get<std::string>(j, "failure", src);
  s.heddles = get<int>(j, "heddles", src);
  s.picks = get<int>(j, "picks", src);
  if (j.contains("columns")) {
    const json& cols = j["columns"];
    if (!cols.is_array()) throw InputError(src, 0, "columns", "has the wrong type: " + cols.dump());
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (!cols[k].is_number_integer())
        throw InputError(src, 0, "columns[" + std::to_string(k) + "]",
                         "has the wrong type: " + cols[k].dump());
      s.columns.push_back(cols[k].get<int>());
    }
  }
  s.blocked = get<int>(j, "blocked", src);
  if (j.contains("yarns_out_of_eyelet")) s.yarns_out_of_eyelet = get<int>(j, "yarns_out_of_eyelet", src);
  s.completed = get<bool>(j, "completed", src);
  s.blocked_tolerance = get<double>(j, "blocked_tolerance_m", src);
  const json& run = field(j, "run", src, "");
  s.seconds = get<double>(run, "seconds", src, "run.");
  s.steps = get<int>(run, "steps", src, "run.");
  s.newton_iterations = get<int>(run, "newton_iterations", src, "run.");
  s.cutbacks = get<int>(run, "cutbacks", src, "run.");
  s.assembly_seconds = get<double>(run, "assembly_seconds", src, "run.");
  s.contact_seconds = get<double>(run, "contact_seconds", src, "run.");
  s.linear_solver_seconds = get<double>(run, "linear_solver_seconds", src, "run.");
  if (run.contains("linear_solver") && run["linear_solver"].is_object())
    for (const auto& [key, value] : run["linear_solver"].items())
      if (value.is_number()) s.linear_solver.emplace_back(key, value.get<double>());
  const json& per_pick = field(j, "per_pick", src, "");
  if (!per_pick.is_array()) throw InputError(src, 0, "per_pick", "is not an array");
  for (std::size_t i = 0; i < per_pick.size(); ++i) {
    const std::string at = "per_pick[" + std::to_string(i) + "].";
    PickResult p{.pick = get<int>(per_pick[i], "pick", src, at), .heddles = {}};
    if (p.pick < 1 || p.pick > s.picks || (!s.per_pick.empty() && p.pick <= s.per_pick.back().pick))
      throw InputError(src, 0, at + "pick", "out of range or order");
    const json& hs = field(per_pick[i], "heddles", src, at);
    if (!hs.is_array() || static_cast<int>(hs.size()) != s.heddles)
      throw InputError(src, 0, at + "heddles",
                       "needs one entry per heddle (" + std::to_string(s.heddles) + ")");
    for (std::size_t k = 0; k < hs.size(); ++k) {
      const std::string ak = at + "heddles[" + std::to_string(k) + "].";
      HeddleAtPick h{.heddle = get<int>(hs[k], "heddle", src, ak),
                     .target = get<int>(hs[k], "target", src, ak),
                     .open_shed_force = get<double>(hs[k], "open_shed_force_N", src, ak),
                     .peak_force = get<double>(hs[k], "peak_force_N", src, ak),
                     .position_error = get<double>(hs[k], "position_error_m", src, ak),
                     .peak_step = get<int>(hs[k], "peak_step", src, ak),
                     .reached = get<bool>(hs[k], "reached", src, ak)};
      if (hs[k].contains("yarn_margin_m") && !hs[k]["yarn_margin_m"].is_null())
        h.yarn_margin = get<double>(hs[k], "yarn_margin_m", src, ak);
      if (hs[k].contains("isolated_force_N"))
        h.isolated_force = get<double>(hs[k], "isolated_force_N", src, ak);
      // Increasing numbers (1..n for a whole case, the case's own for some of its warp columns),
      // the same in every pick.
      if (!s.per_pick.empty() && h.heddle != s.per_pick.front().heddles[k].heddle)
        throw InputError(src, 0, ak + "heddle",
                         "expected heddle " + std::to_string(s.per_pick.front().heddles[k].heddle) +
                             " as in the first pick");
      if (h.heddle < 1 || (k > 0 && h.heddle <= p.heddles.back().heddle))
        throw InputError(src, 0, ak + "heddle", "heddle numbers must be positive and increase");
      p.heddles.push_back(h);
    }
    s.per_pick.push_back(std::move(p));
  }
  return s;
}

RunSummary read_summary_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot read the file");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  try {
    return parse_summary(json::parse(text), path.string());
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    throw InputError(path.string(), line, "json", e.what());
  }
}

}  // namespace heddle::results
