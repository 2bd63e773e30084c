// The isolated-heddle closed form (src/harness/isolated_heddle.hpp) against the paper's angle form.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "src/harness/case_reader.hpp"
#include "src/harness/isolated_heddle.hpp"

using namespace heddle;

namespace {
const std::filesystem::path kCases =
    std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "cases";

/// single-heddle with a horizontal yarn at the down eyelet's height, fabric end L1 before the hole
/// and let-off L2 behind it.
HarnessCase level_case(double L1, double L2, double tension) {
  HarnessCase c = read_case(kCases / "single-heddle" / "case.toml");
  c.holes[0].x = L1;
  c.yarn.length = L1 + L2;
  c.yarn.letoff_drop = 0;
  c.yarn.tension = tension;
  return c;
}
}  // namespace

TEST_CASE("isolated heddle: T (sin a + sin g) with the angles to the crown it rests on",
          "[harness][isolated]") {
  const double L1 = 0.158, L2 = 0.853, T = 0.5;
  HarnessCase c = level_case(L1, L2, T);
  const HarnessLayout layout = build_layout(c);
  const LayoutYarn& y = layout.yarns[0];
  REQUIRE(y.fabric_nominal.z() == Approx(y.letoff_nominal.z()));
  const double z_line = y.fabric_nominal.z();
  // Put the yarn's line at the down eyelet's height: both crowns clear it, no push.
  c.shed.eyelet_z_down = z_line;
  const IsolatedHeddle iso = isolated_heddle(c, build_layout(c), 0);
  CHECK(iso.yarn_down == 0);
  CHECK(iso.force_down == c.heddle.spring_force);
  // Up: the lower crown lifts the yarn by H = opening - clearance above its line.
  const double clearance = 0.5 * c.heddle.eyelet_height - c.heddle.ring.radius - c.yarn.section.radius;
  const double H = c.shed.opening - clearance;
  const double expected = T * (std::sin(std::atan(H / L1)) + std::sin(std::atan(H / L2)));
  CHECK(iso.yarn_up == Approx(expected).epsilon(1e-12));
  CHECK(iso.force_up == Approx(c.heddle.spring_force + expected).epsilon(1e-12));
}

TEST_CASE("isolated heddle: the push is linear in the tension and changes sign below the line",
          "[harness][isolated]") {
  HarnessCase c = level_case(0.2, 0.8, 0.5);
  const double z_line = build_layout(c).yarns[0].fabric_nominal.z();
  // Eyelet centre d below the line: the upper crown holds the yarn down by d - clearance.
  const double d = 0.5 * c.shed.opening;
  c.shed.eyelet_z_down = z_line - d;
  const IsolatedHeddle a = isolated_heddle(c, build_layout(c), 0);
  CHECK(a.yarn_down < 0);
  CHECK(a.yarn_up == Approx(-a.yarn_down).epsilon(1e-12));  // up is d above the line: the mirror
  c.yarn.tension *= 3;
  const IsolatedHeddle b = isolated_heddle(c, build_layout(c), 0);
  CHECK(b.yarn_down == Approx(3 * a.yarn_down).epsilon(1e-12));
  CHECK(b.force_down == Approx(c.heddle.spring_force + 3 * a.yarn_down).epsilon(1e-12));
}

TEST_CASE("isolated heddle: single-heddle sits at the paper's angles, up to the crown clearance",
          "[harness][isolated]") {
  // Seed §6.1: up 19.35° and 3.97°, down 15.69° and 2.74°, so T (sin α + sin γ) = 0.200 N up and
  // 0.159 N down at T = 0.5 N. The case puts the eyelet centre on those lines; the yarn rests on a
  // crown, 2.25 mm nearer the line than the centre, so the pushes are a little smaller.
  const HarnessCase c = read_case(kCases / "single-heddle" / "case.toml");
  const IsolatedHeddle iso = isolated_heddle(c, build_layout(c), 0);
  const double deg = M_PI / 180, T = c.yarn.tension;
  const double paper_up = T * (std::sin(19.35 * deg) + std::sin(3.97 * deg));
  const double paper_down = T * (std::sin(15.69 * deg) + std::sin(2.74 * deg));
  CHECK(paper_up == Approx(0.200).margin(5e-4));
  CHECK(paper_down == Approx(0.159).margin(5e-4));
  CHECK(iso.yarn_up > 0.9 * paper_up);
  CHECK(iso.yarn_up < paper_up);
  CHECK(-iso.yarn_down > 0.9 * paper_down);
  CHECK(-iso.yarn_down < paper_down);
}
