#pragma once
/// \file broad_phase.hpp
/// Broad phase of beam-beam contact: which pairs of axis segments may be in contact.
///
/// Every segment [a, b] of a beam axis is enclosed in its axis-aligned box inflated by r + margin:
///
///     lo = min(a, b) - (r + margin),   hi = max(a, b) + (r + margin)     (per coordinate).
///
/// Two segments are candidates when their boxes overlap (closed intervals on all three axes, touching
/// counts). Two sections of radii r1 and r2 whose axes are closer than r1 + r2 + 2 margin therefore
/// always form a candidate pair; the narrow phase decides whether they really touch.
///
/// The boxes are kept in a bounding-volume hierarchy (SegmentTree): built top-down by splitting the
/// longest axis of the box centres at its middle (at the median when the middle would leave fewer than
/// 1/8 of the segments on one side), stored as a flat array in depth-first order, refitted bottom-up
/// when the segments move, and queried by an iterative dual-tree traversal of the tree with itself.
/// Building costs O(n log n), a query O(n log n + number of pairs) for well spread segments, and the
/// result is sorted by a counting sort in O(n + pairs).
///
/// Example:
///   BroadPhaseSettings s{.margin = 0.2e-3};
///   auto pairs = find_candidate_pairs(segments, s);                  // one-shot
///   SegmentTree tree;  tree.build(segments, s.margin);               // or keep a tree ...
///   tree.refit(moved);  auto again = tree.self_pairs(moved, s);      // ... and refit it each step

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace heddle::full {

/// A straight piece of a beam axis with its contact radius.
struct AxisSegment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< first end point [m]
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< second end point [m]
  double radius = 0;                            ///< outer radius of the beam section [m]
  int beam = 0;                                 ///< which beam
  int index = 0;  ///< position along that beam (consecutive segments differ by 1)
};

/// A candidate pair: indices into the segment array, first < second.
struct SegmentPair {
  int first = 0;
  int second = 0;
  friend bool operator==(const SegmentPair&, const SegmentPair&) = default;
  friend auto operator<=>(const SegmentPair&, const SegmentPair&) = default;  ///< by (first, second)
};

struct BroadPhaseSettings {
  double margin = 0;          ///< search distance added to both radii [m], >= 0
  bool self_contact = false;  ///< also pair segments of the same beam ...
  int self_exclusion = 2;     ///< ... when their indices differ by more than this
};

/// Excludes a pair of beams from contact (e.g. two parts of one heddle joined by a junction). May be
/// empty. Return true to SKIP the pair. It is asked only about segment pairs that passed every other
/// test, with beam_a the beam of the lower segment index; for self contact beam_a == beam_b.
using BeamPairFilter = std::function<bool(int beam_a, int beam_b)>;

/// An axis-aligned box [lo, hi] [m]. The default is the empty box (lo = +inf, hi = -inf), the neutral
/// element of merge().
struct AxisBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

/// The box of a segment inflated by radius + margin: lo = min(a, b) - (r + m), hi = max(a, b) + (r + m).
AxisBox segment_box(const AxisSegment& segment, double margin);

/// The smallest box holding both.
AxisBox merge(const AxisBox& p, const AxisBox& q);

/// True when p and q overlap once both are grown by slack / 2 on every side, i.e. on every axis
/// p.lo <= q.hi + slack and q.lo <= p.hi + slack (closed intervals: touching counts).
bool boxes_overlap(const AxisBox& p, const AxisBox& q, double slack = 0);

/// All pairs of segments whose axis-aligned boxes, inflated by radius + margin, overlap; on different
/// beams (or the same beam when self_contact and |index difference| > self_exclusion), not skipped by
/// the filter, sorted by (first, second), without duplicates. Throws std::invalid_argument if
/// settings.margin < 0.
std::vector<SegmentPair> find_candidate_pairs(std::span<const AxisSegment> segments,
                                              const BroadPhaseSettings& settings,
                                              const BeamPairFilter& skip = {});

/// The candidate pairs of a moving set of segments, kept between calls (a Verlet list).
///
/// The pairs found with the margin grown by a skin s at ends P0 hold every pair whose boxes at margin m
/// overlap at ends P, as long as no end has moved farther than s along any axis: a box's bounds move
/// no more than its ends, lo_m(P) >= lo_(m+s)(P0) and hi_m(P) <= hi_(m+s)(P0). So a call tests only the
/// kept pairs, by the same box test as find_candidate_pairs, and gives exactly its pairs in its order
/// (sorted by (first, second)); it searches again with the grown margin when an end has moved
/// farther, or when the segments (count, radii, beams, indices) or settings are not those of the last
/// search.
///
/// One list serves one filter: it is not compared between calls. The list is a cache: a fresh one
/// gives the same pairs.
///
/// Example:
///   CandidateList list(1e-3);
///   for (...) { move(segments); const auto& pairs = list.pairs(segments, settings, skip); }
class CandidateList {
 public:
  /// skin [m] > 0; throws std::invalid_argument otherwise.
  explicit CandidateList(double skin);
  /// find_candidate_pairs(segments, settings, skip), from the kept pairs where they suffice. The
  /// reference stays valid until the next call.
  const std::vector<SegmentPair>& pairs(std::span<const AxisSegment> segments,
                                        const BroadPhaseSettings& settings, const BeamPairFilter& skip = {});
  int searches() const { return searches_; }  ///< calls that searched the tree
  int calls() const { return calls_; }

 private:
  bool still_covers(std::span<const AxisSegment> segments, const BroadPhaseSettings& settings) const;

  double skin_;
  BroadPhaseSettings searched_{.margin = -1};   // the settings of the last search
  std::vector<AxisSegment> searched_segments_;  // the segments at the last search
  std::vector<SegmentPair> kept_;               // the pairs at margin + skin there
  std::vector<SegmentPair> pairs_;              // the last call's answer
  std::vector<AxisBox> boxes_;                  // scratch: the boxes at the call's margin
  int searches_ = 0, calls_ = 0;
};

/// A bounding-volume tree over segment boxes that can be refitted when segments move without
/// rebuilding. Nodes live in a flat array in depth-first order: the left child of node i is i + 1, and
/// every subtree covers a contiguous range of the internal segment order. Leaves hold at most
/// kLeafSize segments. Each node also records whether all its segments share one beam, and their index
/// range, so that pairs of subtrees that cannot contain an admissible pair are pruned early.
class SegmentTree {
 public:
  static constexpr int kLeafSize = 4;  ///< most segments in a leaf

  /// (Re)builds the tree over the boxes segment_box(s, margin). Throws std::invalid_argument (leaving
  /// the tree as it was) if margin < 0 or a coordinate or radius is not finite. Cost O(n log n); the depth is
  /// at most about 1 + log(n / kLeafSize) / log(8 / 7), and log2(n / kLeafSize) + 1 for evenly spread
  /// segments.
  void build(std::span<const AxisSegment> segments, double margin);

  /// Recomputes all boxes (and beam / index records) bottom-up for moved segments, keeping the topology
  /// and the build margin. The pairs found afterwards are exact; only the pruning may degrade when the
  /// segments have moved far. Cost O(n). Throws std::invalid_argument (leaving the tree as it was)
  /// unless segments.size() == segment_count() and all coordinates and radii are finite.
  void refit(std::span<const AxisSegment> segments);

  /// The candidate pairs among the segments the tree was last built or refitted with, with the rules
  /// of find_candidate_pairs. Pass that same array: its size is checked, while boxes, beams and indices
  /// are those recorded at the last build or refit. The boxes carry the build margin; a different
  /// settings.margin is honoured exactly by an overlap slack of 2 (settings.margin - margin()).
  /// Throws std::invalid_argument unless segments.size() == segment_count() and settings.margin >= 0.
  std::vector<SegmentPair> self_pairs(std::span<const AxisSegment> segments,
                                      const BroadPhaseSettings& settings,
                                      const BeamPairFilter& skip = {}) const;

  std::size_t node_count() const { return nodes_.size(); }
  std::size_t segment_count() const { return items_.size(); }
  double margin() const { return margin_; }
  /// The box around all segments (empty box when there are none).
  AxisBox bounds() const { return nodes_.empty() ? AxisBox{} : nodes_.front().box; }
  /// Number of levels below the root plus one (0 for an empty tree).
  int depth() const;

 private:
  struct Node {
    AxisBox box;
    int first = 0;     ///< start of the covered range in items_
    int size = 0;      ///< number of segments covered
    int right = -1;    ///< right child, -1 for a leaf (the left child is the next node)
    int beam = -1;     ///< the common beam of all covered segments, -1 if they differ
    int index_lo = 0;  ///< smallest segment index covered (meaningful when beam >= 0)
    int index_hi = 0;  ///< largest segment index covered (meaningful when beam >= 0)
  };

  /// A segment's box centre, moved around with it while partitioning (keeps the split cache-friendly;
  /// single precision suffices to choose a split).
  struct Centre {
    float point[3] = {0, 0, 0};
    int segment = 0;
  };
  /// A segment as the tree sees it, stored in tree order so that leaf tests read contiguous memory.
  struct Item {
    AxisBox box;      ///< segment_box(segment, margin_)
    int segment = 0;  ///< position in the caller's segment array
    int beam = 0;     ///< copied from the segment at the last build or refit
    int index = 0;    ///< likewise
  };

  /// Appends the subtree over centres[first, first + size) and returns its node index.
  int build_node(std::vector<Centre>& centres, int first, int size);

  std::vector<Node> nodes_;
  std::vector<Item> items_;
  double margin_ = 0;
};

}  // namespace heddle::full
