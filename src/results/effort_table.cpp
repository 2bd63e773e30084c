#include "src/results/effort_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <string_view>

#include "src/core/input_error.hpp"

namespace heddle::results {

namespace {

constexpr std::string_view kHeader = "step,pick,heddle,target,z_top_m,force_N";
constexpr const char* kFields[] = {"step", "pick", "heddle", "target", "z_top_m", "force_N"};

struct Row {
  int step = 0, pick = 0, heddle = 0, target = 0;
  double z_top = 0, force = 0;
};

template <class T>
T parse_number(std::string_view s, const std::string& source, int line, int field) {
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc{} || r.ptr != s.data() + s.size())
    throw InputError(source, line, kFields[field], "\"" + std::string(s) + "\" is not a number");
  return v;
}

Row parse_row(std::string_view text, const std::string& source, int line) {
  std::string_view f[6];
  int n = 0;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    if (n == 6) throw InputError(source, line, "row", "more than 6 fields");
    f[n++] = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (n != 6) throw InputError(source, line, "row", std::to_string(n) + " fields, expected 6");
  Row r{parse_number<int>(f[0], source, line, 0),    parse_number<int>(f[1], source, line, 1),
        parse_number<int>(f[2], source, line, 2),    parse_number<int>(f[3], source, line, 3),
        parse_number<double>(f[4], source, line, 4), parse_number<double>(f[5], source, line, 5)};
  if (r.target != 0 && r.target != 1) throw InputError(source, line, "target", "must be 0 or 1");
  return r;
}

}  // namespace

EffortTable parse_efforts_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto next_line = [&] {
    if (!std::getline(in, line)) return false;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next_line() || line != kHeader)
    throw InputError(source, 1, "header", "expected \"" + std::string(kHeader) + "\"");
  EffortTable t;
  std::vector<Row> step_rows;  // the rows of the step being read
  auto close_step = [&](int line_no) {
    if (step_rows.empty()) return;
    const int nh = static_cast<int>(step_rows.size());
    if (t.heddles == 0) {
      t.heddles = nh;
      t.target.resize(nh), t.force.resize(nh), t.z_top.resize(nh);
      for (const Row& r : step_rows)
        t.number.push_back(r.heddle);
    } else if (nh != t.heddles) {
      throw InputError(source, line_no, "heddle",
                       "step " + std::to_string(step_rows[0].step) + " has " + std::to_string(nh) +
                           " heddles, the first step " + std::to_string(t.heddles));
    }
    t.step.push_back(step_rows[0].step), t.pick.push_back(step_rows[0].pick);
    for (int k = 0; k < nh; ++k) {
      t.target[k].push_back(step_rows[k].target);
      t.force[k].push_back(step_rows[k].force);
      t.z_top[k].push_back(step_rows[k].z_top);
    }
    step_rows.clear();
  };
  while (next_line()) {
    if (line.empty()) continue;
    const Row r = parse_row(line, source, number);
    if (!step_rows.empty() && r.step != step_rows[0].step) close_step(number - 1);
    if (step_rows.empty()) {
      if (!t.step.empty() && r.step <= t.step.back())
        throw InputError(source, number, "step", "steps must increase");
      if (!t.pick.empty() && r.pick < t.pick.back())
        throw InputError(source, number, "pick", "picks must not go back");
    } else if (r.pick != step_rows[0].pick) {
      throw InputError(source, number, "pick", "differs from the other rows of the step");
    }
    // The first step sets the heddles (increasing numbers); every later step has the same ones.
    const std::size_t k = step_rows.size();
    if (t.heddles > 0 && (k >= t.number.size() || r.heddle != t.number[k]))
      throw InputError(
          source, number, "heddle",
          k < t.number.size()
              ? "expected heddle " + std::to_string(t.number[k]) + " of step " + std::to_string(r.step)
              : "step " + std::to_string(r.step) + " has more heddles than the first");
    if (t.heddles == 0 && (r.heddle < 1 || (k > 0 && r.heddle <= step_rows.back().heddle)))
      throw InputError(source, number, "heddle",
                       "heddle numbers must be positive and increase within a step (got " +
                           std::to_string(r.heddle) + ")");
    step_rows.push_back(r);
  }
  close_step(number);
  if (t.step.empty()) throw InputError(source, 0, "rows", "no efforts: the run recorded no step");
  return t;
}

EffortTable read_efforts_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_efforts_csv(text.str(), path.string());
}

}  // namespace heddle::results
