// HarnessSimulation's per-step checks against closed forms on the tiny-heddle case's model.

#include <catch2/catch.hpp>
#include <filesystem>

#include "full/harness/harness_simulation.hpp"
#include "src/harness/case_reader.hpp"
#include "src/harness/harness_layout.hpp"

using namespace heddle;
using namespace heddle::full;

namespace {
const std::filesystem::path kTestCases =
    std::filesystem::path(__FILE__).parent_path().parent_path() / "cases";
}  // namespace

TEST_CASE("yarn eyelet margin: half the eyelet's height at the start, negative once above it",
          "[full][harness]") {
  const HarnessCase c = read_case(kTestCases / "tiny-heddle.toml");
  const HarnessLayout layout = build_layout(c);
  HarnessSimulation sim(c, layout);
  // The starting configuration threads the yarn straight through the eyelet's centre, and the
  // crowns of the two rings are half the eyelet's height (the centreline ellipse's axis 2a) above
  // and below it.
  const double a = 0.5 * c.heddle.eyelet_height;
  Eigen::VectorXd x = sim.state();
  CHECK(sim.yarn_eyelet_margin(0, x) == Approx(a).epsilon(1e-9));
  // The yarn lifted by 0.3 a stays inside, by 0.7 a; lifted by 1.6 a it is 0.6 a above the upper
  // crown.
  const Beam& yarn = sim.model().beams()[layout.yarns[0].beam];
  auto lift = [&](double dz) {
    Eigen::VectorXd y = x;
    for (int n : yarn.nodes)
      y[BeamModel::dof(n, 2)] += dz;
    return y;
  };
  CHECK(sim.yarn_eyelet_margin(0, lift(0.3 * a)) == Approx(0.7 * a).epsilon(1e-9));
  CHECK(sim.yarn_eyelet_margin(0, lift(1.6 * a)) == Approx(-0.6 * a).epsilon(1e-9));
  CHECK(sim.yarn_eyelet_margin(0, lift(-1.6 * a)) == Approx(-0.6 * a).epsilon(1e-9));
}
