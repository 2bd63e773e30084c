// Checkpoint encoding: a checkpoint decodes to what was encoded, and every damaged file (any
// truncation, another magic or format version, trailing bytes) is refused with an InputError.
#include <catch2/catch.hpp>

#include "full/harness/harness_checkpoint.hpp"
#include "src/core/input_error.hpp"

using namespace heddle;
using namespace heddle::full;

namespace {

HarnessCheckpoint sample() {
  HarnessCheckpoint ck;
  ck.case_file = "/cases/a.toml", ck.case_hash = content_hash("a");
  ck.card_file = "/cases/card.csv", ck.card_hash = content_hash("1,0\n");
  ck.first_pick = 2, ck.last_pick = 5, ck.dofs = 18;
  ck.columns = {2, 5};
  ck.state.stage = 3, ck.state.step_in_stage = 7, ck.state.step_counter = 41;
  ck.state.report.iterations = 900, ck.state.report.cutbacks = 4, ck.state.report.seconds = 12.5;
  ck.state.report.krylov_iterations = 77, ck.state.report.relaxed_solves = 6;
  ck.state.report.retried_steps = 4;
  ck.state.x = Eigen::VectorXd::LinSpaced(18, -1.0, 2.0);
  ck.state.x_previous = Eigen::VectorXd::LinSpaced(18, -1.5, 2.5);
  ck.state.contact.penalties[{0, 3}] = 125.0;
  ck.state.contact.history[{0, 3}] = {{1.25, 0.5, {1e-6, -2e-6, 0}}, {2.5, 0.5, {0, 0, 3e-7}}};
  ck.state.contact.sides_seen[{1, 2}] = {{0.5, 3.75, {0, 1, 0}}};
  ck.state.contact.imposed_sides_cleared = true;
  for (int s = 1; s <= 3; ++s) {
    StepRecord r;
    r.step = s, r.pick = 2, r.step_in_stage = s, r.stage_steps = 10;
    r.target = {1, 0}, r.z_top = {0.01 * s, -0.01}, r.force = {1.2, 0.8 + s}, r.eyelet_error = {1e-5, 2e-5};
    r.iterations = 10 + s, r.cutbacks = s % 2, r.contacts = 3, r.seconds = 0.25, r.relaxed = s - 1;
    r.retried = s == 2 ? 2 : 0;
    r.yarn_margin = {2e-3, -1e-4 * s};
    r.stabilization_force = s == 3 ? 2.5e-4 : 0.0;
    ck.records.push_back(r);
  }
  return ck;
}

}  // namespace

TEST_CASE("checkpoint: decode(encode(c)) == c") {
  const HarnessCheckpoint a = sample();
  const HarnessCheckpoint b = decode_checkpoint(encode_checkpoint(a), "t.bin");
  CHECK(b.case_file == a.case_file);
  CHECK(b.case_hash == a.case_hash);
  CHECK(b.card_file == a.card_file);
  CHECK(b.card_hash == a.card_hash);
  CHECK(b.first_pick == 2);
  CHECK(b.last_pick == 5);
  CHECK(b.columns == std::vector<int>{2, 5});
  CHECK(b.state.stage == 3);
  CHECK(b.state.step_in_stage == 7);
  CHECK(b.state.step_counter == 41);
  CHECK(b.state.report.iterations == 900);
  CHECK(b.state.report.krylov_iterations == 77);
  CHECK(b.state.report.relaxed_solves == 6);
  CHECK(b.state.report.retried_steps == 4);
  CHECK(b.state.report.seconds == 12.5);
  CHECK(b.state.x == a.state.x);
  CHECK(b.state.x_previous == a.state.x_previous);
  CHECK(b.state.contact.penalties == a.state.contact.penalties);
  REQUIRE(b.state.contact.history.at({0, 3}).size() == 2);
  CHECK(b.state.contact.history.at({0, 3})[1].elastic_slip ==
        a.state.contact.history.at({0, 3})[1].elastic_slip);
  CHECK(b.state.contact.history.at({0, 3})[0].parameter == 1.25);
  CHECK(b.state.contact.sides_seen.at({1, 2})[0].p_hi == 3.75);
  CHECK(b.state.contact.sides_seen.at({1, 2})[0].normal == Eigen::Vector3d(0, 1, 0));
  CHECK(b.state.contact.imposed_sides_cleared);
  REQUIRE(b.records.size() == 3);
  CHECK(b.records[2].force == a.records[2].force);
  CHECK(b.records[2].target == a.records[2].target);
  CHECK(b.records[1].iterations == 12);
  CHECK(b.records[2].relaxed == 2);
  CHECK(b.records[1].retried == 2);
  CHECK(b.records[2].retried == 0);
  CHECK(b.records[2].yarn_margin == a.records[2].yarn_margin);
  CHECK(b.records[2].stabilization_force == 2.5e-4);
  // Encoding is a function of the content: the same checkpoint gives the same bytes.
  CHECK(encode_checkpoint(b) == encode_checkpoint(a));
}

TEST_CASE("checkpoint: damaged files are refused") {
  const std::string bytes = encode_checkpoint(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n)
    CHECK_THROWS_AS(decode_checkpoint(bytes.substr(0, n), "t.bin"), InputError);
  CHECK_THROWS_AS(decode_checkpoint(bytes + "x", "t.bin"), InputError);
  std::string magic = bytes;
  magic[0] = 'X';
  CHECK_THROWS_WITH(decode_checkpoint(magic, "t.bin"), Catch::Contains("not a heddle checkpoint"));
  std::string version = bytes;
  version[8] = static_cast<char>(kCheckpointFormat + 1);
  CHECK_THROWS_WITH(decode_checkpoint(version, "t.bin"), Catch::Contains("format"));
}
