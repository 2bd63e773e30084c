#include "src/results/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/core/atomic_file.hpp"
#include "src/core/input_error.hpp"
#include "src/results/plot_math.hpp"
#include "src/results/report_svg.hpp"

namespace heddle::results {

namespace {

// The effort curve is 2 px wide: a band that wide covers at least one whole pixel row wherever it
// lies, so a flat curve shows its own colour. At 1.2 px a constant force drawn on a pixel boundary
// (a tiny run whose heddles the yarns never load) came out as two rows of a pale blend.
constexpr const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1140px; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { padding: 2px 10px; text-align: right; }
th { background: #f0f0f0; } tr:nth-child(even) td { background: #fafafa; } td.l, th.l { text-align: left; }
.failure { color: #a00; white-space: pre-wrap; } .ok { color: #070; } .note { color: #555; font-size: 0.9em; }
.panels { display: flex; flex-wrap: wrap; gap: 6px; }
svg text { font: 10px system-ui, sans-serif; fill: #333; } .panel-title { font-weight: bold; }
.plot-area { fill: #fff; stroke: #999; } .up-band { fill: #e3eefb; } .grid { stroke: #e4e4e4; }
.pick-line { stroke: #bbb; stroke-dasharray: 2 2; } .effort { fill: none; stroke: #1f4e9c; stroke-width: 2; }
.peak-mark { fill: #e08000; } .blocked-mark, .swatch-blocked { fill: #c00; }
.heat-cell { stroke: #fff; stroke-width: 0.5; } .heat-blocked { stroke: #000; stroke-width: 1.5; }
.scale-bar { stroke: #999; } .scale-tick { stroke: #333; } .axis-title { font-weight: bold; }
)";

std::string td(const std::string& v, bool left = false) {
  return std::string(left ? "<td class=\"l\">" : "<td>") + v + "</td>";
}

std::string figures(const RunSummary& s, int picks_done) {
  auto row = [](const std::string& name, const std::string& v) {
    return std::string("<tr><th class=\"l\">") + name + "</th>" + td(v, true) + "</tr>\n";
  };
  std::string o = "<table id=\"figures\">\n";
  o += row("case", html_escape(s.name)) + row("case file", html_escape(s.case_file)) +
       row("loom card", html_escape(s.loom_card));
  std::string columns;
  for (int col : s.columns)
    columns += (columns.empty() ? "" : ", ") + std::to_string(col);
  if (!columns.empty()) o += row(s.columns.size() == 1 ? "warp column" : "warp columns", columns);
  o += row("heddles", std::to_string(s.heddles)) +
       row("picks finished", std::to_string(picks_done) + " of " + std::to_string(s.picks));
  o += row("run", s.completed ? "<span class=\"ok\">completed</span>"
                              : "<span class=\"failure\">stopped: " + html_escape(s.failure) + "</span>");
  o += row("steps", std::to_string(s.steps)) + row("Newton iterations", std::to_string(s.newton_iterations)) +
       row("iterations per step", fmt(s.steps > 0 ? double(s.newton_iterations) / s.steps : 0, 3)) +
       row("cut-backs", std::to_string(s.cutbacks)) + row("wall time", fmt(s.seconds, 4) + " s") +
       row("blocked (heddle, pick)", std::to_string(s.blocked) + " (eyelet more than " +
                                         fmt(s.blocked_tolerance * 1e3, 3) + " mm from its target)");
  if (s.yarns_out_of_eyelet >= 0)
    o += row("yarn out of its eyelet (heddle, pick)",
             s.yarns_out_of_eyelet == 0
                 ? std::string("none")
                 : "<span class=\"failure\">" + std::to_string(s.yarns_out_of_eyelet) + "</span>");
  for (const auto& [key, value] : s.linear_solver)
    o += row("linear solver: " + html_escape(key), fmt(value, 6));
  return o + "</table>\n";
}

std::string blocked_table(const RunSummary& s) {
  std::string rows;
  int count = 0;
  for (const PickResult& p : s.per_pick)
    for (const HeddleAtPick& h : p.heddles) {
      if (h.reached) continue;
      ++count;
      rows += "<tr>" + td(std::to_string(p.pick)) + td(std::to_string(h.heddle)) +
              td(h.target ? "up" : "down", true) + td(fmt(h.position_error * 1e3, 4)) +
              td(fmt(h.open_shed_force)) + td(fmt(h.peak_force)) + td(std::to_string(h.peak_step)) +
              "</tr>\n";
    }
  if (count == 0) return "<p id=\"blocked-none\">No heddle blocked: every eyelet reached its target.</p>\n";
  return "<table id=\"blocked-table\"><tr><th>pick</th><th>heddle</th><th class=\"l\">target</th>"
         "<th>eyelet error [mm]</th><th>open-shed force [N]</th><th>peak force [N]</th><th>at "
         "step</th></tr>\n" +
         rows + "</table>\n";
}

std::string peak_table(const RunSummary& s) {
  if (s.per_pick.empty()) return "<p>No pick finished.</p>\n";
  std::string o =
      "<table id=\"peak-table\"><tr><th>heddle</th><th>peak force [N]</th><th>pick</th><th>step</th>"
      "<th>largest open-shed force [N]</th><th>pick</th><th>blocked picks</th></tr>\n";
  for (int k = 0; k < s.heddles; ++k) {
    const PickResult* peak = &s.per_pick.front();
    const PickResult* open = peak;
    int blocked = 0;
    for (const PickResult& p : s.per_pick) {
      if (p.heddles[k].peak_force > peak->heddles[k].peak_force) peak = &p;
      if (p.heddles[k].open_shed_force > open->heddles[k].open_shed_force) open = &p;
      blocked += !p.heddles[k].reached;
    }
    o += "<tr>" + td(std::to_string(peak->heddles[k].heddle)) + td(fmt(peak->heddles[k].peak_force)) +
         td(std::to_string(peak->pick)) + td(std::to_string(peak->heddles[k].peak_step)) +
         td(fmt(open->heddles[k].open_shed_force)) + td(std::to_string(open->pick)) +
         td(std::to_string(blocked)) + "</tr>\n";
  }
  return o + "</table>\n";
}

/// Per heddle and position, the mean open-shed force over the finished picks against the isolated
/// heddle's closed form: what congestion and friction add (seed §6.1 compares the two levels).
std::string isolated_table(const RunSummary& s) {
  struct Level {
    double isolated = 0, sum = 0, low = INFINITY, high = -INFINITY;
    int count = 0;
  };
  std::string rows;
  bool any = false;
  for (int k = 0; k < s.heddles; ++k) {
    Level level[2];
    for (const PickResult& p : s.per_pick) {
      const HeddleAtPick& h = p.heddles[k];
      if (!std::isfinite(h.isolated_force)) continue;
      Level& l = level[h.target ? 1 : 0];
      l.isolated = h.isolated_force, l.sum += h.open_shed_force, ++l.count;
      l.low = std::min(l.low, h.open_shed_force), l.high = std::max(l.high, h.open_shed_force);
    }
    rows += "<tr>" + td(std::to_string(s.per_pick.empty() ? k + 1 : s.per_pick.front().heddles[k].heddle));
    for (const Level& l : {level[1], level[0]}) {
      if (l.count == 0) {
        rows += td("-") + td("-") + td("-") + td("0");
        continue;
      }
      any = true;
      const double mean = l.sum / l.count;
      rows += td(fmt(l.isolated)) + td(fmt(mean)) + td(fmt(mean - l.isolated, 3)) +
              td(std::to_string(l.count) + " (" + fmt(l.low) + " to " + fmt(l.high) + ")");
    }
    rows += "</tr>\n";
  }
  if (!any) return "<p>No finished pick has the isolated-heddle level (a summary from an older run).</p>\n";
  return "<table id=\"isolated-table\"><tr><th>heddle</th><th>up: isolated [N]</th><th>open-shed mean "
         "[N]</th><th>difference [N]</th><th>picks (range)</th><th>down: isolated [N]</th><th>open-shed "
         "mean [N]</th><th>difference [N]</th><th>picks (range)</th></tr>\n" +
         rows + "</table>\n";
}

}  // namespace

std::string report_html(const EffortTable& t, const RunSummary& s) {
  if (t.heddles != s.heddles)
    throw InputError("summary.json", 0, "heddles",
                     std::to_string(s.heddles) + " heddles, efforts.csv has " + std::to_string(t.heddles));
  for (const PickResult& p : s.per_pick)
    for (int k = 0; k < s.heddles; ++k)
      if (p.heddles[k].heddle != t.number[k])
        throw InputError("summary.json", 0, "per_pick.heddles.heddle",
                         "heddle " + std::to_string(p.heddles[k].heddle) + " where efforts.csv has heddle " +
                             std::to_string(t.number[k]));
  std::string o =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Heddle report: " +
      html_escape(s.name) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  o += "<h1>Heddle report: " + html_escape(s.name) + "</h1>\n";
  o += "<section id=\"run\"><h2>Run</h2>\n" + figures(s, static_cast<int>(s.per_pick.size())) +
       "<p class=\"note\">Wall time split:</p>\n" + time_split_svg(s) + "</section>\n";
  o += "<section id=\"open-shed\"><h2>Open-shed force per pick and heddle</h2>\n<p class=\"note\">Force at "
       "the heddle top at the last step of each finished pick [N]; crossed: blocked.</p>\n" +
       heat_map_svg(s) + "</section>\n";
  o +=
      "<section id=\"efforts\"><h2>Heddle efforts</h2>\n<p class=\"note\">Vertical force at each heddle top "
      "[N] against step, one plot per heddle on a common force axis. Shaded: steps where the heddle's target "
      "is up; dashed: the first step of each pick (numbers above); orange dot: the heddle's largest force; "
      "red triangle: the heddle is blocked at that pick's open shed. Curves are drawn from at most two "
      "points per pixel column, the smallest and largest of the column, so no peak is lost.</p>\n" +
      effort_panels_svg(t, s) + "</section>\n";
  o += "<section id=\"isolated\"><h2>Against an isolated heddle</h2>\n<p class=\"note\">The spring "
       "return force plus the pull of the heddle's own yarn, straight from its fabric end to the crown it "
       "rests on and on to its let-off, with no friction and nothing else touching (docs/results.md): the "
       "two levels of seed §6.1. The difference is what friction and the neighbours add.</p>\n" +
       isolated_table(s) + "</section>\n";
  o += "<section id=\"blocked\"><h2>Blocked heddles</h2>\n" + blocked_table(s) + "</section>\n";
  o += "<section id=\"peaks\"><h2>Peak forces</h2>\n<p class=\"note\">Per heddle, the largest force over "
       "the finished picks and where it happens.</p>\n" +
       peak_table(s) + "</section>\n";
  return o + "</body>\n</html>\n";
}

std::filesystem::path write_report(const std::filesystem::path& dir, const std::filesystem::path& out) {
  const EffortTable t = read_efforts_csv(dir / "efforts.csv");
  const RunSummary s = read_summary_json(dir / "summary.json");
  const std::filesystem::path target = out.empty() ? dir / "report.html" : out;
  write_file_atomically(target, report_html(t, s));
  return target;
}

}  // namespace heddle::results
