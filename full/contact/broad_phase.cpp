#include "full/contact/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace heddle::full {

namespace {

void require_margin(double margin, const char* where) {
  if (!(margin >= 0))
    throw std::invalid_argument(std::string(where) + ": need margin >= 0, got " + std::to_string(margin));
}

void require_finite(std::span<const AxisSegment> segments, const char* where) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const AxisSegment& s = segments[i];
    if (!s.a.allFinite() || !s.b.allFinite() || !std::isfinite(s.radius))
      throw std::invalid_argument(std::string(where) + ": segment " + std::to_string(i) +
                                  " has a coordinate or radius that is not finite");
  }
}

void require_count(std::size_t got, std::size_t want, const char* where) {
  if (got != want)
    throw std::invalid_argument(std::string(where) + ": the tree holds " + std::to_string(want) +
                                " segments, got " + std::to_string(got));
}

/// The pairs in (first, second) order in O(n + pairs): a counting sort on `first`, then a sort of each
/// (short) run on `second`.
std::vector<SegmentPair> sorted_by_first(std::vector<SegmentPair> pairs, int n) {
  std::vector<int> start(n + 1, 0);
  for (const SegmentPair& p : pairs)
    ++start[p.first + 1];
  for (int i = 0; i < n; ++i)
    start[i + 1] += start[i];
  std::vector<SegmentPair> sorted(pairs.size());
  std::vector<int> next(start.begin(), start.end() - 1);
  for (const SegmentPair& p : pairs)
    sorted[next[p.first]++] = p;
  for (int i = 0; i < n; ++i)
    std::sort(sorted.begin() + start[i], sorted.begin() + start[i + 1],
              [](const SegmentPair& u, const SegmentPair& v) { return u.second < v.second; });
  return sorted;
}

}  // namespace

AxisBox segment_box(const AxisSegment& segment, double margin) {
  const double grow = segment.radius + margin;
  AxisBox box;
  box.lo = segment.a.cwiseMin(segment.b).array() - grow;
  box.hi = segment.a.cwiseMax(segment.b).array() + grow;
  return box;
}

AxisBox merge(const AxisBox& p, const AxisBox& q) {
  AxisBox box;
  box.lo = p.lo.cwiseMin(q.lo);
  box.hi = p.hi.cwiseMax(q.hi);
  return box;
}

bool boxes_overlap(const AxisBox& p, const AxisBox& q, double slack) {
  for (int k = 0; k < 3; ++k)
    if (p.lo[k] > q.hi[k] + slack || q.lo[k] > p.hi[k] + slack) return false;
  return true;
}

std::vector<SegmentPair> find_candidate_pairs(std::span<const AxisSegment> segments,
                                              const BroadPhaseSettings& settings,
                                              const BeamPairFilter& skip) {
  require_margin(settings.margin, "find_candidate_pairs");
  SegmentTree tree;
  tree.build(segments, settings.margin);
  return tree.self_pairs(segments, settings, skip);
}

// ---------------------------------------------------------------------------------------------------
// CandidateList

CandidateList::CandidateList(double skin) : skin_(skin) {
  if (!(skin > 0) || !std::isfinite(skin)) throw std::invalid_argument("CandidateList: the skin must be > 0");
}

bool CandidateList::still_covers(std::span<const AxisSegment> segments,
                                 const BroadPhaseSettings& settings) const {
  if (settings.margin != searched_.margin || settings.self_contact != searched_.self_contact ||
      settings.self_exclusion != searched_.self_exclusion || segments.size() != searched_segments_.size())
    return false;
  // A little less than the skin, for the round-off of the box bounds (a few ulps of the coordinates).
  const double limit = skin_ * (1 - 1e-9);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const AxisSegment& now = segments[i];
    const AxisSegment& then = searched_segments_[i];
    if (now.radius != then.radius || now.beam != then.beam || now.index != then.index) return false;
    const double moved =
        std::max((now.a - then.a).cwiseAbs().maxCoeff(), (now.b - then.b).cwiseAbs().maxCoeff());
    if (!(moved <= limit)) return false;  // NaN searches, and find_candidate_pairs throws
  }
  return true;
}

const std::vector<SegmentPair>& CandidateList::pairs(std::span<const AxisSegment> segments,
                                                     const BroadPhaseSettings& settings,
                                                     const BeamPairFilter& skip) {
  require_margin(settings.margin, "CandidateList::pairs");
  ++calls_;
  if (!still_covers(segments, settings)) {
    BroadPhaseSettings wide = settings;
    wide.margin += skin_;
    kept_ = find_candidate_pairs(segments, wide, skip);
    searched_ = settings;
    searched_segments_.assign(segments.begin(), segments.end());
    ++searches_;
  }
  boxes_.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i)
    boxes_[i] = segment_box(segments[i], settings.margin);
  pairs_.clear();
  for (const SegmentPair& p : kept_)
    if (boxes_overlap(boxes_[p.first], boxes_[p.second])) pairs_.push_back(p);
  return pairs_;
}

// ---------------------------------------------------------------------------------------------------
// SegmentTree

void SegmentTree::build(std::span<const AxisSegment> segments, double margin) {
  require_margin(margin, "SegmentTree::build");
  if (segments.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
    throw std::invalid_argument("SegmentTree::build: too many segments");
  require_finite(segments, "SegmentTree::build");
  const int n = static_cast<int>(segments.size());
  margin_ = margin;
  nodes_.clear();
  items_.assign(n, Item{});
  if (n == 0) return;

  // The split uses the centres of the inflated boxes (the segment midpoints).
  std::vector<Centre> centres(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c = 0.5 * (segments[i].a + segments[i].b);
    centres[i] = {{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())}, i};
  }
  nodes_.reserve(n + 1);  // leaves hold >= 2 segments (n >= 2), so there are fewer than n nodes
  build_node(centres, 0, n);
  for (int k = 0; k < n; ++k)
    items_[k].segment = centres[k].segment;
  refit(segments);
}

int SegmentTree::build_node(std::vector<Centre>& centres, int first, int size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  nodes_[id].first = first;
  nodes_[id].size = size;
  if (size <= kLeafSize) return id;

  // Split at the middle of the longest axis of the centre bounds, which keeps separate clusters apart
  // (yarn sheet vs heddle shafts). When that leaves fewer than size / 8 segments on one side (or the
  // centres coincide), split at the median instead. Either way each side keeps at least size / 8
  // segments, so the depth is O(log n) whatever the geometry.
  float lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
    lo[a] = hi[a] = centres[first].point[a];
  for (int k = first + 1; k < first + size; ++k)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], centres[k].point[a]);
      hi[a] = std::max(hi[a], centres[k].point[a]);
    }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;

  const auto begin = centres.begin() + first;
  const float middle = 0.5f * (lo[axis] + hi[axis]);
  const auto below = [axis, middle](const Centre& c) { return c.point[axis] < middle; };
  int half = static_cast<int>(std::partition(begin, begin + size, below) - begin);
  if (8 * half < size || 8 * (size - half) < size) {
    half = size / 2;
    std::nth_element(begin, begin + half, begin + size,
                     [axis](const Centre& u, const Centre& v) { return u.point[axis] < v.point[axis]; });
  }

  build_node(centres, first, half);  // becomes node id + 1
  const int right = build_node(centres, first + half, size - half);
  nodes_[id].right = right;
  return id;
}

void SegmentTree::refit(std::span<const AxisSegment> segments) {
  require_count(segments.size(), items_.size(), "SegmentTree::refit");
  require_finite(segments, "SegmentTree::refit");
  for (Item& item : items_) {
    const AxisSegment& s = segments[item.segment];
    item.box = segment_box(s, margin_);
    item.beam = s.beam;
    item.index = s.index;
  }

  // Children follow their parent in the array, so a backward sweep visits them first.
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    Node& node = nodes_[id];
    if (node.right < 0) {
      const Item& i0 = items_[node.first];
      node.box = AxisBox{};
      node.beam = i0.beam;
      node.index_lo = node.index_hi = i0.index;
      for (int k = node.first; k < node.first + node.size; ++k) {
        const Item& item = items_[k];
        node.box = merge(node.box, item.box);
        if (item.beam != node.beam) node.beam = -1;
        node.index_lo = std::min(node.index_lo, item.index);
        node.index_hi = std::max(node.index_hi, item.index);
      }
    } else {
      const Node& left = nodes_[id + 1];
      const Node& right = nodes_[node.right];
      node.box = merge(left.box, right.box);
      node.beam = (left.beam >= 0 && left.beam == right.beam) ? left.beam : -1;
      node.index_lo = std::min(left.index_lo, right.index_lo);
      node.index_hi = std::max(left.index_hi, right.index_hi);
    }
  }
}

std::vector<SegmentPair> SegmentTree::self_pairs(std::span<const AxisSegment> segments,
                                                 const BroadPhaseSettings& settings,
                                                 const BeamPairFilter& skip) const {
  require_count(segments.size(), items_.size(), "SegmentTree::self_pairs");
  require_margin(settings.margin, "SegmentTree::self_pairs");
  std::vector<SegmentPair> pairs;
  if (nodes_.empty()) return pairs;

  // Boxes were grown by margin_ on each side; growing both by (settings.margin - margin_) more is the
  // same as widening the overlap test by twice that (exact for segments, conservative for nodes).
  const double slack = 2 * (settings.margin - margin_);
  const bool self_contact = settings.self_contact;
  const int exclusion = settings.self_exclusion;

  // True when no admissible pair can join a segment of p and one of q: both lie on one beam and self
  // contact is off, or all their index differences are within the exclusion.
  const auto same_beam_only = [&](const Node& p, const Node& q) {
    if (p.beam < 0 || p.beam != q.beam) return false;
    if (!self_contact) return true;
    return std::max(p.index_hi - q.index_lo, q.index_hi - p.index_lo) <= exclusion;
  };

  // The exact test of two segments given by their positions k, l in tree order.
  const auto test = [&](int k, int l) {
    const Item& u = items_[k];
    const Item& v = items_[l];
    if (!boxes_overlap(u.box, v.box, slack)) return;
    if (u.beam == v.beam && (!self_contact || std::abs(u.index - v.index) <= exclusion)) return;
    const bool u_first = u.segment < v.segment;
    if (skip && skip(u_first ? u.beam : v.beam, u_first ? v.beam : u.beam)) return;
    pairs.push_back(u_first ? SegmentPair{u.segment, v.segment} : SegmentPair{v.segment, u.segment});
  };

  // Dual traversal of the tree with itself. A stacked pair (p, p) stands for the pairs within p, a pair
  // (p, q) with p != q for the pairs across p and q, whose boxes are known to overlap. Every unordered
  // segment pair is reached exactly once. Both subtrees are split together when of similar size.
  std::vector<std::pair<int, int>> stack;
  stack.reserve(256);
  const auto push_self = [&](int p) {
    if (!same_beam_only(nodes_[p], nodes_[p])) stack.emplace_back(p, p);
  };
  const auto push_across = [&](int p, int q) {
    if (boxes_overlap(nodes_[p].box, nodes_[q].box, slack) && !same_beam_only(nodes_[p], nodes_[q]))
      stack.emplace_back(p, q);
  };
  push_self(0);
  while (!stack.empty()) {
    const auto [p, q] = stack.back();
    stack.pop_back();
    const Node& np = nodes_[p];
    const Node& nq = nodes_[q];
    const bool leaf_p = np.right < 0, leaf_q = nq.right < 0;
    if (p == q) {
      if (leaf_p) {
        for (int k = np.first; k < np.first + np.size; ++k)
          for (int l = k + 1; l < np.first + np.size; ++l)
            test(k, l);
      } else {
        push_self(p + 1);
        push_self(np.right);
        push_across(p + 1, np.right);
      }
    } else if (leaf_p && leaf_q) {
      for (int k = np.first; k < np.first + np.size; ++k)
        for (int l = nq.first; l < nq.first + nq.size; ++l)
          test(k, l);
    } else if (!leaf_p && !leaf_q && 2 * np.size >= nq.size && 2 * nq.size >= np.size) {
      push_across(p + 1, q + 1);
      push_across(p + 1, nq.right);
      push_across(np.right, q + 1);
      push_across(np.right, nq.right);
    } else if (leaf_q || (!leaf_p && np.size >= nq.size)) {
      push_across(p + 1, q);  // split the larger subtree only
      push_across(np.right, q);
    } else {
      push_across(p, q + 1);
      push_across(p, nq.right);
    }
  }

  return sorted_by_first(std::move(pairs), static_cast<int>(items_.size()));
}

int SegmentTree::depth() const {
  if (nodes_.empty()) return 0;
  int deepest = 0;
  std::vector<std::pair<int, int>> stack{{0, 1}};
  while (!stack.empty()) {
    const auto [id, level] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, level);
    if (nodes_[id].right >= 0) {
      stack.emplace_back(id + 1, level + 1);
      stack.emplace_back(nodes_[id].right, level + 1);
    }
  }
  return deepest;
}

}  // namespace heddle::full
