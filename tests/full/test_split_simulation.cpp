// A harness run split by warp column (full/harness/split_simulation.hpp): the clearance between
// parts against closed forms, the column cases, and a split run against the whole model.

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "full/harness/harness_checkpoint.hpp"
#include "full/harness/harness_vtu.hpp"
#include "full/harness/split_simulation.hpp"
#include "src/harness/case_reader.hpp"
#include "src/harness/loom_card.hpp"

using namespace heddle;
using namespace heddle::full;

namespace {
const std::filesystem::path kTestCases =
    std::filesystem::path(__FILE__).parent_path().parent_path() / "cases";

// One straight beam of radius r from a to b in its own model.
BeamModel rod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const std::string& name) {
  BeamModel m;
  const int p = m.add_property(name, SectionMoments::circle(r), {.young = 2e11, .poisson = 0.3});
  m.add_straight_beam(name, a, b, Eigen::Vector3d(0, 0, 1).cross(b - a).normalized(), 4, p);
  return m;
}
}  // namespace

TEST_CASE("part clearance: parallel and crossing rods against closed forms", "[full][split]") {
  const double r1 = 0.25e-3, r2 = 0.5e-3;
  // Parallel along x, 3 mm apart in y, the second shifted along x: distance 3 mm − r1 − r2.
  const BeamModel a = rod({0, 0, 0}, {0.1, 0, 0}, r1, "rod a");
  const BeamModel b = rod({0.05, 3e-3, 0}, {0.2, 3e-3, 0}, r2, "yarn b");
  const Eigen::VectorXd &xa = a.reference(), &xb = b.reference();
  const PartClearance c = part_clearance({&a, &b}, {&xa, &xb}, 5e-3);
  CHECK(c.distance == Approx(3e-3 - r1 - r2).epsilon(1e-12));
  CHECK(((c.beam_a == "rod a" && c.beam_b == "yarn b") || (c.beam_a == "yarn b" && c.beam_b == "rod a")));
  CHECK(c.point.y() == Approx(1.5e-3).epsilon(1e-12));
  // Crossing at right angles, axes 0.6 mm apart in z: they overlap by r1 + r2 − 0.6 mm = 0.15 mm.
  const BeamModel d = rod({0.03, -0.05, 0.6e-3}, {0.03, 0.05, 0.6e-3}, r2, "yarn d");
  const Eigen::VectorXd& xd = d.reference();
  const PartClearance e = part_clearance({&a, &d}, {&xa, &xd}, 5e-3);
  CHECK(e.distance == Approx(0.6e-3 - r1 - r2).epsilon(1e-9));
  CHECK(e.point.x() == Approx(0.03).epsilon(1e-12));
  // Farther than `within`: reported as `within`, with no names.
  const BeamModel f = rod({0, 0.02, 0}, {0.1, 0.02, 0}, r1, "far");
  const Eigen::VectorXd& xf = f.reference();
  const PartClearance g = part_clearance({&a, &f}, {&xa, &xf}, 5e-3);
  CHECK(g.distance == 5e-3);
  CHECK(g.beam_a.empty());
  // Beams of one part are never compared.
  CHECK(part_clearance({&a}, {&xa}, 5e-3).distance == 5e-3);
}

TEST_CASE("column cases keep the board, the numbers and their columns of the card", "[full][split]") {
  HarnessCase c = read_case(kTestCases / "tiny-pair" / "case.toml");
  c.card = read_loom_card(kTestCases / "tiny-pair" / "loom-card.csv");
  REQUIRE(warp_columns(c).size() == 2);
  for (int column : warp_columns(c)) {
    std::vector<int> kept;
    const HarnessCase sub = column_case(c, column, &kept);
    REQUIRE(sub.heddle_count() == static_cast<int>(kept.size()));
    CHECK(sub.holes.size() == c.holes.size());
    for (int i = 0; i < sub.heddle_count(); ++i) {
      CHECK(sub.heddles[i].column == column);
      CHECK(sub.heddle_number(i) == kept[i] + 1);
      for (int pick = 0; pick < c.card.picks(); ++pick)
        CHECK(sub.card.rows[pick][i] == c.card.rows[pick][kept[i]]);
    }
    // The yarns are meshed as in the whole case: same node points.
    const HarnessLayout whole = build_layout(c), part = build_layout(sub);
    for (int i = 0; i < sub.heddle_count(); ++i)
      CHECK(part.beams[part.yarns[i].beam].points == whole.beams[whole.yarns[kept[i]].beam].points);
  }
}

TEST_CASE("a split run gives the whole model's heddle forces", "[full][split][harness]") {
  HarnessCase c = read_case(kTestCases / "tiny-pair" / "case.toml");
  c.card = read_loom_card(kTestCases / "tiny-pair" / "loom-card.csv");
  const HarnessLayout layout = build_layout(c);
  std::vector<StepRecord> whole_steps, split_steps;
  HarnessSimulation whole(c, layout, {});
  const RunReport w = whole.run([&](const StepRecord& s) { whole_steps.push_back(s); });
  SplitHarnessSimulation split(c, {});
  REQUIRE(split.parts() == 2);
  CHECK(split.dof_count() == whole.model().dof_count());
  const RunReport s = split.run([&](const StepRecord& r) { split_steps.push_back(r); });
  REQUIRE(w.completed);
  REQUIRE(s.completed);
  REQUIRE(split_steps.size() == whole_steps.size());
  // Both runs stop each step anywhere within the Newton criterion (1e-5 of a force scale of about
  // 2 N), and friction makes the path matter: 1e-4 N is five times that criterion.
  double largest = 0;
  for (std::size_t i = 0; i < whole_steps.size(); ++i) {
    CHECK(split_steps[i].step == whole_steps[i].step);
    CHECK(split_steps[i].target == whole_steps[i].target);
    CHECK(split_steps[i].z_top == whole_steps[i].z_top);
    for (int k = 0; k < c.heddle_count(); ++k)
      largest = std::max(largest, std::abs(split_steps[i].force[k] - whole_steps[i].force[k]));
  }
  CHECK(largest < 1e-4);
  CHECK(s.column_clearance > 0);
  CHECK(w.column_clearance == -1);
  // The whole harness's mesh: every beam once, heddles and yarns numbered as in the whole case.
  const results::PolylineMesh m = harness_mesh(split, 8, 3);
  CHECK(m.lines.size() == layout.beams.size());
  CHECK(m.points.size() == static_cast<std::size_t>(whole.model().node_count()));
  CHECK_NOTHROW(results::vtu_document(m));
}

TEST_CASE("a split run resumed from its state repeats the rest bit for bit", "[full][split][harness]") {
  HarnessCase c = read_case(kTestCases / "tiny-pair" / "case.toml");
  c.card = read_loom_card(kTestCases / "tiny-pair" / "loom-card.csv");
  std::vector<StepRecord> first, second;
  SimulationState at4;
  SplitHarnessSimulation a(c, {});
  const RunReport ra = a.run([&](const StepRecord& s) { first.push_back(s); },
                             [&](const SimulationState& s) {
                               if (s.step_counter == 4) at4 = s;
                             },
                             2);
  REQUIRE(ra.completed);
  REQUIRE(at4.parts.size() == 2);
  // The state round-trips through a checkpoint's bytes as well.
  HarnessCheckpoint ck;
  ck.dofs = a.dof_count(), ck.state = at4;
  const SimulationState back = decode_checkpoint(encode_checkpoint(ck), "t.bin").state;
  SplitHarnessSimulation b(c, {});
  b.resume_from(back);
  const RunReport rb = b.run([&](const StepRecord& s) { second.push_back(s); });
  REQUIRE(rb.completed);
  REQUIRE(second.size() == first.size() - 4);
  for (std::size_t i = 0; i < second.size(); ++i) {
    CHECK(second[i].step == first[i + 4].step);
    CHECK(second[i].force == first[i + 4].force);
    CHECK(second[i].z_top == first[i + 4].z_top);
  }
  CHECK(rb.iterations == ra.iterations);
  SplitHarnessSimulation wrong(c, {});
  SimulationState one_part = at4;
  one_part.parts.pop_back();
  CHECK_THROWS_AS(wrong.resume_from(one_part), std::invalid_argument);
}

TEST_CASE("a split run with one column slowed down reports the same steps in order",
          "[full][split][harness]") {
  // The columns run ahead of each other (up to kLeadSteps); what is reported must not depend on
  // which one is ahead. Column 1 sleeps at every Newton iteration, so column 2 runs ahead.
  HarnessCase c = read_case(kTestCases / "tiny-pair" / "case.toml");
  c.card = read_loom_card(kTestCases / "tiny-pair" / "loom-card.csv");
  std::vector<StepRecord> plain, slowed;
  std::vector<int> states_plain, states_slowed;
  SplitHarnessSimulation a(c, {});
  REQUIRE(a.run([&](const StepRecord& s) { plain.push_back(s); },
                [&](const SimulationState& s) { states_plain.push_back(s.step_counter); }, 2)
              .completed);
  SplitHarnessSimulation b(c, {});
  b.set_trace(0, [](int, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  });
  b.keep_meshes(true);
  // The mesh is the reported step's, whatever the columns' current states: each heddle's top (the
  // first point of its cord) is at the height the step's record prescribes.
  int tops = 0;
  double worst = 0;
  REQUIRE(b.run(
               [&](const StepRecord& s) {
                 slowed.push_back(s);
                 const results::PolylineMesh m = harness_mesh(b, s.step, s.pick);
                 const std::vector<double>* heddle = nullptr;
                 const std::vector<double>* part = nullptr;
                 for (const results::DataArray& array : m.cell_data) {
                   if (array.name == "heddle") heddle = &array.values;
                   if (array.name == "part") part = &array.values;
                 }
                 REQUIRE(heddle);
                 REQUIRE(part);
                 for (std::size_t l = 0; l < m.lines.size(); ++l)
                   if ((*part)[l] == static_cast<double>(PartKind::cord)) {
                     const int h = static_cast<int>((*heddle)[l]) - 1;
                     worst = std::max(worst, std::abs(m.points[m.lines[l].front()].z() - s.z_top.at(h)));
                     ++tops;
                   }
               },
               [&](const SimulationState& s) { states_slowed.push_back(s.step_counter); }, 2)
              .completed);
  REQUIRE(slowed.size() == plain.size());
  CHECK(tops == static_cast<int>(slowed.size()) * c.heddle_count());
  CHECK(worst < 1e-12);
  for (std::size_t i = 0; i < plain.size(); ++i) {
    CHECK(slowed[i].step == plain[i].step);
    CHECK(slowed[i].force == plain[i].force);
    CHECK(slowed[i].iterations == plain[i].iterations);
  }
  CHECK(states_slowed == states_plain);
}

TEST_CASE("a split run whose column throws ends with that exception", "[full][split][harness]") {
  HarnessCase c = read_case(kTestCases / "tiny-pair" / "case.toml");
  c.card = read_loom_card(kTestCases / "tiny-pair" / "loom-card.csv");
  // Column 2's Newton iterates over the whole run, and the steps reported, without the throw.
  int iterates = 0, steps = 0;
  {
    SplitHarnessSimulation whole(c, {});
    whole.set_trace(1, [&](int, const Eigen::VectorXd&, const Eigen::VectorXd&) { ++iterates; });
    whole.run([&](const StepRecord&) { ++steps; });
  }
  REQUIRE(iterates > 2);
  SplitHarnessSimulation sim(c, {});
  int calls = 0;
  sim.set_trace(1, [&](int, const Eigen::VectorXd&, const Eigen::VectorXd&) {
    if (++calls == iterates / 2) throw std::runtime_error("column 2 gave up");
  });
  int reported = 0;
  CHECK_THROWS_WITH(sim.run([&](const StepRecord&) { ++reported; }), "column 2 gave up");
  CHECK(reported < steps);
}
