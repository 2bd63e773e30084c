// Harness layout (src/harness/harness_layout.hpp): the starting configuration built from a case.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "src/core/input_error.hpp"
#include "src/harness/case_reader.hpp"
#include "src/harness/harness_layout.hpp"

using namespace heddle;

namespace {
const std::filesystem::path kCases =
    std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "cases";
}

TEST_CASE("layout: junctions join coincident points, the eyelet centre sits on its yarn",
          "[harness][layout]") {
  const HarnessCase c = read_case(kCases / "interlock-28" / "case.toml");
  const HarnessLayout h = build_layout(c);
  REQUIRE(h.heddles.size() == 28);
  REQUIRE(h.yarns.size() == 28);
  CHECK(h.beams.size() == 28 * 9 + 28);
  CHECK(h.junctions.size() == 28 * 11);
  for (const LayoutJunction& j : h.junctions)
    CHECK((h.beams[j.beam_a].points[j.node_a] - h.beams[j.beam_b].points[j.node_b]).norm() < 1e-12);
  for (std::size_t k = 0; k < h.heddles.size(); ++k) {
    const LayoutHeddle& hd = h.heddles[k];
    const LayoutYarn& y = h.yarns[k];
    // The yarn is straight from its fabric end to its let-off end and passes through its eyelet: at
    // the centre's height, and beside the centre by less than the eyelet's free half-width.
    const double t = hd.eyelet_start.x() / c.yarn.length;
    const Eigen::Vector3d on_yarn = y.fabric_start + t * (y.letoff_start - y.fabric_start);
    CHECK(std::abs(on_yarn.z() - hd.eyelet_start.z()) < 1e-12);
    const double free_half_width = 0.5 * c.heddle.eyelet_width - c.heddle.ring.radius - c.yarn.section.radius;
    CHECK(std::abs(on_yarn.y() - hd.eyelet_start.y()) < free_half_width);
    // The heddle hangs straight down from its hole; the down position puts the eyelet at eyelet_z_down.
    CHECK(hd.top_start.x() == Approx(hd.eyelet_start.x()));
    CHECK(hd.top_start.y() == Approx(hd.eyelet_start.y()));
    const double drop = hd.top_start.z() - hd.eyelet_start.z();
    CHECK(hd.top_down.z() - drop == Approx(c.shed.eyelet_z_down));
    // Nominal yarn ends are at the column's y, the starting ones at the hole's y.
    CHECK(y.fabric_nominal.y() == Approx(column_y(c, c.heddles[k].column)));
    CHECK(std::abs(y.fabric_start.y() - c.holes[c.heddles[k].hole].y) < free_half_width);
    // Every junction point and ring node lies within the ellipse's bounding box around the centre.
    for (int b : hd.beams())
      for (const Eigen::Vector3d& p : h.beams[b].points)
        CHECK(std::abs(p.y() - hd.eyelet_start.y()) <= 0.5 * c.heddle.eyelet_width + 1e-12);
  }
}

TEST_CASE(
    "layout: with line_sides \"column\" a yarn that starts out through another heddle gets the side of "
    "its column",
    "[harness][layout]") {
  HarnessCase c = read_case(kCases / "interlock-28" / "case.toml");
  c.line_sides = HarnessCase::LineSides::column;  // not the case's own (the next test)
  const HarnessLayout h = build_layout(c);
  // Layers 1 and 3 of a column share a hole line: yarn 1 crosses heddle 3's upper rod, yarn 3
  // heddle 1's lower rod (the eyelets are a layer apart in height): one rod per pair of each.
  REQUIRE(!h.sides.empty());
  std::map<std::pair<int, int>, int> per_pair;
  for (const LayoutSide& s : h.sides)
    ++per_pair[{s.yarn_beam, h.beams[s.part_beam].heddle}];
  for (const auto& [pair, parts] : per_pair)
    CHECK(parts == 1);
  for (const LayoutSide& s : h.sides) {
    // It starts beside the other heddle's axis, not on it: no initial overlap to resolve.
    const LayoutBeam& rod = h.beams[s.part_beam];
    const double dy = h.yarns[h.beams[s.yarn_beam].yarn].fabric_start.y() - rod.points.front().y();
    CHECK(std::abs(dy) > c.yarn.section.radius + rod.spec.radius);
    CHECK(std::abs(s.direction.y()) == Approx(1));
    const LayoutBeam& yarn = h.beams[s.yarn_beam];
    const LayoutBeam& part = h.beams[s.part_beam];
    REQUIRE(yarn.kind == PartKind::yarn);
    REQUIRE(part.heddle >= 0);
    CHECK(part.heddle != yarn.yarn);
    // On the side of the yarn's column y as seen from the heddle's hole.
    const double column = column_y(c, c.heddles[yarn.yarn].column);
    const double hole = c.holes[c.heddles[part.heddle].hole].y;
    CHECK(s.direction.y() * (column - hole) > 0);
    // Only on the straight parts the yarn starts out against: a rod or the cord, whose normals are
    // along y there. The struts and rings turn their normals; a yarn reaches them later, from
    // outside, and a side imposed there would flip it inwards.
    CHECK((part.kind == PartKind::rod || part.kind == PartKind::cord));
  }
}

TEST_CASE("layout: layer_pitch_y shifts each layer's yarn ends, at both ends, by its layer",
          "[harness][layout]") {
  HarnessCase c = read_case(kCases / "interlock-28" / "case.toml");
  const HarnessLayout plane = build_layout(c);
  c.yarn.layer_pitch_y = 0.25e-3;
  const HarnessLayout shifted = build_layout(c);
  REQUIRE(shifted.yarns.size() == plane.yarns.size());
  for (std::size_t k = 0; k < shifted.yarns.size(); ++k) {
    const int layer = c.heddles[k].layer;
    const double dy = 0.25e-3 * layer;
    INFO("yarn " << k + 1 << ", layer " << layer);
    CHECK(shifted.yarns[k].fabric_nominal.y() ==
          Approx(plane.yarns[k].fabric_nominal.y() + dy).margin(1e-15));
    CHECK(shifted.yarns[k].letoff_nominal.y() ==
          Approx(plane.yarns[k].letoff_nominal.y() + dy).margin(1e-15));
    // Only y moves, and the starting configuration (beside the hole line) is the same.
    CHECK(shifted.yarns[k].fabric_nominal.z() == plane.yarns[k].fabric_nominal.z());
    CHECK(shifted.yarns[k].letoff_nominal.x() == plane.yarns[k].letoff_nominal.x());
    CHECK(shifted.yarns[k].fabric_start == plane.yarns[k].fabric_start);
  }
  // Two layers of one column now end at different y.
  CHECK(shifted.yarns[0].fabric_nominal.y() != shifted.yarns[2].fabric_nominal.y());
}

TEST_CASE(
    "layout: line_sides front_column and back_column start two yarns of one hole line on either side of it",
    "[harness][layout]") {
  HarnessCase c = read_case(kCases / "interlock-28" / "case.toml");
  // For each pair of heddles j, k on one hole line: the side (+1 / -1 along y) on which yarn j passes
  // heddle k, and yarn k heddle j. Not wound round each other: yarn j on one side of yarn k at both
  // heddles, i.e. the two sides opposite.
  auto sides = [&](const HarnessLayout& h) {
    std::map<std::pair<int, int>, double> side;  // (yarn, heddle) -> direction.y
    for (const LayoutSide& s : h.sides)
      side[{h.beams[s.yarn_beam].yarn, h.beams[s.part_beam].heddle}] = s.direction.y();
    return side;
  };
  int pairs = 0;
  for (auto mode : {HarnessCase::LineSides::column, HarnessCase::LineSides::front_column,
                    HarnessCase::LineSides::back_column}) {
    c.line_sides = mode;
    const HarnessLayout h = build_layout(c);
    auto side = sides(h);
    for (int j = 0; j < c.heddle_count(); ++j)
      for (int k = j + 1; k < c.heddle_count(); ++k) {
        if (c.heddles[j].hole == c.heddles[k].hole ||
            std::abs(c.holes[c.heddles[j].hole].y - c.holes[c.heddles[k].hole].y) > 1e-9)
          continue;
        if (c.heddles[j].column != c.heddles[k].column) continue;
        REQUIRE(side.count({j, k}) == 1);
        REQUIRE(side.count({k, j}) == 1);
        INFO("heddles " << j + 1 << " and " << k + 1);
        if (mode == HarnessCase::LineSides::column) {
          CHECK(side[{j, k}] == side[{k, j}]);  // both on the column's side: wound round each other
        } else {
          CHECK(side[{j, k}] == -side[{k, j}]);
          ++pairs;
          // Each yarn still starts inside its own eyelet, beside the line; the front heddle's
          // (smaller x) on the column's side with front_column, the back one's with back_column.
          for (int m : {j, k}) {
            const double line = c.holes[c.heddles[m].hole].y;
            const double dy = h.yarns[m].fabric_start.y() - line;
            CHECK(std::abs(dy) > c.yarn.section.radius + c.heddle.rod.radius);
            CHECK(std::abs(dy) < 0.5 * c.heddle.eyelet_width - c.heddle.ring.radius - c.yarn.section.radius);
            const int n = m == j ? k : j;
            const bool front = c.holes[c.heddles[m].hole].x < c.holes[c.heddles[n].hole].x;
            const bool column_side = dy * (column_y(c, c.heddles[m].column) - line) > 0;
            CHECK(column_side == (front == (mode == HarnessCase::LineSides::front_column)));
          }
        }
      }
  }
  CHECK(pairs == 2 * 12);  // two modes; two pairs in each 4-layer column, one in each 3-layer one
}

TEST_CASE("layout: a yarn that would start inside another heddle's eyelet is refused", "[harness][layout]") {
  HarnessCase c = read_case(kCases / "interlock-28" / "case.toml");
  c.yarn.layer_pitch_letoff = c.yarn.layer_pitch_fabric;  // layers close together at the heddles
  try {
    build_layout(c);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("would pass through the eyelet of heddle"));
    CHECK_THAT(e.what(), Catch::Contains("case.toml"));
  }
}

namespace {
/// The angle between the tangents of two 3-node elements at the node they share [rad]: the left
/// element's quadratic interpolant at ξ = 1, the right one's at ξ = −1 (the axis is only C0 there).
double kink_at(const std::vector<Eigen::Vector3d>& p, std::size_t node) {
  const Eigen::Vector3d left = 0.5 * (p[node] - p[node - 2]) + (p[node] - 2 * p[node - 1] + p[node - 2]);
  const Eigen::Vector3d right = 0.5 * (p[node + 2] - p[node]) - (p[node + 2] - 2 * p[node + 1] + p[node]);
  return std::acos(std::clamp(left.normalized().dot(right.normalized()), -1.0, 1.0));
}

double largest_ring_kink(const HarnessCase& c) {
  const HarnessLayout h = build_layout(c);
  const std::vector<Eigen::Vector3d>& p = h.beams[h.heddles[0].ring_up].points;
  double worst = 0;
  for (std::size_t node = 2; node + 2 < p.size(); node += 2)
    worst = std::max(worst, kink_at(p, node));
  return worst;
}
}  // namespace

TEST_CASE("layout: the default eyelet ring's elements meet at their nodes within half a degree",
          "[harness][layout]") {
  // A yarn sliding over the ring past a node sees the other element's surface, tilted by the kink:
  // 40 μm past a node, its gap jumps by 40 μm × kink. With 3 elements per half ring (60° of the
  // ellipse each) the kink is 4.1° and the jump 3 μm, 0.035 N at interlock-28's contact stiffness,
  // and Newton cycled between the two elements (docs/harness-model.md, ninth session).
  HarnessCase c = read_case(kCases / "single-heddle" / "case.toml");
  REQUIRE(c.heddle.ring.elements == default_heddle().ring.elements);
  const double kink = largest_ring_kink(c);
  CHECK(kink > 0);  // quadratic elements do not reproduce an ellipse
  CHECK(kink < 0.5 * std::numbers::pi / 180);
  // The kink of a quadratic interpolant falls at least as the square of the element's angle.
  c.heddle.ring.elements = 3;
  const double coarse = largest_ring_kink(c);
  c.heddle.ring.elements = 7;
  const double fine = largest_ring_kink(c);
  CHECK(coarse > 4 * std::numbers::pi / 180);
  CHECK(coarse / fine > std::pow(7.0 / 3.0, 2));
}

TEST_CASE("layout: a yarn is fine wherever its eyelet holds it during the run, after it has slid",
          "[harness][layout]") {
  // The fabric end is held, so as the eyelet rises by H at x_e from the fabric, the front span
  // lengthens by √(x_e² + H²) − x_e and the yarn slides through the eyelet by that much: the
  // material in the eyelet at the top position lay that far beyond it in the straight starting
  // yarn. With a fine zone fixed round the eyelet, an 80 mm lift at 200 mm put a 50 mm element on
  // the ring (docs/verification.md). A large opening makes the slide 20 mm or more here.
  HarnessCase c = read_case(kCases / "single-heddle" / "case.toml");
  c.shed.opening = 0.15;
  const HarnessLayout h = build_layout(c);
  const double near = near_element_size(c);
  for (std::size_t k = 0; k < h.yarns.size(); ++k) {
    const LayoutYarn& y = h.yarns[k];
    const double x_e = c.holes[c.heddles[k].hole].x;
    const double rise = c.shed.eyelet_z_down + c.shed.opening - y.fabric_nominal.z();
    const double slide = std::hypot(x_e, rise) - x_e;
    REQUIRE(slide > 0.02);
    const std::vector<Eigen::Vector3d>& p = h.beams[y.beam].points;
    int looked_at = 0;
    for (std::size_t e = 0; e + 2 < p.size(); e += 2) {
      const double x = 0.5 * (p[e].x() + p[e + 2].x());
      // The starting eyelet, the top position's material, and 3 mm either side of both (the bend
      // over the ring, three bending lengths).
      if (std::abs(x - x_e) > 0.003 && std::abs(x - (x_e + slide)) > 0.003) continue;
      ++looked_at;
      INFO("yarn " << k + 1 << ", element at x = " << x << " m; slide " << slide << " m");
      CHECK((p[e + 2] - p[e]).norm() <= near * (1 + 1e-9));
    }
    CHECK(looked_at >= static_cast<int>(2 * 0.006 / near));
  }
}
