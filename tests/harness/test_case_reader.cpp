// TOML case reader (src/harness/case_reader.hpp): every field read, defaults, and every class of bad
// input named by file, line and field.

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/core/input_error.hpp"
#include "src/harness/case_reader.hpp"

namespace {

using Catch::Matchers::Contains;
using heddle::HarnessCase;
using heddle::InputError;
using heddle::read_case_text;

const std::filesystem::path kProjectRoot =
    std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
const std::string kFile = "cases/t/case.toml";

/// The smallest valid case: only the required keys.
const std::string kMinimal = R"([case]
name = "t"
loom_card = "card.csv"

[heddle.rod]
radius = 0.3e-3

[board]
holes = [[0.158, 0.0], [0.168, 0.004]]

[[heddles]]
column = 0
layer = 0
hole = 0

[shed]
eyelet_z_down = -0.0444
opening = 0.100
)";

/// 1-based line of the first occurrence of `what` in `text`.
int line_in(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// `text` with `line` added to table `header` (its first line after the header; the table is
/// appended when absent; at the very top when `header` is empty).
std::string with(const std::string& text, const std::string& header, const std::string& line) {
  if (header.empty()) return line + "\n" + text;
  const std::size_t at = text.find(header + "\n");
  if (at == std::string::npos) return text + "\n" + header + "\n" + line + "\n";
  std::string out = text;
  out.insert(at + header.size() + 1, line + "\n");
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// Reading `text` throws an InputError at `line` naming `field`, with `words` in the message.
void check_error(const std::string& text, int line, const std::string& field, const std::string& words) {
  INFO(text);
  try {
    read_case_text(text, kFile);
    FAIL("no error for " << field);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(e.file() == kFile);
    CHECK(e.line() == line);
    CHECK(e.field() == field);
    CHECK_THAT(what, Contains(kFile + ":" + std::to_string(line) + ":"));
    if (!field.empty()) CHECK_THAT(what, Contains(field));
    CHECK_THAT(what, Contains(words));
  }
}

}  // namespace

TEST_CASE("case reader: every field of a full case round-trips", "[harness][case_reader]") {
  // Every value differs from its default, so a field that is not read shows.
  const std::string text = R"(
[case]
name = "full"
loom_card = "../cards/./wide.csv"

[heddle]
cord_length = 0.21
rod_length = 0.13
eyelet_height = 0.009
eyelet_width = 0.004
strut_rise = 0.005
spring_force = 1.5
spring_length = 0.35

[heddle.cord]
radius = 0.6e-3
young = 4e9
poisson = 0.31
bending_factor = 0.02
torsion_factor = 0.03
elements = 5

[heddle.rod]
radius = 0.35e-3
young = 200e9
poisson = 0.29
bending_factor = 0.9
torsion_factor = 0.8
elements = 7

[heddle.ring]
radius = 0.2e-3
young = 190e9
poisson = 0.28
bending_factor = 0.7
torsion_factor = 0.6
elements = 5

[heddle.strut]
radius = 0.22e-3
young = 180e9
poisson = 0.27
bending_factor = 0.5
torsion_factor = 0.4
elements = 2

[yarn]
radius = 0.45e-3
young = 12e9
poisson = 0.25
bending_factor = 2e-3
torsion_factor = 3e-3
tension = 1       # an integer where a float is expected is accepted
length = 1.2
column_pitch = 0.002
layer_pitch_fabric = 0.001
layer_pitch_letoff = 0.01
layer_pitch_y = -3e-4
letoff_drop = -0.02
element_size_near = 2e-3
element_size_far = 0.04

[board]
holes = [[0.158, 0.0], [0.168, 0.004],
         [0.178, -0.004]]

[[heddles]]
column = 1
layer = 0
hole = 2

[[heddles]]
column = 0
layer = 3
hole = 0

[shed]
eyelet_z_down = -0.05
opening = 0.09
transition_steps = 12
steps_per_shed = 80
friction = 0.2
penetration_fraction = 0.1
)";
  const HarnessCase c = read_case_text(text, "cases/full/case.toml");
  CHECK(c.name == "full");
  CHECK(c.file == "cases/full/case.toml");
  CHECK(c.loom_card_path == "cases/cards/wide.csv");
  CHECK(c.card.picks() == 0);  // the card is not read

  const auto check_part = [](const heddle::PartSpec& p, double r, double e, double nu, double bf, double tf,
                             int n) {
    CHECK(p.radius == r);
    CHECK(p.material.young == e);
    CHECK(p.material.poisson == nu);
    CHECK(p.material.bending_factor == bf);
    CHECK(p.material.torsion_factor == tf);
    CHECK(p.elements == n);
  };
  check_part(c.heddle.cord, 0.6e-3, 4e9, 0.31, 0.02, 0.03, 5);
  check_part(c.heddle.rod, 0.35e-3, 200e9, 0.29, 0.9, 0.8, 7);
  check_part(c.heddle.ring, 0.2e-3, 190e9, 0.28, 0.7, 0.6, 5);
  check_part(c.heddle.strut, 0.22e-3, 180e9, 0.27, 0.5, 0.4, 2);
  CHECK(c.heddle.cord_length == 0.21);
  CHECK(c.heddle.rod_length == 0.13);
  CHECK(c.heddle.eyelet_height == 0.009);
  CHECK(c.heddle.eyelet_width == 0.004);
  CHECK(c.heddle.strut_rise == 0.005);
  CHECK(c.heddle.spring_force == 1.5);
  CHECK(c.heddle.spring_length == 0.35);

  CHECK(c.yarn.section.radius == 0.45e-3);
  CHECK(c.yarn.section.material.young == 12e9);
  CHECK(c.yarn.section.material.poisson == 0.25);
  CHECK(c.yarn.section.material.bending_factor == 2e-3);
  CHECK(c.yarn.section.material.torsion_factor == 3e-3);
  CHECK(c.yarn.tension == 1.0);
  CHECK(c.yarn.length == 1.2);
  CHECK(c.yarn.column_pitch == 0.002);
  CHECK(c.yarn.layer_pitch_fabric == 0.001);
  CHECK(c.yarn.layer_pitch_letoff == 0.01);
  CHECK(c.yarn.layer_pitch_y == -3e-4);
  CHECK(c.yarn.letoff_drop == -0.02);
  CHECK(c.yarn.element_size_near == 2e-3);
  CHECK(c.yarn.element_size_far == 0.04);

  REQUIRE(c.holes.size() == 3);
  CHECK(c.holes[1].x == 0.168);
  CHECK(c.holes[1].y == 0.004);
  CHECK(c.holes[2].x == 0.178);
  CHECK(c.holes[2].y == -0.004);
  REQUIRE(c.heddle_count() == 2);
  CHECK(c.heddles[0].column == 1);
  CHECK(c.heddles[0].layer == 0);
  CHECK(c.heddles[0].hole == 2);
  CHECK(c.heddles[1].column == 0);
  CHECK(c.heddles[1].layer == 3);
  CHECK(c.heddles[1].hole == 0);

  CHECK(c.shed.eyelet_z_down == -0.05);
  CHECK(c.shed.opening == 0.09);
  CHECK(c.shed.transition_steps == 12);
  CHECK(c.shed.steps_per_shed == 80);
  CHECK(c.shed.friction == 0.2);
  CHECK(c.shed.penetration_fraction == 0.1);
}

TEST_CASE("case reader: defaults of the optional fields", "[harness][case_reader]") {
  const HarnessCase c = read_case_text(kMinimal, "case.toml");
  CHECK(c.line_sides == HarnessCase::LineSides::column);
  CHECK(read_case_text(with(kMinimal, "[board]", "line_sides = \"front_column\""), "case.toml").line_sides ==
        HarnessCase::LineSides::front_column);
  CHECK(read_case_text(with(kMinimal, "[board]", "line_sides = \"back_column\""), "case.toml").line_sides ==
        HarnessCase::LineSides::back_column);
  CHECK(c.loom_card_path == "card.csv");  // a case file without a folder
  CHECK(c.heddle.cord.radius == 0.5e-3);
  CHECK(c.heddle.cord.material.young == 5e9);
  CHECK(c.heddle.cord.material.bending_factor == 0.01);
  CHECK(c.heddle.cord.material.torsion_factor == 0.01);
  CHECK(c.heddle.cord.elements == 4);
  CHECK(c.heddle.rod.material.young == 210e9);
  CHECK(c.heddle.rod.elements == 6);
  CHECK(c.heddle.ring.radius == 0.25e-3);
  CHECK(c.heddle.ring.elements == 7);
  CHECK(c.heddle.strut.radius == 0.25e-3);
  CHECK(c.heddle.strut.elements == 1);
  for (const heddle::PartSpec* p : {&c.heddle.rod, &c.heddle.ring, &c.heddle.strut}) {
    CHECK(p->material.young == 210e9);
    CHECK(p->material.poisson == 0.3);
    CHECK(p->material.bending_factor == 1);
    CHECK(p->material.torsion_factor == 1);
  }
  CHECK(c.heddle.cord_length == 0.20);
  CHECK(c.heddle.rod_length == 0.12);
  CHECK(c.heddle.eyelet_height == 0.006);
  CHECK(c.heddle.eyelet_width == 0.004);
  CHECK(c.heddle.strut_rise == 0.004);
  CHECK(c.heddle.spring_force == 1.0);
  CHECK(c.heddle.spring_length == 0.3);
  CHECK(c.yarn.section.radius == 0.5e-3);
  CHECK(c.yarn.section.material.young == 10e9);
  CHECK(c.yarn.section.material.poisson == 0.3);
  CHECK(c.yarn.section.material.bending_factor == 1e-3);
  CHECK(c.yarn.section.material.torsion_factor == 1e-3);
  CHECK(c.yarn.tension == 0.5);
  CHECK(c.yarn.length == 1.011);
  CHECK(c.yarn.column_pitch == 0);
  CHECK(c.yarn.layer_pitch_fabric == 0);
  CHECK(c.yarn.layer_pitch_letoff == 0);
  CHECK(c.yarn.layer_pitch_y == 0);
  CHECK(c.yarn.letoff_drop == 0);
  CHECK(c.yarn.element_size_near == 0);
  CHECK(c.yarn.element_size_far == 0.05);
  CHECK(c.shed.transition_steps == 10);
  CHECK(c.shed.steps_per_shed == 100);
  CHECK(c.shed.friction == 0.1);
  CHECK(c.shed.penetration_fraction == 0.05);
}

TEST_CASE("case reader: TOML syntax errors carry toml++'s line", "[harness][case_reader]") {
  check_error(replaced(kMinimal, "opening = 0.100", "opening = "), line_in(kMinimal, "opening"), "",
              "TOML syntax");
  check_error(with(kMinimal, "[shed]", "opening = 0.2"), line_in(kMinimal, "opening") + 1, "", "TOML syntax");
}

TEST_CASE("case reader: missing required keys name the table's line", "[harness][case_reader]") {
  check_error(replaced(kMinimal, "name = \"t\"\n", ""), 1, "case.name", "missing required key");
  check_error(replaced(kMinimal, "loom_card = \"card.csv\"\n", ""), 1, "case.loom_card",
              "missing required key");
  check_error(replaced(kMinimal, "hole = 0\n", ""), line_in(kMinimal, "[[heddles]]"), "heddles[0].hole",
              "missing required key");
  check_error(replaced(kMinimal, "opening = 0.100\n", ""), line_in(kMinimal, "[shed]"), "shed.opening",
              "missing required key");
  const std::string no_shed = kMinimal.substr(0, kMinimal.find("[shed]"));
  check_error(no_shed, 1, "shed.eyelet_z_down", "missing required key");  // no [shed]: the file's top
  check_error(replaced(kMinimal, "holes = [[0.158, 0.0], [0.168, 0.004]]\n", ""),
              line_in(kMinimal, "[board]"), "board.holes", "missing required key");
}

TEST_CASE("case reader: wrong types", "[harness][case_reader]") {
  const struct {
    std::string header, line, field, words;
  } cases[] = {
      {"[heddle.rod]", "young = \"210e9\"", "heddle.rod.young", "expected a number, got a string"},
      {"[heddle.ring]", "elements = 3.0", "heddle.ring.elements", "expected an integer"},
      {"[shed]", "friction = true", "shed.friction", "expected a number, got a boolean"},
      {"[[heddles]]", "column = \"0\"", "heddles[0].column", "expected an integer, got a string"},
      {"", "yarn = 3", "yarn", "expected a table, got an integer"},
  };
  for (const auto& c : cases) {
    const std::string text = c.header == "[[heddles]]" ? replaced(kMinimal, "column = 0", c.line)
                                                       : with(kMinimal, c.header, c.line);
    check_error(text, line_in(text, c.line), c.field, c.words);
  }
  check_error(replaced(kMinimal, "name = \"t\"", "name = 7"), line_in(kMinimal, "name ="), "case.name",
              "expected a string");
  const std::string flat = replaced(kMinimal, "[[0.158, 0.0], [0.168, 0.004]]", "[0.158, 0.0]");
  check_error(flat, line_in(flat, "holes"), "board.holes[0]", "expected an array of two numbers");
  const std::string three = replaced(kMinimal, "[0.168, 0.004]", "[0.168, 0.004, 0.0]");
  check_error(three, line_in(three, "holes"), "board.holes[1]", "two numbers");
  const std::string text_y = replaced(kMinimal, "[0.168, 0.004]", "[0.168, \"y\"]");
  check_error(text_y, line_in(text_y, "holes"), "board.holes[1]", "expected a number, got a string");
  const std::string table = replaced(kMinimal, "[[heddles]]", "[heddles]");
  check_error(table, line_in(table, "[heddles]"), "heddles", "expected an array of tables");
}

TEST_CASE("case reader: unknown keys are reported, with the closest known key", "[harness][case_reader]") {
  const std::string typo = with(kMinimal, "[heddle.rod]", "raduis = 0.3e-3");
  check_error(typo, line_in(typo, "raduis"), "heddle.rod.raduis", "unknown key (did you mean 'radius'?)");
  const std::string table = with(kMinimal, "[heddel]", "rod_length = 0.1");
  check_error(table, line_in(table, "[heddel]"), "heddel", "did you mean 'heddle'?");
  const std::string in_heddle = replaced(kMinimal, "layer = 0", "layer = 0\ncolum = 1");
  check_error(in_heddle, line_in(in_heddle, "colum "), "heddles[0].colum", "did you mean 'column'?");
  const std::string far = with(kMinimal, "[yarn]", "elements = 100");
  check_error(far, line_in(far, "elements"), "yarn.elements", "unknown key");
}

TEST_CASE("case reader: out-of-range values", "[harness][case_reader]") {
  const struct {
    std::string header, line, field, words;
  } cases[] = {
      {"[heddle.rod]", "young = 0", "heddle.rod.young", "must be > 0, got 0"},
      {"[heddle.cord]", "radius = -1e-3", "heddle.cord.radius", "must be > 0"},
      {"[heddle.strut]", "poisson = 0.5", "heddle.strut.poisson", "must be in [0, 0.5), got 0.5"},
      {"[heddle.strut]", "poisson = -0.1", "heddle.strut.poisson", "in [0, 0.5)"},
      {"[heddle.cord]", "bending_factor = 0", "heddle.cord.bending_factor", "> 0"},
      {"[heddle.ring]", "torsion_factor = -1", "heddle.ring.torsion_factor", "> 0"},
      {"[heddle.ring]", "elements = 4", "heddle.ring.elements", "must be odd"},
      {"[heddle.strut]", "elements = 0", "heddle.strut.elements", "must be >= 1, got 0"},
      {"[heddle]", "cord_length = 0", "heddle.cord_length", "> 0"},
      {"[heddle]", "rod_length = -0.1", "heddle.rod_length", "> 0"},
      {"[heddle]", "strut_rise = 0", "heddle.strut_rise", "> 0"},
      {"[heddle]", "spring_force = 0", "heddle.spring_force", "> 0"},
      {"[heddle]", "spring_length = 0", "heddle.spring_length", "> 0"},
      {"[heddle]", "eyelet_width = 0.0014", "heddle.eyelet_width", "leaves no room for the yarn"},
      {"[heddle]", "eyelet_height = 0.001", "heddle.eyelet_height", "leaves no room for the yarn"},
      {"[yarn]", "tension = 0", "yarn.tension", "> 0"},
      {"[yarn]", "length = -1", "yarn.length", "> 0"},
      {"[yarn]", "young = 0", "yarn.young", "> 0"},
      {"[yarn]", "column_pitch = 0", "yarn.column_pitch", "> 0"},
      {"[yarn]", "element_size_near = -1e-3", "yarn.element_size_near", ">= 0"},
      {"[yarn]", "letoff_drop = nan", "yarn.letoff_drop", "must be finite"},
      {"[yarn]", "layer_pitch_y = inf", "yarn.layer_pitch_y", "must be finite"},
      {"[board]", "line_sides = \"left\"", "board.line_sides",
       "expected \"column\", \"front_column\" or \"back_column\""},
      {"[shed]", "friction = -0.1", "shed.friction", "must be >= 0"},
      {"[shed]", "penetration_fraction = 1", "shed.penetration_fraction", "must be in (0, 1), got 1"},
      {"[shed]", "penetration_fraction = 0", "shed.penetration_fraction", "(0, 1)"},
      {"[shed]", "transition_steps = 0", "shed.transition_steps", ">= 1"},
      {"[shed]", "steps_per_shed = -5", "shed.steps_per_shed", ">= 1"},
  };
  for (const auto& c : cases) {
    const std::string text = with(kMinimal, c.header, c.line);
    check_error(text, line_in(text, c.line), c.field, c.words);
  }
  const std::string opening = replaced(kMinimal, "opening = 0.100", "opening = 0");
  check_error(opening, line_in(opening, "opening"), "shed.opening", "> 0");
  for (const std::string key : {"column", "layer", "hole"}) {
    const std::string text = replaced(kMinimal, key + " = 0", key + " = -1");
    check_error(text, line_in(text, key + " = -1"), "heddles[0]." + key, "must be >= 0, got -1");
  }
  const std::string hole = replaced(kMinimal, "hole = 0", "hole = 2");
  check_error(hole, line_in(hole, "hole = 2"), "heddles[0].hole", "board.holes has 2");
}

TEST_CASE("case reader: the board and the heddles", "[harness][case_reader]") {
  SECTION("every hole x lies on the yarn") {
    const std::string short_yarn = with(kMinimal, "[yarn]", "length = 0.16");
    check_error(short_yarn, line_in(short_yarn, "holes"), "board.holes[1]", "0 < x < yarn.length = 0.16 m");
    const std::string behind = replaced(kMinimal, "[0.158, 0.0]", "[0.0, 0.0]");
    check_error(behind, line_in(behind, "holes"), "board.holes[0]", "is not on the yarn");
    const std::string empty = replaced(kMinimal, "[[0.158, 0.0], [0.168, 0.004]]", "[]");
    check_error(empty, line_in(empty, "holes"), "board.holes", "at least one hole");
  }
  SECTION("at least one heddle") {
    const std::string none =
        kMinimal.substr(0, kMinimal.find("[[heddles]]")) + kMinimal.substr(kMinimal.find("[shed]"));
    check_error(none, 1, "heddles", "at least one heddle");
    const std::string empty = with(none, "", "heddles = []");
    check_error(empty, 1, "heddles", "at least one heddle");
  }
  SECTION("one heddle per hole and per yarn") {
    const std::string same_hole = kMinimal + "\n[[heddles]]\ncolumn = 0\nlayer = 1\nhole = 0\n";
    check_error(same_hole, line_in(same_hole, "layer = 1") + 1, "heddles[1].hole",
                "already taken by heddles[0] (heddle 1)");
    const std::string same_yarn = kMinimal + "\n[[heddles]]\ncolumn = 0\nlayer = 0\nhole = 1\n";
    const int second = line_in(same_yarn, "hole = 1") - 3;
    check_error(same_yarn, second, "heddles[1]", "column 0, layer 0 is already carried by heddles[0]");
  }
  SECTION("pitches are required with more than one column or layer") {
    const std::string two_columns = kMinimal + "\n[[heddles]]\ncolumn = 1\nlayer = 0\nhole = 1\n";
    check_error(two_columns, 1, "yarn.column_pitch", "heddles[1].column = 1");
    const std::string with_yarn = with(two_columns, "[yarn]", "tension = 0.5");
    check_error(with_yarn, line_in(with_yarn, "[yarn]"), "yarn.column_pitch", "missing required key");
    CHECK(read_case_text(with(two_columns, "[yarn]", "column_pitch = 0.002"), kFile).yarn.column_pitch ==
          0.002);

    const std::string two_layers = kMinimal + "\n[[heddles]]\ncolumn = 0\nlayer = 1\nhole = 1\n";
    check_error(two_layers, 1, "yarn.layer_pitch_fabric", "heddles[1].layer = 1");
    const std::string fabric_only = with(two_layers, "[yarn]", "layer_pitch_fabric = 0.001");
    check_error(fabric_only, line_in(fabric_only, "[yarn]"), "yarn.layer_pitch_letoff",
                "missing required key");
    const HarnessCase c = read_case_text(
        with(with(two_layers, "[yarn]", "layer_pitch_fabric = 0.001"), "[yarn]", "layer_pitch_letoff = 0.01"),
        kFile);
    CHECK(c.heddle_count() == 2);
    CHECK(c.yarn.layer_pitch_letoff == 0.01);
  }
}

TEST_CASE("case reader: files", "[harness][case_reader]") {
  SECTION("a missing file is named") {
    const std::string missing =
        (std::filesystem::temp_directory_path() / "heddle-no-such-case.toml").string();
    try {
      heddle::read_case(missing);
      FAIL("no error for a missing file");
    } catch (const InputError& e) {
      CHECK(e.file() == missing);
      CHECK_THAT(std::string(e.what()), Contains(missing) && Contains("no such case file"));
    }
  }
  SECTION("a file's loom card resolves against its folder") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "heddle-case-reader-test";
    std::filesystem::create_directories(dir / "sub");
    {
      std::ofstream out(dir / "sub" / "case.toml");
      out << replaced(kMinimal, "\"card.csv\"", "\"../cards/card.csv\"");
    }
    const HarnessCase c = heddle::read_case(dir / "sub" / "case.toml");
    CHECK(c.file == (dir / "sub" / "case.toml").string());
    CHECK(c.loom_card_path == (dir / "cards" / "card.csv").string());
    std::filesystem::remove_all(dir);
  }
}

TEST_CASE("case reader: the single-heddle case", "[harness][case_reader][cases]") {
  const std::filesystem::path path = kProjectRoot / "cases" / "single-heddle" / "case.toml";
  const HarnessCase c = heddle::read_case(path);
  CHECK(c.name == "single-heddle");
  CHECK(std::filesystem::path(c.loom_card_path) == (path.parent_path() / "loom-card.csv").lexically_normal());
  CHECK(std::filesystem::exists(c.loom_card_path));
  REQUIRE(c.heddle_count() == 1);
  REQUIRE(c.holes.size() == 1);
  CHECK(c.holes[0].x == 0.158);
  CHECK(c.holes[0].y == 0.0);
  CHECK(c.heddles[0].column == 0);
  CHECK(c.heddles[0].layer == 0);
  CHECK(c.heddles[0].hole == 0);
  CHECK(c.yarn.length == 1.011);
  CHECK(c.shed.eyelet_z_down == -0.0444);
  CHECK(c.shed.opening == 0.100);
  CHECK(c.shed.friction == 0.1);
  // The case writes every default out: it reads the same as its required keys alone.
  const HarnessCase d = read_case_text(kMinimal, kFile);
  CHECK(c.heddle.ring.elements == d.heddle.ring.elements);
  CHECK(c.heddle.cord.material.young == d.heddle.cord.material.young);
  CHECK(c.yarn.tension == d.yarn.tension);
  CHECK(c.shed.penetration_fraction == d.shed.penetration_fraction);
}

TEST_CASE("case reader: the example of docs/case-format.md is a valid case", "[harness][case_reader][docs]") {
  const std::filesystem::path doc = kProjectRoot / "docs" / "case-format.md";
  std::ifstream in(doc);
  REQUIRE(in);
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::string open = "```toml\n";
  const std::size_t begin = text.find(open);
  REQUIRE(begin != std::string::npos);
  const std::size_t end = text.find("```", begin + open.size());
  REQUIRE(end != std::string::npos);
  const HarnessCase c = read_case_text(text.substr(begin + open.size(), end - begin - open.size()), doc);
  CHECK(c.heddle_count() >= 1);
}
