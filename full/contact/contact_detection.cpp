#include "full/contact/contact_detection.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>

namespace heddle::full {

namespace {

/// Within this many node intervals of a beam's free end no side is applied to a contact point: there
/// the closest point sits on the end and the normal turns round it as the other beam goes past, so
/// a side, imposed or remembered, would be crossed without anything passing through. At a joined
/// end (a heddle's rod going on into its struts) nothing goes round, and the side is kept: without
/// it a yarn beside the rod slipped into the window between the struts (measured, docs/harness-model.md).
constexpr double kEndZone = 0.5;
/// A found normal is flipped onto a side only when it makes more than 120° with it. Measured on
/// interlock-28's column 1 (pick 1): a yarn sliding up another heddle's rod reached a point where
/// the found normal was nearly vertical, with a small component against the remembered horizontal
/// side (why it turned vertical there was not traced); flipped, it became two contacts of 6 N with
/// gaps of −2 mm that clamped the yarn to the rod and dragged the heddle up.
constexpr double kFlipCosine = 0.5;

bool near_free_end(const Beam& beam, int index, double p, const std::set<std::pair<int, int>>& joined) {
  return (p <= kEndZone && !joined.count({index, 0})) ||
         (p >= static_cast<double>(beam.nodes.size() - 1) - kEndZone && !joined.count({index, 1}));
}

struct AxisPoint {
  int element = 0;
  double xi = 0;
  Eigen::Vector3d r, tangent, d1, d2;
};

// The element (index along the beam) holding chain parameter p, kept within elements [lo, hi]: a
// point at a node shared by elements e and e + 1 (p = 2e + 2) is on e + 1 unless hi = e. A point
// kept to one element is evaluated there, tangent included, even at its ends.
struct ElementRange {
  int lo = 0, hi = std::numeric_limits<int>::max();
};

int element_of(const Beam& beam, double p, ElementRange range) {
  const int n_el = static_cast<int>(beam.elements.size());
  return std::clamp(static_cast<int>(std::floor(p / 2)), std::max(range.lo, 0), std::min(range.hi, n_el - 1));
}

// Element e alone, or any (e < 0).
ElementRange held(int e) {
  return e < 0 ? ElementRange{} : ElementRange{e, e};
}

// The elements spanned by the chain parameters [p0, p1].
ElementRange elements_spanned(double p0, double p1) {
  const int lo = static_cast<int>(std::floor(p0 / 2));
  return {lo, std::max(lo, static_cast<int>(std::ceil(p1 / 2)) - 1)};
}

// Axis point of beam b at chain parameter p (node-index units along beam.nodes).
AxisPoint axis_at(const BeamModel& m, const Beam& beam, const Eigen::VectorXd& x, double p,
                  ElementRange range = {}) {
  const int e = element_of(beam, p, range);
  const double xi = std::clamp(p - 2 * e - 1, -1.0, 1.0);
  const double N[3] = {0.5 * xi * (xi - 1), 1 - xi * xi, 0.5 * xi * (xi + 1)};
  const double dN[3] = {xi - 0.5, -2 * xi, xi + 0.5};
  AxisPoint a;
  a.element = beam.elements[e];
  a.xi = xi;
  a.r.setZero(), a.tangent.setZero(), a.d1.setZero(), a.d2.setZero();
  const auto& nodes = m.elements()[a.element].nodes;
  for (int i = 0; i < 3; ++i) {
    a.r += N[i] * x.segment<3>(9 * nodes[i]);
    a.tangent += dN[i] * x.segment<3>(9 * nodes[i]);
    a.d1 += N[i] * x.segment<3>(9 * nodes[i] + 3);
    a.d2 += N[i] * x.segment<3>(9 * nodes[i] + 6);
  }
  a.tangent.normalize();
  return a;
}

// Nearest point of the segment [a, b] to q: its parameter t in [0, 1] and squared distance d2.
inline void nearest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& q,
                               double& t, double& d2) {
  t = std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
  d2 = (a + t * (b - a) - q).squaredNorm();
}

// The node-to-node polyline of beam nodes [k0, k1] under a tree of axis-aligned boxes, for the
// nearest segment to many points (the samples of a contact zone: a yarn's zone along another
// yarn of its column spans hundreds of nodes, and a scan of all of them per sample was a tenth of
// a whole run, docs/benchmarks.md). nearest() gives exactly what the scan gives: the lowest-numbered
// segment of the smallest distance, and its point on it. Boxes bound a segment's two nodes, so a
// box's distance to q is a lower bound for its segments'; a subtree is skipped only when that bound
// exceeds the best distance so far by more than round-off.
class PolylineBoxes {
 public:
  PolylineBoxes(const Beam& beam, const Eigen::VectorXd& x, int k0, int k1)
      : beam_(beam), x_(x), k0_(k0), k1_(k1) {
    if (k1 > k0) {
      boxes_.resize(4 * static_cast<std::size_t>(k1 - k0));
      build(0, k0, k1);
    }
  }
  int first() const { return k0_; }
  int last() const { return k1_; }

  // Chain parameter k + t of the nearest point (k0 when the polyline has no segment), and its
  // distance to q (infinite when there is no segment).
  std::pair<double, double> nearest_with_distance(const Eigen::Vector3d& q) const {
    Best best{k0_, 0.0, std::numeric_limits<double>::infinity()};
    if (k1_ > k0_) search(0, k0_, k1_, q, best);
    return {best.k + best.t, std::sqrt(best.d2)};
  }
  double nearest(const Eigen::Vector3d& q) const { return nearest_with_distance(q).first; }

 private:
  struct Best {
    int k;
    double t, d2;
  };
  Eigen::Vector3d node(int k) const { return x_.segment<3>(9 * beam_.nodes[k]); }

  void build(std::size_t i, int lo, int hi) {
    if (hi - lo == 1) {
      boxes_[i] = segment_box({node(lo), node(hi), 0.0, 0, 0}, 0.0);
      return;
    }
    const int mid = lo + (hi - lo) / 2;
    build(2 * i + 1, lo, mid), build(2 * i + 2, mid, hi);
    boxes_[i] = merge(boxes_[2 * i + 1], boxes_[2 * i + 2]);
  }
  static double lower_bound(const AxisBox& b, const Eigen::Vector3d& q) {
    return (b.lo - q).cwiseMax(q - b.hi).cwiseMax(0.0).squaredNorm();
  }
  void search(std::size_t i, int lo, int hi, const Eigen::Vector3d& q, Best& best) const {
    if (hi - lo == 1) {
      double t, d2;
      nearest_on_segment(node(lo), node(hi), q, t, d2);
      if (d2 < best.d2 || (d2 == best.d2 && lo < best.k)) best = {lo, t, d2};
      return;
    }
    const int mid = lo + (hi - lo) / 2;
    const std::size_t l = 2 * i + 1, r = 2 * i + 2;
    const double dl = lower_bound(boxes_[l], q), dr = lower_bound(boxes_[r], q);
    auto visit = [&](std::size_t c, double d, int a, int b) {
      if (d <= best.d2 * (1 + 1e-9) + 1e-300) search(c, a, b, q, best);
    };
    if (dl <= dr) {  // the nearer box first: the best distance shrinks sooner
      visit(l, dl, lo, mid), visit(r, dr, mid, hi);
    } else {
      visit(r, dr, mid, hi), visit(l, dl, lo, mid);
    }
  }

  const Beam& beam_;
  const Eigen::VectorXd& x_;
  int k0_, k1_;
  std::vector<AxisBox> boxes_;  // broad_phase.hpp's boxes, in chain order
};

// Closest point of beam b's axis to q over the chain parameters [p0, p1]: the polyline gives the
// starting element (through `boxes` when they cover the same nodes), then Newton on each candidate
// element's quadratic axis with exact derivatives (r_ξ, r_ξξ), ξ clamped to the element and to
// [p0, p1].
/// `start`, when not NaN, is that polyline point (PolylineBoxes::nearest of q over the same nodes).
double project(const BeamModel& m, const Beam& beam, const Eigen::VectorXd& x, const Eigen::Vector3d& q,
               double p0, double p1, const PolylineBoxes* boxes = nullptr,
               double start = std::numeric_limits<double>::quiet_NaN()) {
  double best = p0, best_d = std::numeric_limits<double>::infinity();
  const int k0 = static_cast<int>(std::floor(p0)), k1 = static_cast<int>(std::ceil(p1));
  if (!std::isnan(start)) {
    best = start;
  } else if (boxes && boxes->first() == k0 && boxes->last() == k1 && k1 > k0) {
    best = boxes->nearest(q);
  } else {
    for (int k = k0; k < k1; ++k) {
      double t, d;
      nearest_on_segment(x.segment<3>(9 * beam.nodes[k]), x.segment<3>(9 * beam.nodes[k + 1]), q, t, d);
      if (d < best_d) best_d = d, best = k + t;
    }
  }
  const int n_el = static_cast<int>(beam.elements.size());
  const int e0 = std::clamp(static_cast<int>(std::floor(best / 2)) - 1, 0, n_el - 1);
  const int e1 = std::clamp(static_cast<int>(std::floor(best / 2)) + 1, 0, n_el - 1);
  best_d = std::numeric_limits<double>::infinity();
  double result = best;
  for (int e = e0; e <= e1; ++e) {
    const auto& nodes = m.elements()[beam.elements[e]].nodes;
    const Eigen::Vector3d r0 = x.segment<3>(9 * nodes[0]), r1 = x.segment<3>(9 * nodes[1]),
                          r2 = x.segment<3>(9 * nodes[2]);
    const double lo = std::max(-1.0, p0 - 2 * e - 1), hi = std::min(1.0, p1 - 2 * e - 1);
    if (lo > hi) continue;
    double xi = std::clamp(best - 2 * e - 1, lo, hi);
    Eigen::Vector3d r;
    for (int it = 0; it < 12; ++it) {
      r = 0.5 * xi * (xi - 1) * r0 + (1 - xi * xi) * r1 + 0.5 * xi * (xi + 1) * r2;
      const Eigen::Vector3d rx = (xi - 0.5) * r0 - 2 * xi * r1 + (xi + 0.5) * r2;
      const Eigen::Vector3d rxx = r0 - 2 * r1 + r2;
      const double g = (r - q).dot(rx), H = rx.squaredNorm() + (r - q).dot(rxx);
      const double next = std::clamp(H > 0 ? xi - g / H : (g > 0 ? lo : hi), lo, hi);
      if (std::abs(next - xi) < 1e-14) break;
      xi = next;
    }
    r = 0.5 * xi * (xi - 1) * r0 + (1 - xi * xi) * r1 + 0.5 * xi * (xi + 1) * r2;
    const double d = (r - q).squaredNorm();
    if (d < best_d) best_d = d, result = 2 * e + 1 + xi;
  }
  return result;
}

// Position and its first two derivatives along beam b's axis at chain parameter p (node-index
// units; p = 2e + 1 + ξ on element e, so d/dp = d/dξ).
struct AxisJet {
  Eigen::Vector3d r, rp, rpp;
};

AxisJet axis_jet(const BeamModel& m, const Beam& beam, const Eigen::VectorXd& x, double p,
                 ElementRange range = {}) {
  const int e = element_of(beam, p, range);
  const double xi = std::clamp(p - 2 * e - 1, -1.0, 1.0);
  const auto& nodes = m.elements()[beam.elements[e]].nodes;
  const Eigen::Vector3d r0 = x.segment<3>(9 * nodes[0]), r1 = x.segment<3>(9 * nodes[1]),
                        r2 = x.segment<3>(9 * nodes[2]);
  return {0.5 * xi * (xi - 1) * r0 + (1 - xi * xi) * r1 + 0.5 * xi * (xi + 1) * r2,
          (xi - 0.5) * r0 - 2 * xi * r1 + (xi + 0.5) * r2, r0 - 2 * r1 + r2};
}

// The closest pair of axis points of beams A and B near (pa, pb), pa in [a0, a1], pb in [b0, b1]:
// two alternating projections (each the global closest point over its range), then Newton on
// ½|r_A(pa) − r_B(pb)|² with exact first and second derivatives, a parameter at its bound held
// there while the gradient pushes it out. Newton converges quadratically where alternating
// projection converges at the rate cos²φ (φ the crossing angle): after a fixed number of
// alternations the point still depended on the sample it started from, and jumped when the
// nearest sample changed.
std::pair<double, double> closest_pair(const BeamModel& m, const Beam& A, const Beam& B,
                                       const Eigen::VectorXd& x, double pa, double a0, double a1, double b0,
                                       double b1) {
  const ElementRange ea = elements_spanned(a0, a1), eb = elements_spanned(b0, b1);
  double pb = project(m, B, x, axis_at(m, A, x, pa, ea).r, b0, b1);
  for (int it = 0; it < 2; ++it) {
    pa = project(m, A, x, axis_at(m, B, x, pb, eb).r, a0, a1);
    pb = project(m, B, x, axis_at(m, A, x, pa, ea).r, b0, b1);
  }
  for (int it = 0; it < 20; ++it) {
    const AxisJet ja = axis_jet(m, A, x, pa, ea), jb = axis_jet(m, B, x, pb, eb);
    const Eigen::Vector3d d = ja.r - jb.r;
    Eigen::Vector2d g(d.dot(ja.rp), -d.dot(jb.rp));
    Eigen::Matrix2d H;
    H << ja.rp.squaredNorm() + d.dot(ja.rpp), -ja.rp.dot(jb.rp), -ja.rp.dot(jb.rp),
        jb.rp.squaredNorm() - d.dot(jb.rpp);
    // A parameter at its bound with the gradient pointing out of the range stays there.
    const bool hold_a = (pa <= a0 && g[0] > 0) || (pa >= a1 && g[0] < 0);
    const bool hold_b = (pb <= b0 && g[1] > 0) || (pb >= b1 && g[1] < 0);
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    if (hold_a && hold_b) break;
    if (hold_a || hold_b) {
      const int k = hold_a ? 1 : 0;
      if (!(H(k, k) > 0)) break;
      step[k] = -g[k] / H(k, k);
    } else {
      if (!(H(0, 0) > 0 && H.determinant() > 1e-12 * H(0, 0) * H(1, 1))) break;  // not convex here
      step = -H.inverse() * g;
    }
    const double na = std::clamp(pa + step[0], a0, a1), nb = std::clamp(pb + step[1], b0, b1);
    // A Newton step must not lengthen the distance (away from the basin it is not convex).
    if ((axis_at(m, A, x, na, ea).r - axis_at(m, B, x, nb, eb).r).squaredNorm() >
        d.squaredNorm() * (1 + 1e-12))
      break;
    const bool done = std::abs(na - pa) < 1e-12 && std::abs(nb - pb) < 1e-12;
    pa = na, pb = nb;
    if (done) break;
  }
  return {pa, pb};
}

// Boundary point of an elliptic section (semi-axes a along d1, b along d2) facing direction v.
Eigen::Vector2d facing(const SectionMoments& s, const AxisPoint& p, const Eigen::Vector3d& v) {
  const double m1 = v.dot(p.d1.normalized()), m2 = v.dot(p.d2.normalized());
  const double norm = std::sqrt(s.a * s.a * m1 * m1 + s.b * s.b * m2 * m2);
  if (!(norm > 1e-14 * s.outer_radius())) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(s.a * s.a * m1, s.b * s.b * m2) / norm;
}

struct Zone {
  int beam_a, beam_b;
  int a0, a1, b0, b1;  // node intervals
};

double chain_length(const Beam& beam, const Eigen::VectorXd& x, int n0, int n1) {
  double L = 0;
  for (int k = n0; k < n1; ++k)
    L += (x.segment<3>(9 * beam.nodes[k + 1]) - x.segment<3>(9 * beam.nodes[k])).norm();
  return L;
}

std::vector<Zone> proximity_zones(const std::vector<AxisSegment>& segs,
                                  const std::vector<SegmentPair>& pairs) {
  // Union-find over candidate pairs of the same beam pair whose indices differ by at most 1.
  std::vector<int> parent(pairs.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  struct Key {
    int ba, bb, ia, ib, k;
  };
  std::vector<Key> keys;
  keys.reserve(pairs.size());
  for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
    const AxisSegment* s = &segs[pairs[k].first];
    const AxisSegment* t = &segs[pairs[k].second];
    if (s->beam > t->beam) std::swap(s, t);
    keys.push_back({s->beam, t->beam, s->index, t->index, k});
  }
  auto before = [](const Key& p, const Key& q) {
    return std::tie(p.ba, p.bb, p.ia, p.ib) < std::tie(q.ba, q.bb, q.ia, q.ib);
  };
  // The broad phase gives the pairs sorted by segment, and the segments come beam by beam in chain
  // order, so the keys arrive sorted by (ba, ia, bb, ib): within each run of one ba, a stable
  // counting sort by bb gives (ba, bb, ia, ib) in linear time (a general sort of the keys was a
  // tenth of the detection's time). Other input takes the general sort.
  auto arrival = [](const Key& p, const Key& q) {
    return std::tie(p.ba, p.ia, p.bb, p.ib) < std::tie(q.ba, q.ia, q.bb, q.ib);
  };
  int beam_count = 0;
  for (const Key& k : keys)
    beam_count = std::max({beam_count, k.ba + 1, k.bb + 1});
  if (std::is_sorted(keys.begin(), keys.end(), arrival) &&
      std::all_of(keys.begin(), keys.end(), [](const Key& k) { return k.ba >= 0 && k.bb >= 0; })) {
    std::vector<Key> sorted(keys.size());
    std::vector<std::size_t> count(static_cast<std::size_t>(beam_count) + 1);
    for (std::size_t run = 0; run < keys.size();) {
      std::size_t end = run;
      while (end < keys.size() && keys[end].ba == keys[run].ba)
        ++end;
      std::fill(count.begin(), count.end(), 0);
      for (std::size_t i = run; i < end; ++i)
        ++count[keys[i].bb + 1];
      for (std::size_t b = 1; b < count.size(); ++b)
        count[b] += count[b - 1];
      for (std::size_t i = run; i < end; ++i)
        sorted[run + count[keys[i].bb]++] = keys[i];
      run = end;
    }
    keys = std::move(sorted);
  } else {
    std::sort(keys.begin(), keys.end(), before);
  }
  // Each key is joined with the later keys of its beam pair at (ia, ib + 1) and (ia + 1, ib − 1 to
  // ib + 1): along two parallel yarns an index ia has dozens of candidates ib, and a scan of all of
  // them was a tenth of a run (docs/benchmarks.md). The first key at or after (ia + 1, ib − 1) does
  // not go back as the keys go on (that target grows with the key), so one cursor finds it for all.
  std::size_t next = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Key& ki = keys[i];
    auto join = [&](std::size_t j) { parent[find(keys[j].k)] = find(ki.k); };
    auto same_row = [&](std::size_t j, int ia) {
      return j < keys.size() && keys[j].ba == ki.ba && keys[j].bb == ki.bb && keys[j].ia == ia;
    };
    if (same_row(i + 1, ki.ia) && keys[i + 1].ib == ki.ib + 1) join(i + 1);
    const Key first{ki.ba, ki.bb, ki.ia + 1, ki.ib - 1, 0};
    next = std::max(next, i + 1);
    while (next < keys.size() && before(keys[next], first))
      ++next;
    for (std::size_t j = next; same_row(j, ki.ia + 1) && keys[j].ib <= ki.ib + 1; ++j)
      join(j);
  }
  // One zone per root, in the order of the roots' pair indices.
  std::vector<int> zone_of(pairs.size(), -1);
  std::vector<std::pair<int, Zone>> zones;  // (root, zone)
  for (const Key& k : keys) {
    const int root = find(k.k);
    if (zone_of[root] < 0) {
      zone_of[root] = static_cast<int>(zones.size());
      zones.push_back({root, Zone{k.ba, k.bb, k.ia, k.ia + 1, k.ib, k.ib + 1}});
      continue;
    }
    Zone& z = zones[zone_of[root]].second;
    z.a0 = std::min(z.a0, k.ia), z.a1 = std::max(z.a1, k.ia + 1);
    z.b0 = std::min(z.b0, k.ib), z.b1 = std::max(z.b1, k.ib + 1);
  }
  std::sort(zones.begin(), zones.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  std::vector<Zone> out;
  for (const auto& [root, z] : zones)
    out.push_back(z);
  return out;
}

// The enclosure that pairs beams a and b (one inner, the other a part of its loop), if any.
const Enclosure* enclosure_of(const DetectionSettings& settings, int a, int b) {
  for (const Enclosure& e : settings.enclosures) {
    const int other = e.inner_beam == a ? b : (e.inner_beam == b ? a : -1);
    if (other >= 0 && std::find(e.loop_beams.begin(), e.loop_beams.end(), other) != e.loop_beams.end())
      return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<DetectedContact> detect_contacts(const BeamModel& model, const Eigen::VectorXd& x,
                                             const DetectionSettings& settings, const ImposedSides& sides,
                                             CandidateList* candidates) {
  const auto& beams = model.beams();
  double smallest_radius = std::numeric_limits<double>::infinity();
  std::vector<AxisSegment> segs;
  std::vector<double> mean_node_spacing(beams.size());  // in the reference, for the sample grids
  for (int b = 0; b < static_cast<int>(beams.size()); ++b) {
    const double R = model.properties()[beams[b].property].section.outer_radius();
    smallest_radius = std::min(smallest_radius, R);
    const int last = static_cast<int>(beams[b].nodes.size()) - 1;
    mean_node_spacing[b] = last > 0 ? chain_length(beams[b], model.reference(), 0, last) / last : 0;
    for (int k = 0; k + 1 < static_cast<int>(beams[b].nodes.size()); ++k)
      segs.push_back({x.segment<3>(9 * beams[b].nodes[k]), x.segment<3>(9 * beams[b].nodes[k + 1]), R, b, k});
  }
  if (segs.empty()) return {};
  const double margin = settings.margin > 0 ? settings.margin : smallest_radius;
  const BroadPhaseSettings broad{.margin = margin};
  std::vector<SegmentPair> searched;
  if (!candidates) searched = find_candidate_pairs(segs, broad, settings.skip);
  const std::vector<SegmentPair>& pairs =
      candidates ? candidates->pairs(segs, broad, settings.skip) : searched;

  std::vector<DetectedContact> out;
  for (Zone z : proximity_zones(segs, pairs)) {
    const Enclosure* enclosure = enclosure_of(settings, z.beam_a, z.beam_b);  // either order
    // The sampled beam. Where one beam's interval is more than twice as long as the other's (a
    // yarn round a cylinder, past a long rod element) it is that one: a point of the short axis
    // is about equally far from all of the long one. Otherwise (two yarns, a yarn along a ring) it is
    // the one whose sample grid is finer where the zone is (by more than 10 %; else the
    // lower-numbered beam): each wrap point carries the contact of its sample interval, and a
    // choice by the lengths alone swapped between two nearly parallel yarns as their intervals
    // changed, and with it the number of points along their contact, five times over (measured,
    // docs/harness-model.md, eighth session).
    //
    // Samples sit on a grid fixed to the material of the sampled beam (spacing_fraction of the
    // smaller radius, at most 4 per node interval of the reference mesh), not spread over the zone:
    // when the zone grows or shrinks the other points keep their place.
    const double spacing = settings.spacing_fraction *
                           std::min(model.properties()[beams[z.beam_a].property].section.outer_radius(),
                                    model.properties()[beams[z.beam_b].property].section.outer_radius());
    auto per_node_of = [&](int b) {
      return std::clamp(static_cast<int>(std::ceil(mean_node_spacing[b] / spacing)), 1, 4);
    };
    auto sample_length = [&](int b, int n0, int n1) {
      const int k = std::clamp((n0 + n1) / 2, 0, static_cast<int>(beams[b].nodes.size()) - 2);
      return chain_length(beams[b], model.reference(), k, k + 1) / per_node_of(b);
    };
    const double length_a = chain_length(beams[z.beam_a], x, z.a0, z.a1),
                 length_b = chain_length(beams[z.beam_b], x, z.b0, z.b1);
    const bool sample_b = length_b > 2 * length_a ||
                          (length_a <= 2 * length_b &&
                           1.1 * sample_length(z.beam_b, z.b0, z.b1) < sample_length(z.beam_a, z.a0, z.a1));
    if (sample_b) {
      std::swap(z.beam_a, z.beam_b);
      std::swap(z.a0, z.b0);
      std::swap(z.a1, z.b1);
    }
    const Beam& A = beams[z.beam_a];
    const Beam& B = beams[z.beam_b];
    const SectionMoments& sa = model.properties()[A.property].section;
    const SectionMoments& sb = model.properties()[B.property].section;
    const double Ra = sa.outer_radius(), Rb = sb.outer_radius();
    const double reach = Ra + Rb + margin;
    // B's interval grows by one node each side so projections are not clipped at the zone's edge.
    const double q0 = std::max(0, z.b0 - 1), q1 = std::min(static_cast<int>(B.nodes.size()) - 1, z.b1 + 1);
    const PolylineBoxes b_boxes(B, x, static_cast<int>(q0), static_cast<int>(q1));
    const int per_node = per_node_of(z.beam_a);
    const int first_sample = z.a0 * per_node, last_sample = z.a1 * per_node;
    const int samples = last_sample - first_sample + 1;
    struct Sample {
      double pa, pb, dist;
      bool closest = false;          // a closest pair: both points follow in the tangent
      int held_a = -1, held_b = -1;  // a crossing's point held to this element of A, of B (-1: free)
      int stop_a = 0, stop_b = 0;    // ... at which of its ends (DetectedContact::stop_a)
    };
    // A crossing's points. Quadratic elements meet at an angle, and a yarn bent round a wire has
    // its corner at a node: the distance along the yarn then has a minimum on each element astride
    // the node, nearly equal. One point at the nearer one jumped to the other as the parts moved,
    // its normal turning by the corner angle, and the contact set cycled between the two without
    // end (interlock-28, docs/harness-model.md, tenth session). So where a neighbouring element of
    // either beam has a minimum of its own inside it (not at the shared node), within the reach, it
    // is a point too, and each of the two keeps its element of that beam: neither passes the node
    // into the other. Otherwise the one point, free to slide past the node.
    auto crossing_points = [&](const Sample& closest) {
      std::vector<Sample> found{closest};
      for (const bool on_a : {true, false}) {
        const Beam& K = on_a ? A : B;  // the beam whose neighbouring elements are looked at
        const double p = on_a ? closest.pa : closest.pb;
        const int n_el = static_cast<int>(K.elements.size());
        const int e = element_of(K, p, {});
        for (const int en : {e - 1, e + 1}) {
          if (en < 0 || en >= n_el) continue;
          const double lo = 2.0 * en, hi = lo + 2;
          Sample s = closest;
          if (on_a) {
            std::tie(s.pa, s.pb) = closest_pair(model, A, B, x, std::clamp(p, lo, hi), lo, hi, q0, q1);
          } else {
            std::tie(s.pb, s.pa) = closest_pair(model, B, A, x, std::clamp(p, lo, hi), lo, hi, z.a0, z.a1);
          }
          if (!(std::abs((on_a ? s.pa : s.pb) - lo - 1) < 1 - 1e-9)) continue;  // at the node: no own minimum
          (on_a ? s.held_a : s.held_b) = en;
          s.dist =
              (axis_at(model, B, x, s.pb, held(s.held_b)).r - axis_at(model, A, x, s.pa, held(s.held_a)).r)
                  .norm();
          if (!(s.dist < reach)) continue;
          // Each stops at the node they share, and may still run past its other end.
          (on_a ? s.stop_a : s.stop_b) = en > e ? kStopBelow : kStopAbove;
          if (on_a ? found[0].held_a < 0 : found[0].held_b < 0)
            (on_a ? found[0].held_a : found[0].held_b) = e;
          (on_a ? found[0].stop_a : found[0].stop_b) |= en > e ? kStopAbove : kStopBelow;
          found.push_back(s);
        }
      }
      return found;
    };
    auto flush = [&](std::vector<Sample>& run) {
      if (run.empty()) return;
      const auto min_it =
          std::min_element(run.begin(), run.end(), [](auto& p, auto& q) { return p.dist < q.dist; });
      const double r_min = std::min(Ra, Rb);
      // The run's closest pair of axis points, from its nearest sample.
      Sample closest = *min_it;
      std::tie(closest.pa, closest.pb) = closest_pair(model, A, B, x, min_it->pa, z.a0, z.a1, q0, q1);
      const AxisPoint pa = axis_at(model, A, x, closest.pa), pb = axis_at(model, B, x, closest.pb);
      closest.dist = (pb.r - pa.r).norm();
      closest.closest = true;
      // A crossing has a V-shaped distance: it rises by R_min within 2 sqrt(2 d R_min + R_min²) / sin φ
      // along A of its minimum d (two straight cylinders). It is a crossing when the distance is more
      // than R_min above d at 1.25 times that half-length on both sides of the closest pair (or the
      // beam ends first); a flatter distance is a wrap or a parallel contact (a yarn along a ring,
      // over a cylinder), which keeps every sample. Probed on the axis, not read off the samples:
      // on a 10 mm rod element the samples are 2.5 mm apart, and a yarn crossing it between two of
      // them was taken for a wrap and its contact lost (measured, docs/harness-model.md).
      const double sin_phi = pa.tangent.cross(pb.tangent).norm();
      bool crossing = sin_phi > 0.5;
      if (crossing) {
        const double half = 1.25 * std::sqrt(2 * closest.dist * r_min + r_min * r_min) / sin_phi;
        const double dp_half = half / std::max(axis_jet(model, A, x, closest.pa).rp.norm(), 1e-300);
        const double last_node = static_cast<double>(A.nodes.size() - 1);
        for (const double probe : {closest.pa - dp_half, closest.pa + dp_half}) {
          if (probe < 0 || probe > last_node) continue;  // the beam ends within the V
          const Eigen::Vector3d ra = axis_at(model, A, x, probe).r;
          const double d = (axis_at(model, B, x, project(model, B, x, ra, q0, q1, &b_boxes)).r - ra).norm();
          if (d <= closest.dist + r_min) crossing = false;
        }
      }
      std::vector<Sample> points = run;
      if (crossing) {
        points = crossing_points(closest);
      } else {
        // Along a wrap the samples keep their material place, so the closest approach would jump
        // from sample to sample where the gap is U-shaped (a yarn in the crown of an eyelet ring):
        // each strict local minimum of the distance (a run's end counting as one when it is nearer
        // than its one neighbour) is replaced by the exact closest pair near it, which moves
        // continuously with the configuration. Where the minimum passes midway between two samples,
        // the sample given back and the one taken have equal gaps: no force jump.
        const double dp = 1.0 / per_node;
        const double inf = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < run.size(); ++i) {
          const double before = i > 0 ? run[i - 1].dist : inf,
                       after = i + 1 < run.size() ? run[i + 1].dist : inf;
          if (!(run[i].dist <= before && run[i].dist < after)) continue;
          // Only a distinct minimum (the gap rising by 1 % of R_min within a sample each side) is a
          // point contact; a conforming wrap (a yarn round a cylinder) keeps its samples.
          if (i > 0 && i + 1 < run.size() && before + after - 2 * run[i].dist < 0.01 * r_min) continue;
          Sample s = run[i];
          std::tie(s.pa, s.pb) =
              closest_pair(model, A, B, x, run[i].pa, std::max<double>(z.a0, run[i].pa - dp),
                           std::min<double>(z.a1, run[i].pa + dp), q0, q1);
          s.dist = (axis_at(model, B, x, s.pb).r - axis_at(model, A, x, s.pa).r).norm();
          s.closest = true;  // the same element a crossing would give: no jump between the two
          if (s.dist < run[i].dist) points[i] = s;
        }
      }
      const double dp = 1.0 / per_node;
      for (const Sample& s : points) {
        const AxisPoint a = axis_at(model, A, x, s.pa, held(s.held_a)),
                        b = axis_at(model, B, x, s.pb, held(s.held_b));
        Eigen::Vector3d d = b.r - a.r;
        Eigen::Vector3d n;
        if (d.norm() > 1e-3 * (Ra + Rb)) {
          n = d.normalized();
        } else {
          n = a.tangent.cross(b.tangent);
          if (n.norm() < 1e-6) n = a.tangent.unitOrthogonal();
          n.normalize();
        }
        bool flipped = false;
        if (!near_free_end(A, z.beam_a, s.pa, settings.joined_ends) &&
            !near_free_end(B, z.beam_b, s.pb, settings.joined_ends)) {
          Eigen::Vector3d side = Eigen::Vector3d::Zero();  // along which B lies from A; zero: unknown
          const auto key = std::minmax(z.beam_a, z.beam_b);
          if (enclosure) {
            // Outward from the loop's centre through the loop part's point: B lies that way from A
            // when B is the loop part, the other way when A is.
            const Eigen::Vector3d centre = 0.5 * (x.segment<3>(9 * enclosure->centre_node_a) +
                                                  x.segment<3>(9 * enclosure->centre_node_b));
            side = enclosure->inner_beam == z.beam_a ? Eigen::Vector3d(b.r - centre)
                                                     : Eigen::Vector3d(centre - a.r);
          } else if (auto it = sides.find({key.first, key.second}); it != sides.end())
            side = (z.beam_a == key.first) ? it->second : Eigen::Vector3d(-it->second);
          else if (settings.side_of)
            side = settings.side_of(z.beam_a, z.beam_b, s.pa, s.pb);
          // Flipped only when clearly against the side: a normal nearly across it (the closest point
          // has gone round the part) carries no information on which side B is.
          if (n.dot(side) < -kFlipCosine * side.norm()) n = -n, flipped = true;
        }
        out.push_back({z.beam_a,
                       z.beam_b,
                       {a.element, a.xi, facing(sa, a, n)},
                       {b.element, b.xi, facing(sb, b, -n)},
                       n,
                       s.pa,
                       s.pb,
                       dp,
                       crossing || s.closest,
                       flipped,
                       s.stop_a,
                       s.stop_b});
      }
      run.clear();
    };
    // A sample is kept within the reach, and a sample nearer than both neighbours also within the
    // reach plus half the distance to its farther neighbour: the closest approach of a crossing lies
    // within half a sample interval of such a sample (on a rod sampled every 2.5 mm, a yarn crossing
    // between two samples was otherwise not seen at all). The pair refined from it decides.
    //
    // Most samples of a zone are far from B (two yarns of a column side by side, a yarn passing
    // another heddle's rod), and the keep test below cannot take them: one whose distance exceeds
    // reach + h_max / 2 (h_max the largest distance between neighbouring samples) is neither kept
    // nor keeps a neighbour from being the nearer one. Its projection on B is skipped when a lower
    // bound of its distance already says so: B's axis lies within sag_b of its node polyline (a
    // quadratic element's axis leaves the chord between two of its nodes by at most
    // |r0 − 2 r1 + r2| / 8), so the polyline's distance minus sag_b bounds the axis distance from
    // below, and so does such a bound at an earlier sample minus the distance between the two
    // samples. The samples kept, and so the points, are those of projecting every sample.
    std::vector<Eigen::Vector3d> ra(samples);
    std::vector<double> pb(samples), dist(samples);
    double h_max = 0;
    for (int i = 0; i < samples; ++i) {
      ra[i] = axis_at(model, A, x, double(first_sample + i) / per_node).r;
      if (i > 0) h_max = std::max(h_max, (ra[i] - ra[i - 1]).norm());
    }
    double sag_b = 0;
    for (int e = static_cast<int>(q0) / 2; e < static_cast<int>(B.elements.size()) && 2 * e < q1; ++e) {
      const auto& en = model.elements()[B.elements[e]].nodes;
      sag_b = std::max(
          sag_b,
          (x.segment<3>(9 * en[0]) - 2 * x.segment<3>(9 * en[1]) + x.segment<3>(9 * en[2])).norm() / 8);
    }
    // (No bound without a polyline segment: a one-node window is projected as it is.)
    const double far = q1 > q0 ? reach + 0.5 * h_max : std::numeric_limits<double>::infinity();
    int anchor = -1;          // the last sample whose polyline distance was computed
    double anchor_bound = 0;  // its lower bound of the axis distance
    for (int i = 0; i < samples; ++i) {
      dist[i] = std::numeric_limits<double>::infinity();
      if (anchor >= 0 && anchor_bound - (ra[i] - ra[anchor]).norm() > far) continue;
      const auto [start, polyline_distance] = b_boxes.nearest_with_distance(ra[i]);
      anchor = i, anchor_bound = polyline_distance - sag_b;
      if (anchor_bound > far) continue;
      pb[i] = project(model, B, x, ra[i], q0, q1, &b_boxes, q1 > q0 ? start : std::nan(""));
      dist[i] = (axis_at(model, B, x, pb[i]).r - ra[i]).norm();
    }
    std::vector<Sample> run;
    for (int i = 0; i < samples; ++i) {
      const bool before = i > 0, after = i + 1 < samples;
      const bool nearest = (!before || dist[i] <= dist[i - 1]) && (!after || dist[i] <= dist[i + 1]);
      const double h =
          std::max(before ? (ra[i] - ra[i - 1]).norm() : 0.0, after ? (ra[i + 1] - ra[i]).norm() : 0.0);
      if (dist[i] < reach || (nearest && dist[i] < reach + 0.5 * h)) {
        run.push_back({double(first_sample + i) / per_node, pb[i], dist[i]});
      } else {
        flush(run);
      }
    }
    flush(run);
  }
  return out;
}

}  // namespace heddle::full
