// Broad phase of beam contact (full/contact/broad_phase.hpp) against brute-force all-pairs box overlap.

#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <vector>

#include "full/contact/broad_phase.hpp"

using heddle::full::AxisSegment;
using heddle::full::BeamPairFilter;
using heddle::full::BroadPhaseSettings;
using heddle::full::CandidateList;
using heddle::full::find_candidate_pairs;
using heddle::full::SegmentPair;
using heddle::full::SegmentTree;

namespace {

// Beams as random walks in the unit cube: `beams` polylines of `per_beam` segments of length `step`,
// each beam with its own radius in [r_min, r_max] and a small variation per segment.
std::vector<AxisSegment> random_beams(unsigned seed, int beams, int per_beam, double step, double r_min,
                                      double r_max) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::vector<AxisSegment> out;
  for (int b = 0; b < beams; ++b) {
    Eigen::Vector3d p(unit(g), unit(g), unit(g));
    Eigen::Vector3d dir(sym(g), sym(g), sym(g));
    const double radius = r_min + (r_max - r_min) * unit(g);
    for (int k = 0; k < per_beam; ++k) {
      dir = (dir.normalized() + 1.5 * Eigen::Vector3d(sym(g), sym(g), sym(g))).normalized();
      AxisSegment s;
      s.a = p;
      s.b = p + step * dir;
      s.radius = radius * (0.8 + 0.4 * unit(g));
      s.beam = b;
      s.index = k;
      out.push_back(s);
      p = s.b;
    }
  }
  // Shuffle so that the array order says nothing about the beams.
  std::shuffle(out.begin(), out.end(), g);
  return out;
}

// The definition, written out: every pair i < j, boxes grown by radius + margin, closed intervals.
std::vector<SegmentPair> brute_force(const std::vector<AxisSegment>& s, const BroadPhaseSettings& settings,
                                     const BeamPairFilter& skip = {}) {
  std::vector<SegmentPair> out;
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double gi = s[i].radius + settings.margin, gj = s[j].radius + settings.margin;
      bool overlap = true;
      for (int k = 0; k < 3; ++k) {
        const double lo_i = std::min(s[i].a[k], s[i].b[k]) - gi, hi_i = std::max(s[i].a[k], s[i].b[k]) + gi;
        const double lo_j = std::min(s[j].a[k], s[j].b[k]) - gj, hi_j = std::max(s[j].a[k], s[j].b[k]) + gj;
        if (lo_i > hi_j || lo_j > hi_i) overlap = false;
      }
      if (!overlap) continue;
      if (s[i].beam == s[j].beam) {
        if (!settings.self_contact) continue;
        if (std::abs(s[i].index - s[j].index) <= settings.self_exclusion) continue;
      }
      if (skip && skip(s[i].beam, s[j].beam)) continue;
      out.push_back({i, j});
    }
  return out;
}

int same_beam_count(const std::vector<AxisSegment>& s, const std::vector<SegmentPair>& pairs) {
  return static_cast<int>(std::count_if(
      pairs.begin(), pairs.end(), [&](const SegmentPair& p) { return s[p.first].beam == s[p.second].beam; }));
}

bool sorted_unique_ordered(const std::vector<SegmentPair>& pairs) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs[k].first >= pairs[k].second) return false;
    if (k > 0 && !(pairs[k - 1] < pairs[k])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("candidate pairs equal brute force on random beams", "[full][broad_phase]") {
  // Skips every pair of beams whose numbers sum to a multiple of 3 (as a junction filter would).
  const BeamPairFilter filter = [](int a, int b) { return (a + b) % 3 == 0; };
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    const int beams = 6 + static_cast<int>(seed) * 4;
    const auto segments = random_beams(seed, beams, 600 / beams, 0.08, 0.01, 0.05);
    for (bool self_contact : {false, true})
      for (int exclusion : {0, 2, 4})
        for (bool filtered : {false, true}) {
          CAPTURE(seed, self_contact, exclusion, filtered);
          BroadPhaseSettings settings;
          settings.margin = 0.01;
          settings.self_contact = self_contact;
          settings.self_exclusion = exclusion;
          const BeamPairFilter skip = filtered ? filter : BeamPairFilter{};
          const auto expected = brute_force(segments, settings, skip);
          const auto found = find_candidate_pairs(segments, settings, skip);
          REQUIRE(expected.size() > 50);  // the sets are dense enough to mean something
          CHECK(sorted_unique_ordered(found));
          CHECK(found == expected);
          if (!self_contact) CHECK(same_beam_count(segments, found) == 0);
          if (self_contact && !filtered) CHECK(same_beam_count(segments, found) > 0);
        }
  }
}

TEST_CASE("a query margin other than the build margin is honoured exactly", "[full][broad_phase]") {
  const auto segments = random_beams(11, 20, 20, 0.05, 0.005, 0.03);
  SegmentTree tree;
  tree.build(segments, 0.02);
  for (double margin : {0.0, 0.005, 0.02, 0.06}) {
    CAPTURE(margin);
    BroadPhaseSettings settings;
    settings.margin = margin;
    settings.self_contact = true;
    CHECK(tree.self_pairs(segments, settings) == brute_force(segments, settings));
  }
}

TEST_CASE("refit after moving segments gives the same pairs as a rebuild", "[full][broad_phase]") {
  auto segments = random_beams(21, 25, 16, 0.06, 0.005, 0.03);
  const auto original = segments;
  BroadPhaseSettings settings;
  settings.margin = 0.01;
  settings.self_contact = true;
  settings.self_exclusion = 1;

  SegmentTree tree;
  tree.build(segments, settings.margin);
  const std::size_t nodes = tree.node_count();
  const auto before = tree.self_pairs(segments, settings);

  std::mt19937 g(99);
  std::uniform_real_distribution<double> sym(-1, 1);
  for (int step = 0; step < 4; ++step) {
    // Large motions (a rotation, a stretch, random jitter and new radii) so that the old topology
    // is far from optimal: the result must still be exact.
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(0.7 * (step + 1), Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for (auto& s : segments) {
      const Eigen::Vector3d shift = 0.05 * Eigen::Vector3d(sym(g), sym(g), sym(g));
      s.a = rotation * Eigen::Vector3d(1.3 * s.a.x(), s.a.y(), s.a.z()) + shift;
      s.b = rotation * Eigen::Vector3d(1.3 * s.b.x(), s.b.y(), s.b.z()) + shift;
      s.radius *= 0.8 + 0.4 * (0.5 + 0.5 * sym(g));
    }
    tree.refit(segments);
    CHECK(tree.node_count() == nodes);
    const auto refitted = tree.self_pairs(segments, settings);
    CHECK(refitted == find_candidate_pairs(segments, settings));
    CHECK(refitted == brute_force(segments, settings));
  }
  tree.refit(original);
  CHECK(tree.self_pairs(original, settings) == before);
}

TEST_CASE("a kept candidate list gives the tree's pairs while segments move", "[full][broad_phase]") {
  auto segments = random_beams(31, 25, 16, 0.06, 0.005, 0.03);
  BroadPhaseSettings settings;
  settings.margin = 0.01;
  settings.self_contact = true;
  settings.self_exclusion = 1;
  const BeamPairFilter skip = [](int a, int b) { return (a + b) % 7 == 0; };
  const double skin = 0.02;
  CandidateList list(skin);

  std::mt19937 g(7);
  std::uniform_real_distribution<double> sym(-1, 1);
  for (int call = 0; call < 40; ++call) {
    // Every end jitters by up to a quarter of the skin per axis, and the whole set drifts along x:
    // the list must search again every few calls, and give the exact pairs at every one.
    for (auto& s : segments) {
      s.a += 0.25 * skin * Eigen::Vector3d(sym(g), sym(g), sym(g)) + Eigen::Vector3d(0.1 * skin, 0, 0);
      s.b += 0.25 * skin * Eigen::Vector3d(sym(g), sym(g), sym(g)) + Eigen::Vector3d(0.1 * skin, 0, 0);
    }
    const std::vector<SegmentPair>& kept = list.pairs(segments, settings, skip);
    REQUIRE(kept == find_candidate_pairs(segments, settings, skip));
    CHECK(kept == brute_force(segments, settings, skip));
  }
  CHECK(list.calls() == 40);
  CHECK(list.searches() > 1);   // the drift alone passes the skin after 10 calls
  CHECK(list.searches() < 20);  // and most calls used the kept pairs
}

TEST_CASE("a kept candidate list searches again when it cannot answer", "[full][broad_phase]") {
  auto segments = random_beams(41, 10, 10, 0.06, 0.005, 0.03);
  BroadPhaseSettings settings{.margin = 0.01};
  CandidateList list(0.005);
  list.pairs(segments, settings);
  list.pairs(segments, settings);
  CHECK(list.searches() == 1);  // nothing moved

  segments[3].b.y() += 0.006;  // one end past the skin along one axis
  CHECK(list.pairs(segments, settings) == find_candidate_pairs(segments, settings));
  CHECK(list.searches() == 2);

  segments[5].radius *= 1.5;  // a thicker segment
  CHECK(list.pairs(segments, settings) == find_candidate_pairs(segments, settings));
  CHECK(list.searches() == 3);

  settings.margin = 0.012;  // another margin
  CHECK(list.pairs(segments, settings) == find_candidate_pairs(segments, settings));
  CHECK(list.searches() == 4);

  segments.pop_back();  // another set
  CHECK(list.pairs(segments, settings) == find_candidate_pairs(segments, settings));
  CHECK(list.searches() == 5);

  CHECK_THROWS_AS(CandidateList(0), std::invalid_argument);
  CHECK_THROWS_AS(list.pairs(segments, {.margin = -1}), std::invalid_argument);
}

TEST_CASE("empty input and a single segment give no pairs", "[full][broad_phase]") {
  BroadPhaseSettings settings;
  settings.self_contact = true;
  const std::vector<AxisSegment> none;
  CHECK(find_candidate_pairs(none, settings).empty());
  SegmentTree tree;
  tree.build(none, 0.1);
  CHECK(tree.node_count() == 0);
  CHECK(tree.depth() == 0);
  CHECK(tree.self_pairs(none, settings).empty());
  tree.refit(none);
  CHECK(tree.self_pairs(none, settings).empty());

  AxisSegment one;
  one.b = Eigen::Vector3d(1, 0, 0);
  one.radius = 0.5;
  const std::vector<AxisSegment> single{one};
  CHECK(find_candidate_pairs(single, settings).empty());
  tree.build(single, 0.1);
  CHECK(tree.node_count() == 1);
  CHECK(tree.bounds().lo.isApprox(Eigen::Vector3d(-0.6, -0.6, -0.6)));
  CHECK(tree.bounds().hi.isApprox(Eigen::Vector3d(1.6, 0.6, 0.6)));
}

TEST_CASE("same-beam pairs: none without self contact, beyond the exclusion with it", "[full][broad_phase]") {
  // A straight beam of unit segments along x with radius 1.5: the boxes of segments i and j overlap
  // exactly when |i - j| <= 4 (i + 1 + 1.5 >= j - 1.5).
  const int n = 30;
  std::vector<AxisSegment> beam(n);
  for (int i = 0; i < n; ++i) {
    beam[i].a = Eigen::Vector3d(i, 0, 0);
    beam[i].b = Eigen::Vector3d(i + 1, 0, 0);
    beam[i].radius = 1.5;
    beam[i].beam = 7;
    beam[i].index = i;
  }
  BroadPhaseSettings settings;
  CHECK(find_candidate_pairs(beam, settings).empty());

  settings.self_contact = true;
  for (int exclusion : {0, 1, 2, 3, 4, 5}) {
    CAPTURE(exclusion);
    settings.self_exclusion = exclusion;
    std::vector<SegmentPair> expected;
    for (int i = 0; i < n; ++i)
      for (int j = i + exclusion + 1; j <= std::min(n - 1, i + 4); ++j)
        expected.push_back({i, j});
    CHECK(find_candidate_pairs(beam, settings) == expected);
  }

  // A tight coil touches itself everywhere, yet without self contact it yields nothing, and a second
  // beam laid through it is found against the coil only.
  std::vector<AxisSegment> coil;
  for (int i = 0; i < 200; ++i) {
    const double t0 = 0.3 * i, t1 = 0.3 * (i + 1);
    AxisSegment s;
    s.a = Eigen::Vector3d(std::cos(t0), std::sin(t0), 0.01 * t0);
    s.b = Eigen::Vector3d(std::cos(t1), std::sin(t1), 0.01 * t1);
    s.radius = 0.05;
    s.beam = 0;
    s.index = i;
    coil.push_back(s);
  }
  settings.self_contact = false;
  CHECK(find_candidate_pairs(coil, settings).empty());
  settings.self_contact = true;
  settings.self_exclusion = 2;
  CHECK(find_candidate_pairs(coil, settings) == brute_force(coil, settings));
  CHECK(!find_candidate_pairs(coil, settings).empty());
}

TEST_CASE("the tree stays shallow and handles coincident segments", "[full][broad_phase]") {
  // 1000 identical segments on 1000 beams: every pair overlaps, and the median fallback keeps the
  // tree balanced: ceil(log2(1000 / 4)) + 1 = 9 levels.
  AxisSegment s;
  s.b = Eigen::Vector3d(0, 0, 1);
  s.radius = 0.1;
  std::vector<AxisSegment> same(1000, s);
  for (int i = 0; i < 1000; ++i)
    same[i].beam = i;
  SegmentTree tree;
  tree.build(same, 0);
  CHECK(tree.node_count() < same.size());
  CHECK(tree.depth() == 9);
  CHECK(tree.self_pairs(same, {}).size() == 1000u * 999u / 2);

  // Clustered data (one far outlier, then a geometric progression) must not make the tree deep:
  // each split keeps at least 1/8 of the segments on either side.
  std::vector<AxisSegment> skewed;
  for (int i = 0; i < 2000; ++i) {
    AxisSegment t;
    t.a = Eigen::Vector3d(i == 0 ? 1e6 : std::pow(1.01, i), 0, 0);
    t.b = t.a + Eigen::Vector3d(0, 0.1, 0);
    t.radius = 0.01;
    t.beam = i;
    skewed.push_back(t);
  }
  tree.build(skewed, 0);
  const double bound = 1 + std::log(2000.0 / SegmentTree::kLeafSize) / std::log(8.0 / 7.0);
  CHECK(tree.depth() <= bound);
  CHECK(tree.self_pairs(skewed, {}) == brute_force(skewed, {}));

  const auto spread = random_beams(5, 50, 40, 0.03, 0.002, 0.01);
  tree.build(spread, 0.005);
  CHECK(tree.depth() <= 1 + std::log(2000.0 / SegmentTree::kLeafSize) / std::log(8.0 / 7.0));
  CHECK(tree.self_pairs(spread, {.margin = 0.005}) == brute_force(spread, {.margin = 0.005}));
}

TEST_CASE("bad arguments are rejected", "[full][broad_phase]") {
  const auto segments = random_beams(3, 4, 5, 0.1, 0.01, 0.02);
  BroadPhaseSettings settings;
  settings.margin = -1e-3;
  CHECK_THROWS_AS(find_candidate_pairs(segments, settings), std::invalid_argument);
  SegmentTree tree;
  CHECK_THROWS_AS(tree.build(segments, -1), std::invalid_argument);
  tree.build(segments, 0);
  const std::vector<AxisSegment> fewer(segments.begin(), segments.end() - 1);
  CHECK_THROWS_AS(tree.refit(fewer), std::invalid_argument);
  CHECK_THROWS_AS(tree.self_pairs(fewer, {}), std::invalid_argument);
  CHECK_THROWS_AS(tree.self_pairs(segments, settings), std::invalid_argument);

  // Non-finite input is refused and leaves the tree as it was.
  const auto before = tree.self_pairs(segments, {});
  auto broken = segments;
  broken[2].b.y() = std::nan("");
  CHECK_THROWS_AS(tree.build(broken, 0), std::invalid_argument);
  CHECK_THROWS_AS(tree.refit(broken), std::invalid_argument);
  broken[2] = segments[2];
  broken[3].radius = INFINITY;
  CHECK_THROWS_AS(find_candidate_pairs(broken, {}), std::invalid_argument);
  CHECK(tree.segment_count() == segments.size());
  CHECK(tree.self_pairs(segments, {}) == before);
}
