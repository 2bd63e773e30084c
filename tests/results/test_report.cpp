#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "src/core/input_error.hpp"
#include "src/results/effort_table.hpp"
#include "src/results/report_html.hpp"
#include "src/results/run_summary.hpp"

using namespace heddle::results;
using nlohmann::json;

namespace {

constexpr const char* kEfforts =
    "step,pick,heddle,target,z_top_m,force_N\n"
    "1,0,1,0,0.3,1.0\n1,0,2,0,0.3,1.5\n"
    "2,1,1,1,0.35,2.25\n2,1,2,0,0.3,1.25\n"
    "3,1,1,1,0.4,3.0\n3,1,2,0,0.3,1.0\n";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

/// A run of 3 heddles: a transition of 2 steps and 2 picks of 3 steps; heddle 3 blocked at pick 2.
struct Synthetic {
  EffortTable efforts;
  json summary;
};

Synthetic synthetic() {
  std::string csv = "step,pick,heddle,target,z_top_m,force_N\n";
  const int picks[] = {0, 0, 1, 1, 1, 2, 2, 2};
  for (int s = 1; s <= 8; ++s)
    for (int k = 1; k <= 3; ++k)
      csv.append(std::to_string(s))
          .append(",")
          .append(std::to_string(picks[s - 1]))
          .append(",")
          .append(std::to_string(k))
          .append(picks[s - 1] == k ? ",1" : ",0")
          .append(",0.3,")
          .append(std::to_string(0.1 * s + k))
          .append("\n");
  json per_pick = json::array();
  for (int p = 1; p <= 2; ++p) {
    json hs = json::array();
    for (int k = 1; k <= 3; ++k)
      hs.push_back({{"heddle", k},
                    {"target", p == k ? 1 : 0},
                    {"open_shed_force_N", 0.1 * (3 * p + 2) + k},
                    {"peak_force_N", 0.1 * (3 * p + 2) + k},
                    {"peak_step", 3 * p + 2},
                    {"reached", !(p == 2 && k == 3)},
                    {"position_error_m", p == 2 && k == 3 ? 0.008 : 1e-5}});
    per_pick.push_back({{"pick", p}, {"heddles", hs}});
  }
  json summary = {{"case", "synthetic <3>"},
                  {"case_file", "x.toml"},
                  {"loom_card", "card.csv"},
                  {"heddles", 3},
                  {"picks", 2},
                  {"completed", true},
                  {"failure", ""},
                  {"blocked_tolerance_m", 5e-3},
                  {"blocked", 1},
                  {"per_pick", per_pick},
                  {"run",
                   {{"seconds", 10.0},
                    {"steps", 8},
                    {"newton_iterations", 40},
                    {"cutbacks", 1},
                    {"assembly_seconds", 4.0},
                    {"contact_seconds", 3.0},
                    {"linear_solver_seconds", 2.0}}}};
  return {parse_efforts_csv(csv, "efforts.csv"), summary};
}

}  // namespace

TEST_CASE("parse_efforts_csv reads steps, picks and per-heddle columns") {
  const EffortTable t = parse_efforts_csv(kEfforts, "e.csv");
  REQUIRE(t.heddles == 2);
  REQUIRE(t.step == std::vector<int>{1, 2, 3});
  REQUIRE(t.pick == std::vector<int>{0, 1, 1});
  REQUIRE(t.force[0] == std::vector<double>{1.0, 2.25, 3.0});
  REQUIRE(t.target[1] == std::vector<int>{0, 0, 0});
  REQUIRE(t.z_top[0][2] == 0.4);
}

TEST_CASE("parse_efforts_csv names the line and field of bad input") {
  auto error_of = [](const std::string& text) {
    try {
      parse_efforts_csv(text, "e.csv");
    } catch (const heddle::InputError& e) {
      return std::pair{e.line(), e.field()};
    }
    return std::pair{-1, std::string()};
  };
  const std::string head = "step,pick,heddle,target,z_top_m,force_N\n";
  REQUIRE(error_of("step,pick\n1,0,1,0,0,1\n") == std::pair{1, std::string("header")});
  REQUIRE(error_of(head + "1,0,1,0,abc,1\n") == std::pair{2, std::string("z_top_m")});
  REQUIRE(error_of(head + "1,0,1,0,0\n") == std::pair{2, std::string("row")});
  REQUIRE(error_of(head + "1,0,1,2,0,1\n") == std::pair{2, std::string("target")});
  REQUIRE(error_of(head + "1,0,0,0,0,1\n") == std::pair{2, std::string("heddle")});
  REQUIRE(error_of(head + "1,0,2,0,0,1\n1,0,1,0,0,1\n") == std::pair{3, std::string("heddle")});
  REQUIRE(error_of(head + "1,0,2,0,0,1\n2,0,3,0,0,1\n") == std::pair{3, std::string("heddle")});
  REQUIRE(error_of(head + "2,0,1,0,0,1\n1,0,1,0,0,1\n") == std::pair{3, std::string("step")});
  REQUIRE(error_of(head + "1,0,1,0,0,1\n1,0,2,0,0,1\n2,0,1,0,0,1\n") == std::pair{4, std::string("heddle")});
  REQUIRE(error_of(head) == std::pair{0, std::string("rows")});
}

TEST_CASE("a run of some warp columns keeps the case's heddle numbers through the report") {
  // Heddles 12 and 14 of a larger case (heddle simulate --columns).
  const std::string csv =
      "step,pick,heddle,target,z_top_m,force_N\n"
      "1,1,12,1,0.35,1.25\n1,1,14,0,0.3,0.75\n";
  const EffortTable t = parse_efforts_csv(csv, "e.csv");
  REQUIRE(t.number == std::vector<int>{12, 14});
  json summary = synthetic().summary;
  summary["heddles"] = 2, summary["picks"] = 1, summary["blocked"] = 0;
  json hs = json::array();
  for (int k : {12, 14})
    hs.push_back({{"heddle", k},
                  {"target", k == 12 ? 1 : 0},
                  {"open_shed_force_N", k == 12 ? 1.25 : 0.75},
                  {"peak_force_N", k == 12 ? 1.25 : 0.75},
                  {"peak_step", 1},
                  {"reached", true},
                  {"position_error_m", 0.0}});
  summary["per_pick"] = json::array({{{"pick", 1}, {"heddles", hs}}});
  summary["columns"] = {4, 6};
  const std::string page = report_html(t, parse_summary(summary, "s.json"));
  REQUIRE(page.find("<th class=\"l\">warp columns</th><td class=\"l\">4, 6</td>") != std::string::npos);
  REQUIRE(count(page, "data-heddle=\"12\"") == 2);  // its effort panel and its heat-map cell
  REQUIRE(count(page, "data-heddle=\"14\"") == 2);
  REQUIRE(count(page, "data-heddle=\"1\"") == 0);
  // The summary's heddles must be the table's, and increase.
  summary["per_pick"][0]["heddles"][1]["heddle"] = 13;
  REQUIRE_THROWS_AS(report_html(t, parse_summary(summary, "s.json")), heddle::InputError);
  summary["per_pick"][0]["heddles"][1]["heddle"] = 11;
  REQUIRE_THROWS_WITH(parse_summary(summary, "s.json"), Catch::Contains("per_pick[0].heddles[1].heddle"));
}

TEST_CASE("parse_summary names a missing or mistyped field") {
  json s = synthetic().summary;
  REQUIRE(parse_summary(s, "s.json").per_pick[1].heddles[2].reached == false);
  s["run"].erase("steps");
  REQUIRE_THROWS_WITH(parse_summary(s, "s.json"), Catch::Contains("run.steps: missing"));
  s = synthetic().summary;
  s["per_pick"][0]["heddles"][1]["reached"] = "yes";
  REQUIRE_THROWS_WITH(parse_summary(s, "s.json"), Catch::Contains("per_pick[0].heddles[1].reached"));
}

TEST_CASE("read_summary_json gives the line of a JSON syntax error, write_report writes nothing") {
  const auto dir = std::filesystem::temp_directory_path() / ("heddle-report-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{\n  \"case\": \"x\",\n  \"heddles\": ,\n}\n";
  std::ofstream(dir / "efforts.csv") << kEfforts;
  try {
    write_report(dir);
    FAIL("no error");
  } catch (const heddle::InputError& e) {
    REQUIRE(e.line() == 3);
    REQUIRE(e.file() == (dir / "summary.json").string());
  }
  REQUIRE_FALSE(std::filesystem::exists(dir / "report.html"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("report_html draws a panel per heddle, a cell per pick and heddle, and lists the blocked") {
  const Synthetic d = synthetic();
  const std::string page = report_html(d.efforts, parse_summary(d.summary, "s.json"));
  REQUIRE(count(page, "<svg class=\"effort-panel\"") == 3);
  REQUIRE(count(page, "<polyline class=\"effort\"") == 3);
  REQUIRE(count(page, "class=\"pick-line\"") == 3 * 2);  // picks 1 and 2 start after the transition
  REQUIRE(count(page, "class=\"up-band\"") == 2);        // heddle 1 up in pick 1, heddle 2 in pick 2
  REQUIRE(count(page, "<rect class=\"heat-cell\"") == 2 * 3);
  REQUIRE(count(page, "class=\"heat-blocked\"") == 1);
  REQUIRE(count(page, "class=\"blocked-mark\"") == 1);
  REQUIRE(count(page, "<table id=\"blocked-table\">") == 1);
  REQUIRE(count(page, "class=\"time-part\"") == 4);
  REQUIRE(page.find("synthetic &lt;3&gt;") != std::string::npos);  // escaped
  // Self-contained: nothing fetched, no script.
  REQUIRE(page.find("<script") == std::string::npos);
  REQUIRE(page.find("http") == std::string::npos);
  REQUIRE(page.find("url(#heat-scale)") != std::string::npos);
}

TEST_CASE("report_html refuses efforts and summary of different heddle counts") {
  const Synthetic d = synthetic();
  REQUIRE_THROWS_AS(report_html(parse_efforts_csv(kEfforts, "e.csv"), parse_summary(d.summary, "s.json")),
                    heddle::InputError);
}

TEST_CASE("report_html of a run without steps or picks says so instead of drawing") {
  RunSummary s;
  s.name = "empty";
  const std::string page = report_html(EffortTable{}, s);
  REQUIRE(page.find("No step recorded") != std::string::npos);
  REQUIRE(page.find("No pick finished") != std::string::npos);
  REQUIRE(page.find("<svg class=\"effort-panel\"") == std::string::npos);
}

TEST_CASE("report_html lists the linear solver's statistics when the summary has them") {
  Synthetic d = synthetic();
  d.summary["run"]["linear_solver"] = {
      {"dofs", 4653}, {"krylov_iterations", 1234}, {"note", "text is skipped"}};
  const RunSummary s = parse_summary(d.summary, "s.json");
  REQUIRE(s.linear_solver.size() == 2);
  const std::string page = report_html(d.efforts, s);
  REQUIRE(page.find("linear solver: dofs</th><td class=\"l\">4653</td>") != std::string::npos);
  REQUIRE(page.find("linear solver: krylov_iterations</th><td class=\"l\">1234</td>") != std::string::npos);
}

TEST_CASE("report_html sets each heddle's open-shed mean against its isolated level, per position") {
  Synthetic s = synthetic();
  // Without the field (a summary of an older run) the section says so.
  REQUIRE(count(report_html(s.efforts, parse_summary(s.summary, "s.json")), "<table id=\"isolated-table\"") ==
          0);
  // Heddle 1 is up at pick 1 (open shed 1.5 N) and down at pick 2 (1.8 N); isolated 1.25 / 1.5 N.
  for (json& p : s.summary["per_pick"])
    for (json& h : p["heddles"])
      h["isolated_force_N"] = h["target"] == 1 ? 1.25 : 1.5;
  const RunSummary parsed = parse_summary(s.summary, "s.json");
  REQUIRE(parsed.per_pick[0].heddles[0].isolated_force == 1.25);
  const std::string html = report_html(s.efforts, parsed);
  REQUIRE(count(html, "<table id=\"isolated-table\"") == 1);
  // Row of heddle 1: up 1.25, 1.5, +0.25, 1 pick; down 1.5, 1.8, +0.3, 1 pick.
  const std::size_t row = html.find("<tr><td>1</td>", html.find("isolated-table"));
  REQUIRE(row != std::string::npos);
  const std::string r = html.substr(row, html.find("</tr>", row) - row);
  CHECK(r.find("<td>1.25</td><td>1.5</td><td>0.25</td>") != std::string::npos);
  CHECK(r.find("<td>1.5</td><td>1.8</td><td>0.3</td>") != std::string::npos);
}
