#include "src/harness/case_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "src/core/input_error.hpp"
#include "src/core/read_file.hpp"

namespace heddle {
namespace {

// ---- defaults (docs/case-format.md lists them, and which of them are assumptions) ----

PartSpec part(double radius, double young, double poisson, double bending, double torsion, int elements) {
  PartSpec p;
  p.radius = radius;
  p.material = PartMaterial{young, poisson, bending, torsion};
  p.elements = elements;
  return p;
}

}  // namespace

HeddleSpec default_heddle() {
  constexpr double kSteel = 210e9;  // [Pa]
  HeddleSpec h;
  h.cord = part(0.5e-3, 5e9, 0.3, 0.01, 0.01, 4);
  h.rod = part(0.3e-3, kSteel, 0.3, 1, 1, 6);
  // Odd: each crown lies inside an element. 7, not 3: where two quadratic elements of the ellipse
  // meet their tangents differ by 0.45° (4.1° with 3), and a yarn sliding past that node sees its gap
  // jump by the kink times its distance past it (docs/harness-model.md, ninth session).
  h.ring = part(0.25e-3, kSteel, 0.3, 1, 1, 7);
  h.strut = part(0.25e-3, kSteel, 0.3, 1, 1, 1);
  h.cord_length = 0.20;
  h.rod_length = 0.12;
  // Crown radius of curvature b²/a = 1.33 mm: its inner side (1.08 mm) is rounder than the yarn
  // (0.5 mm), so a yarn rests on one point of the crown, not wedged between two.
  h.eyelet_height = 0.006;
  h.eyelet_width = 0.004;
  h.strut_rise = 0.004;
  h.spring_force = 1.0;
  h.spring_length = 0.3;
  return h;
}

YarnSpec default_yarn() {
  YarnSpec y;
  y.section = part(0.5e-3, 10e9, 0.3, 1e-3, 1e-3, 1);
  y.tension = 0.5;  // seed §6.1: 50 cN
  y.length = 1.011;
  y.element_size_near = 0;  // automatic: a third of the bending length √(EI/T) (harness_layout.cpp)
  y.element_size_far = 0.05;
  return y;  // pitches and let-off drop 0
}

namespace {

ShedSpec default_shed() {
  ShedSpec s;
  s.transition_steps = 10;  // seed
  s.steps_per_shed = 100;   // seed
  s.friction = 0.1;         // seed §6: μ = 0.1
  s.penetration_fraction = 0.05;
  return s;  // eyelet_z_down and opening are required
}

// ---- messages ----

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

const char* type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

int line_of(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

/// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// An allowed interval of a real value; `text` words it for messages ("> 0", "in [0, 0.5)").
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const {
    const bool bounded_above = std::isfinite(hi);
    if (!bounded_above) return std::string(lo_open ? "> " : ">= ") + number_text(lo);
    return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();
const Interval kAnyReal{-kInf, kInf, false, false};
const Interval kPositive{0, kInf, true, false};
const Interval kNonNegative{0, kInf, false, false};
const Interval kPoisson{0, 0.5, false, true};
const Interval kOpenUnit{0, 1, true, true};

/// One table of the case file and its dotted path. An absent optional table reads as empty, at the
/// line of its parent (so that a missing required key names a line).
class CaseTable {
 public:
  CaseTable(const std::string& file, const toml::table* table, std::string path, int line)
      : file_(file), table_(table), path_(std::move(path)), line_(line) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  std::string field(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const toml::node* find(std::string_view key) const { return table_ ? table_->get(key) : nullptr; }
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The line of `key`, or of this table when the key is absent.
  int line_of_key(std::string_view key) const {
    const toml::node* n = find(key);
    return n ? line_of(*n) : line_;
  }

  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    throw InputError(file_, line_of_key(key), field(key), what);
  }

  /// Every key must be one of `known`; otherwise "unknown key", with the closest known one.
  void only_keys(std::initializer_list<std::string_view> known) const {
    if (!table_) return;
    for (const auto& [key, value] : *table_) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      std::string what = "unknown key";
      std::string_view closest;
      std::size_t best = 3;  // suggest only within two edits
      for (std::string_view k : known) {
        const std::size_t d = edit_distance(key.str(), k);
        if (d < best) {
          best = d;
          closest = k;
        }
      }
      if (!closest.empty()) what += " (did you mean '" + std::string(closest) + "'?)";
      throw InputError(file_, static_cast<int>(key.source().begin.line), field(key.str()), what);
    }
  }

  /// The sub-table `key`; an empty table at this table's line when absent.
  CaseTable table(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) return CaseTable(file_, nullptr, field(key), line_);
    if (!n->is_table()) fail(key, std::string("expected a table, got ") + type_name(n->type()));
    return CaseTable(file_, n->as_table(), field(key), line_of(*n));
  }

  /// A required array.
  const toml::array& array(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) fail(key, "missing required key");
    if (!n->is_array()) fail(key, std::string("expected an array, got ") + type_name(n->type()));
    return *n->as_array();
  }

  std::optional<double> optional_real(std::string_view key, const Interval& range) const {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    const double v = real_value(*n, field(key));
    if (!range.contains(v)) fail(key, "must be " + range.text() + ", got " + number_text(v));
    return v;
  }
  double real(std::string_view key, double fallback, const Interval& range) const {
    return optional_real(key, range).value_or(fallback);
  }
  double required_real(std::string_view key, const Interval& range) const {
    if (!has(key)) fail(key, "missing required key");
    return *optional_real(key, range);
  }

  std::optional<int> optional_integer(std::string_view key, int min) const {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) fail(key, std::string("expected an integer, got ") + type_name(n->type()));
    const std::int64_t v = n->as_integer()->get();
    if (v < min) fail(key, "must be >= " + std::to_string(min) + ", got " + std::to_string(v));
    if (v > std::numeric_limits<int>::max()) fail(key, "is too large, got " + std::to_string(v));
    return static_cast<int>(v);
  }
  int integer(std::string_view key, int fallback, int min) const {
    return optional_integer(key, min).value_or(fallback);
  }
  int required_integer(std::string_view key, int min) const {
    if (!has(key)) fail(key, "missing required key");
    return *optional_integer(key, min);
  }

  /// A required non-empty string.
  std::string required_text(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) fail(key, "missing required key");
    if (!n->is_string()) fail(key, std::string("expected a string, got ") + type_name(n->type()));
    std::string s = n->as_string()->get();
    if (s.empty()) fail(key, "must not be empty");
    return s;
  }

  /// A number (an integer is accepted), finite.
  double real_value(const toml::node& n, const std::string& field_path) const {
    double v = 0;
    if (n.is_floating_point())
      v = n.as_floating_point()->get();
    else if (n.is_integer())
      v = static_cast<double>(n.as_integer()->get());
    else
      throw InputError(file_, line_of(n), field_path,
                       std::string("expected a number, got ") + type_name(n.type()));
    if (!std::isfinite(v))
      throw InputError(file_, line_of(n), field_path, "must be finite, got " + number_text(v));
    return v;
  }

 private:
  const std::string& file_;
  const toml::table* table_;
  std::string path_;
  int line_;
};

// ---- sections ----

PartMaterial read_material(const CaseTable& t, const PartMaterial& d) {
  PartMaterial m;
  m.young = t.real("young", d.young, kPositive);
  m.poisson = t.real("poisson", d.poisson, kPoisson);
  m.bending_factor = t.real("bending_factor", d.bending_factor, kPositive);
  m.torsion_factor = t.real("torsion_factor", d.torsion_factor, kPositive);
  return m;
}

PartSpec read_part(const CaseTable& t, const PartSpec& d, bool odd_elements) {
  t.only_keys({"radius", "young", "poisson", "bending_factor", "torsion_factor", "elements"});
  PartSpec p;
  p.radius = t.real("radius", d.radius, kPositive);
  p.material = read_material(t, d.material);
  p.elements = t.integer("elements", d.elements, 1);
  if (odd_elements && p.elements % 2 == 0)
    t.fail("elements",
           "must be odd (so that the crown of a half ring lies inside an element, where the "
           "axis is smooth), got " +
               std::to_string(p.elements));
  return p;
}

HeddleSpec read_heddle(const CaseTable& t) {
  t.only_keys({"cord", "rod", "ring", "strut", "cord_length", "rod_length", "eyelet_height", "eyelet_width",
               "strut_rise", "spring_force", "spring_length"});
  const HeddleSpec d = default_heddle();
  HeddleSpec h;
  h.cord = read_part(t.table("cord"), d.cord, false);
  h.rod = read_part(t.table("rod"), d.rod, false);
  h.ring = read_part(t.table("ring"), d.ring, true);
  h.strut = read_part(t.table("strut"), d.strut, false);
  h.cord_length = t.real("cord_length", d.cord_length, kPositive);
  h.rod_length = t.real("rod_length", d.rod_length, kPositive);
  h.eyelet_height = t.real("eyelet_height", d.eyelet_height, kPositive);
  h.eyelet_width = t.real("eyelet_width", d.eyelet_width, kPositive);
  h.strut_rise = t.real("strut_rise", d.strut_rise, kPositive);
  h.spring_force = t.real("spring_force", d.spring_force, kPositive);
  h.spring_length = t.real("spring_length", d.spring_length, kPositive);
  return h;
}

YarnSpec read_yarn(const CaseTable& t) {
  t.only_keys({"radius", "young", "poisson", "bending_factor", "torsion_factor", "tension", "length",
               "column_pitch", "layer_pitch_fabric", "layer_pitch_letoff", "layer_pitch_y", "letoff_drop",
               "element_size_near", "element_size_far"});
  const YarnSpec d = default_yarn();
  YarnSpec y;
  y.section = d.section;
  y.section.radius = t.real("radius", d.section.radius, kPositive);
  y.section.material = read_material(t, d.section.material);
  y.tension = t.real("tension", d.tension, kPositive);
  y.length = t.real("length", d.length, kPositive);
  y.column_pitch = t.real("column_pitch", d.column_pitch, kPositive);
  y.layer_pitch_fabric = t.real("layer_pitch_fabric", d.layer_pitch_fabric, kPositive);
  y.layer_pitch_letoff = t.real("layer_pitch_letoff", d.layer_pitch_letoff, kPositive);
  y.layer_pitch_y = t.real("layer_pitch_y", d.layer_pitch_y, kAnyReal);
  y.letoff_drop = t.real("letoff_drop", d.letoff_drop, kAnyReal);
  y.element_size_near = t.real("element_size_near", d.element_size_near, kNonNegative);  // 0: automatic
  y.element_size_far = t.real("element_size_far", d.element_size_far, kPositive);
  return y;
}

ShedSpec read_shed(const CaseTable& t) {
  t.only_keys(
      {"eyelet_z_down", "opening", "transition_steps", "steps_per_shed", "friction", "penetration_fraction"});
  const ShedSpec d = default_shed();
  ShedSpec s;
  s.eyelet_z_down = t.required_real("eyelet_z_down", kAnyReal);
  s.opening = t.required_real("opening", kPositive);
  s.transition_steps = t.integer("transition_steps", d.transition_steps, 1);
  s.steps_per_shed = t.integer("steps_per_shed", d.steps_per_shed, 1);
  s.friction = t.real("friction", d.friction, kNonNegative);
  s.penetration_fraction = t.real("penetration_fraction", d.penetration_fraction, kOpenUnit);
  return s;
}

/// board.holes: [[x, y], ...], 0 < x < yarn length.
std::vector<BoardHole> read_holes(const CaseTable& board, double yarn_length) {
  board.only_keys({"holes", "line_sides"});
  const toml::array& holes = board.array("holes");
  if (holes.empty()) board.fail("holes", "at least one hole [x, y] is required");
  std::vector<BoardHole> out;
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const toml::node& n = holes[i];
    const std::string field = board.field("holes") + "[" + std::to_string(i) + "]";
    const toml::array* xy = n.as_array();
    if (!xy || xy->size() != 2)
      throw InputError(
          board.file(), line_of(n), field,
          std::string("expected an array of two numbers [x, y], got ") +
              (xy ? "an array of size " + std::to_string(xy->size()) : std::string(type_name(n.type()))));
    const BoardHole h{board.real_value((*xy)[0], field), board.real_value((*xy)[1], field)};
    if (!(h.x > 0 && h.x < yarn_length))
      throw InputError(board.file(), line_of(n), field,
                       "x = " + number_text(h.x) +
                           " m is not on the yarn: 0 < x < yarn.length = " + number_text(yarn_length) + " m");
    out.push_back(h);
  }
  return out;
}

/// [[heddles]]: column, layer, hole; one heddle per hole and per (column, layer).
std::vector<HeddleAssignment> read_heddles(const CaseTable& root, int hole_count) {
  const toml::node* n = root.find("heddles");
  if (!n) root.fail("heddles", "at least one heddle ([[heddles]]) is required");
  const toml::array* array = n->as_array();
  if (array && array->empty()) root.fail("heddles", "at least one heddle ([[heddles]]) is required");
  if (!array || !array->is_array_of_tables())
    root.fail("heddles", std::string("expected an array of tables ([[heddles]]), got ") +
                             (array ? "an array of other values" : type_name(n->type())));

  std::vector<HeddleAssignment> out;
  std::map<int, std::size_t> by_hole;
  std::map<std::pair<int, int>, std::size_t> by_yarn;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& h = (*array)[i];
    const std::string name = "heddles[" + std::to_string(i) + "]";
    const CaseTable t(root.file(), h.as_table(), name, line_of(h));
    t.only_keys({"column", "layer", "hole"});
    HeddleAssignment a;
    a.column = t.required_integer("column", 0);
    a.layer = t.required_integer("layer", 0);
    a.hole = t.required_integer("hole", 0);
    if (a.hole >= hole_count)
      t.fail("hole", "hole " + std::to_string(a.hole) + " is not on the board: board.holes has " +
                         std::to_string(hole_count) + " (0-based indices 0 to " +
                         std::to_string(hole_count - 1) + ")");
    const auto heddle_name = [](std::size_t k) {
      return "heddles[" + std::to_string(k) + "] (heddle " + std::to_string(k + 1) + ")";
    };
    if (const auto [it, fresh] = by_hole.emplace(a.hole, i); !fresh)
      t.fail("hole", "hole " + std::to_string(a.hole) + " is already taken by " + heddle_name(it->second) +
                         "; one heddle per hole");
    if (const auto [it, fresh] = by_yarn.emplace(std::pair(a.column, a.layer), i); !fresh)
      throw InputError(root.file(), t.line(), name,
                       "column " + std::to_string(a.column) + ", layer " + std::to_string(a.layer) +
                           " is already carried by " + heddle_name(it->second) + "; one heddle per yarn");
    out.push_back(a);
  }
  return out;
}

/// A pitch is required as soon as a heddle has a column (layer) >= 1: column_y = column × pitch.
void require_pitch(const CaseTable& yarn, std::string_view key, const std::vector<HeddleAssignment>& heddles,
                   int HeddleAssignment::*index, const char* what) {
  if (yarn.has(key)) return;
  for (std::size_t i = 0; i < heddles.size(); ++i) {
    const int k = heddles[i].*index;
    if (k >= 1)
      yarn.fail(key, "missing required key: more than one " + std::string(what) + " is used (heddles[" +
                         std::to_string(i) + "]." + what + " = " + std::to_string(k) + ")");
  }
}

/// The yarn must pass through the eyelet: half axis minus ring radius beyond the yarn radius.
void check_eyelet_clearance(const CaseTable& heddle, const HeddleSpec& h, double yarn_radius) {
  for (const auto& [key, axis] : {std::pair<std::string_view, double>{"eyelet_width", h.eyelet_width},
                                  std::pair<std::string_view, double>{"eyelet_height", h.eyelet_height}}) {
    if (axis / 2 - h.ring.radius > yarn_radius) continue;
    heddle.fail(key, number_text(axis) + " m leaves no room for the yarn: it must exceed " +
                         "2 (heddle.ring.radius + yarn.radius) = " +
                         number_text(2 * (h.ring.radius + yarn_radius)) + " m");
  }
}

}  // namespace

HarnessCase read_case_text(const std::string& text, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(text), std::string_view(file_name));
  } catch (const toml::parse_error& e) {
    throw InputError(file_name, static_cast<int>(e.source().begin.line), "",
                     "TOML syntax: " + std::string(e.description()));
  }

  const CaseTable root(file_name, &doc, "", line_of(doc));
  root.only_keys({"case", "heddle", "yarn", "board", "heddles", "shed"});

  HarnessCase c;
  c.file = file_name;
  const CaseTable head = root.table("case");
  head.only_keys({"name", "loom_card"});
  c.name = head.required_text("name");
  c.loom_card_path = (file.parent_path() / head.required_text("loom_card")).lexically_normal().string();

  const CaseTable heddle = root.table("heddle");
  const CaseTable yarn = root.table("yarn");
  c.heddle = read_heddle(heddle);
  c.yarn = read_yarn(yarn);
  check_eyelet_clearance(heddle, c.heddle, c.yarn.section.radius);
  c.holes = read_holes(root.table("board"), c.yarn.length);
  {
    const CaseTable board = root.table("board");
    if (board.has("line_sides")) {
      const std::string v = board.required_text("line_sides");
      if (v == "column")
        c.line_sides = HarnessCase::LineSides::column;
      else if (v == "front_column")
        c.line_sides = HarnessCase::LineSides::front_column;
      else if (v == "back_column")
        c.line_sides = HarnessCase::LineSides::back_column;
      else
        board.fail("line_sides",
                   "expected \"column\", \"front_column\" or \"back_column\", got \"" + v + "\"");
    }
  }
  c.heddles = read_heddles(root, static_cast<int>(c.holes.size()));
  require_pitch(yarn, "column_pitch", c.heddles, &HeddleAssignment::column, "column");
  require_pitch(yarn, "layer_pitch_fabric", c.heddles, &HeddleAssignment::layer, "layer");
  require_pitch(yarn, "layer_pitch_letoff", c.heddles, &HeddleAssignment::layer, "layer");
  c.shed = read_shed(root.table("shed"));
  return c;
}

HarnessCase read_case(const std::filesystem::path& path) {
  return read_case_text(read_file_bytes(path, "", "case file"), path);
}

}  // namespace heddle
