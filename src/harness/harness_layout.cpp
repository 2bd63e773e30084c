#include "src/harness/harness_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "src/core/input_error.hpp"

namespace heddle {

namespace {
/// Distance from p to the polyline through `points` [m].
double distance_to_polyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d a = points[i], ab = points[i + 1] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  if (points.size() == 1) best = (points[0] - p).norm();
  return best;
}
}  // namespace

const char* to_string(PartKind k) {
  switch (k) {
    case PartKind::cord:
      return "cord";
    case PartKind::rod:
      return "rod";
    case PartKind::strut:
      return "strut";
    case PartKind::ring:
      return "ring";
    case PartKind::yarn:
      return "yarn";
  }
  return "?";
}

std::vector<int> LayoutHeddle::beams() const {
  return {cord, rod_up, struts[0], struts[1], ring_up, ring_down, struts[2], struts[3], rod_down};
}

double fabric_z(const HarnessCase& c, int layer) {
  return -layer * c.yarn.layer_pitch_fabric;
}
double letoff_z(const HarnessCase& c, int layer) {
  return c.yarn.letoff_drop - layer * c.yarn.layer_pitch_letoff;
}
double column_y(const HarnessCase& c, int column) {
  return column * c.yarn.column_pitch;
}
double yarn_end_y(const HarnessCase& c, int column, int layer) {
  return column_y(c, column) + layer * c.yarn.layer_pitch_y;
}

std::vector<int> warp_columns(const HarnessCase& c) {
  std::vector<int> columns;
  for (const HeddleAssignment& h : c.heddles)
    columns.push_back(h.column);
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  return columns;
}

HarnessCase column_case(const HarnessCase& c, int column, std::vector<int>* heddles) {
  return columns_case(c, {column}, heddles);
}

HarnessCase columns_case(const HarnessCase& c, const std::vector<int>& columns, std::vector<int>* heddles) {
  HarnessCase sub = c;
  sub.heddles.clear(), sub.heddle_numbers.clear();
  std::vector<int> kept;
  for (int k = 0; k < c.heddle_count(); ++k)
    if (std::find(columns.begin(), columns.end(), c.heddles[k].column) != columns.end()) {
      kept.push_back(k);
      sub.heddles.push_back(c.heddles[k]);
      sub.heddle_numbers.push_back(c.heddle_number(k));
    }
  for (std::vector<int>& row : sub.card.rows) {
    std::vector<int> cut;
    for (int k : kept)
      cut.push_back(k < static_cast<int>(row.size()) ? row[k] : 0);
    row = std::move(cut);
  }
  if (heddles) *heddles = std::move(kept);
  return sub;
}

namespace {

using Eigen::Vector3d;

/// 2 n + 1 points evenly spaced from a to b.
std::vector<Vector3d> straight(const Vector3d& a, const Vector3d& b, int n) {
  std::vector<Vector3d> p;
  for (int k = 0; k <= 2 * n; ++k)
    p.push_back(a + (b - a) * (double(k) / (2 * n)));
  return p;
}

int add_beam(HarnessLayout& h, std::string name, PartKind kind, int heddle, int yarn, const PartSpec& spec,
             std::vector<Vector3d> points, const Vector3d& d1_hint) {
  LayoutBeam b;
  b.name = std::move(name);
  b.kind = kind;
  b.heddle = heddle;
  b.yarn = yarn;
  b.spec = spec;
  b.d1_hints.assign(points.size(), d1_hint);
  b.points = std::move(points);
  h.beams.push_back(std::move(b));
  return static_cast<int>(h.beams.size()) - 1;
}

}  // namespace

double near_element_size(const HarnessCase& c) {
  const YarnSpec& y = c.yarn;
  if (y.element_size_near > 0) return y.element_size_near;
  // Under tension T a yarn of bending stiffness EI bends over a support within √(EI/T), and it
  // cannot bend tighter than round the ring's tube (axis distance r_yarn + r_ring). Measured on the
  // heddle check at T = 1 N, H = 50 mm (√(EI/T) = 0.7 mm, tube 0.75 mm): 0.23 mm elements stall at a
  // crown force of 0.2 N, 0.15 mm converge with 19 cut-backs, 0.1 mm with 7.
  const double r = y.section.radius;
  const double EI =
      y.section.material.bending_factor * y.section.material.young * std::numbers::pi * r * r * r * r / 4;
  return std::min(std::sqrt(EI / y.tension), r + c.heddle.ring.radius) / 7;
}

namespace {

/// Node points of a yarn from a to b: elements of `near` over [own_lo, own_hi] (the material that
/// bends over its own eyelet's ring during the run), 5 near (at most element_size_far) elsewhere in
/// the heddle zone [x0, x1] (where it only passes other heddles' rods), element_size_far outside;
/// x measured along a → b.
std::vector<Vector3d> yarn_points(const YarnSpec& y, double near, const Vector3d& a, const Vector3d& b,
                                  double x0, double x1, double own_lo, double own_hi) {
  const double L = b.x() - a.x();
  std::vector<double> s{0};  // x of the element ends
  auto run = [&](double from, double to, double h) {
    if (to <= from) return;
    const int n = std::max(1, static_cast<int>(std::ceil((to - from) / h - 1e-9)));
    for (int k = 1; k <= n; ++k)
      s.push_back(from + (to - from) * k / n);
  };
  x0 = std::clamp(std::min(x0, own_lo), 0.0, L);
  x1 = std::clamp(std::max(x1, own_hi), x0, L);
  const double e0 = std::clamp(own_lo, x0, x1), e1 = std::clamp(own_hi, e0, x1);
  const double mid = std::min(y.element_size_far, 5 * near);
  run(0, x0, y.element_size_far);
  run(x0, e0, mid);
  run(e0, e1, near);
  run(e1, x1, mid);
  run(x1, L, y.element_size_far);
  std::vector<Vector3d> p;
  for (std::size_t e = 0; e + 1 < s.size(); ++e) {
    p.push_back(a + (b - a) * (s[e] / L));
    p.push_back(a + (b - a) * (0.5 * (s[e] + s[e + 1]) / L));
  }
  p.push_back(b);
  return p;
}

}  // namespace

HarnessLayout build_layout(const HarnessCase& c) {
  HarnessLayout h;
  const HeddleSpec& hs = c.heddle;
  const double a = 0.5 * hs.eyelet_height, b = 0.5 * hs.eyelet_width, rise = hs.strut_rise;
  const double L = c.yarn.length;
  const Vector3d ex = Vector3d::UnitX(), ez = Vector3d::UnitZ();
  // Heights above the eyelet centre: rod end U at a + rise, cord/rod junction, top.
  const double z_u = a + rise, z_cord = z_u + hs.rod_length, z_top = z_cord + hs.cord_length;

  double x_lo = L, x_hi = 0;
  for (const BoardHole& hole : c.holes)
    x_lo = std::min(x_lo, hole.x), x_hi = std::max(x_hi, hole.x);

  // Yarn end heights and the starting heights of the eyelets.
  std::vector<double> z_start(c.heddle_count());
  for (int k = 0; k < c.heddle_count(); ++k) {
    const HeddleAssignment& as = c.heddles[k];
    const double xk = c.holes[as.hole].x;
    z_start[k] = fabric_z(c, as.layer) + (letoff_z(c, as.layer) - fabric_z(c, as.layer)) * xk / L;
  }

  for (int k = 0; k < c.heddle_count(); ++k) {
    const BoardHole& hole = c.holes[c.heddles[k].hole];
    const std::string tag = "heddle " + std::to_string(c.heddle_number(k));
    const Vector3d C(hole.x, hole.y, z_start[k]);
    LayoutHeddle lh;
    lh.eyelet_start = C;
    lh.top_start = C + z_top * ez;
    lh.top_down = Vector3d(hole.x, hole.y, c.shed.eyelet_z_down + z_top);
    lh.lift = c.shed.opening;
    const double z_bottom_down = c.shed.eyelet_z_down - z_u - hs.rod_length;
    lh.spring_anchor = Vector3d(hole.x, hole.y, z_bottom_down - hs.spring_length);

    const Vector3d U = C + z_u * ez, D = C - z_u * ez;
    const Vector3d Sl = C - b * Vector3d::UnitY(), Sr = C + b * Vector3d::UnitY();
    lh.cord = add_beam(h, tag + " cord", PartKind::cord, k, -1, hs.cord,
                       straight(C + z_top * ez, C + z_cord * ez, hs.cord.elements), ex);
    lh.rod_up = add_beam(h, tag + " upper rod", PartKind::rod, k, -1, hs.rod,
                         straight(C + z_cord * ez, U, hs.rod.elements), ex);
    lh.struts[0] = add_beam(h, tag + " strut upper left", PartKind::strut, k, -1, hs.strut,
                            straight(U, Sl, hs.strut.elements), ex);
    lh.struts[1] = add_beam(h, tag + " strut upper right", PartKind::strut, k, -1, hs.strut,
                            straight(U, Sr, hs.strut.elements), ex);
    // Half rings of the centreline ellipse (y, z) = (b cos ψ, a sin ψ): upper ψ from π to 0 over the
    // crown, lower ψ from π to 2π under it; both run from the left side to the right side.
    auto half_ring = [&](double psi0, double psi1) {
      std::vector<Vector3d> p;
      const int n = 2 * hs.ring.elements;
      for (int j = 0; j <= n; ++j) {
        const double psi = psi0 + (psi1 - psi0) * j / n;
        p.push_back(C + Vector3d(0, b * std::cos(psi), a * std::sin(psi)));
      }
      return p;
    };
    lh.ring_up =
        add_beam(h, tag + " upper ring", PartKind::ring, k, -1, hs.ring, half_ring(std::numbers::pi, 0), ex);
    lh.ring_down = add_beam(h, tag + " lower ring", PartKind::ring, k, -1, hs.ring,
                            half_ring(std::numbers::pi, 2 * std::numbers::pi), ex);
    lh.struts[2] = add_beam(h, tag + " strut lower left", PartKind::strut, k, -1, hs.strut,
                            straight(D, Sl, hs.strut.elements), ex);
    lh.struts[3] = add_beam(h, tag + " strut lower right", PartKind::strut, k, -1, hs.strut,
                            straight(D, Sr, hs.strut.elements), ex);
    lh.rod_down = add_beam(h, tag + " lower rod", PartKind::rod, k, -1, hs.rod,
                           straight(D, D - hs.rod_length * ez, hs.rod.elements), ex);

    auto last = [&](int beam) { return static_cast<int>(h.beams[beam].points.size()) - 1; };
    auto tie = [&](int ba, int na, int bb, int nb) { h.junctions.push_back({ba, na, bb, nb}); };
    tie(lh.cord, last(lh.cord), lh.rod_up, 0);
    tie(lh.rod_up, last(lh.rod_up), lh.struts[0], 0);
    tie(lh.rod_up, last(lh.rod_up), lh.struts[1], 0);
    tie(lh.ring_up, 0, lh.struts[0], last(lh.struts[0]));
    tie(lh.ring_up, 0, lh.ring_down, 0);
    tie(lh.ring_up, 0, lh.struts[2], last(lh.struts[2]));
    tie(lh.ring_up, last(lh.ring_up), lh.struts[1], last(lh.struts[1]));
    tie(lh.ring_up, last(lh.ring_up), lh.ring_down, last(lh.ring_down));
    tie(lh.ring_up, last(lh.ring_up), lh.struts[3], last(lh.struts[3]));
    tie(lh.rod_down, 0, lh.struts[2], 0);
    tie(lh.rod_down, 0, lh.struts[3], 0);
    h.heddles.push_back(lh);
  }

  // A yarn whose hole line holds other heddles would start on their axes; it starts beside them
  // instead, on the side of its column (where it goes in the transition), still inside its own
  // eyelet: the imposed sides below then only fix the orientation, with no initial overlap.
  const double r_part = std::max({hs.rod.radius, hs.ring.radius, hs.strut.radius, hs.cord.radius});
  const double beside = 1.1 * (c.yarn.section.radius + r_part);
  std::vector<double> yarn_y(c.heddle_count());
  for (int k = 0; k < c.heddle_count(); ++k) {
    const BoardHole& hole = c.holes[c.heddles[k].hole];
    yarn_y[k] = hole.y;
    std::vector<int> line;  // the heddles on this hole line, k among them
    for (int j = 0; j < c.heddle_count(); ++j)
      if (std::abs(c.holes[c.heddles[j].hole].y - hole.y) < beside) line.push_back(j);
    if (line.size() < 2) continue;
    if (beside > b - hs.ring.radius - c.yarn.section.radius)
      throw InputError(
          c.file, 0, "heddle.eyelet_width",
          "yarn " + std::to_string(c.heddle_number(k)) +
              " shares its hole line with other heddles and cannot start beside them inside its eyelet: "
              "widen the eyelet or move the holes");
    const double toward = column_y(c, c.heddles[k].column) - hole.y;
    double side = toward >= 0 ? 1 : -1;
    if (c.line_sides != HarnessCase::LineSides::column) {
      // Two heddles on one hole line: one yarn starts on the column's side, the other on the far
      // side. Each yarn then passes the other heddle on the side the other yarn is not on, so the
      // two are not wound round each other. With both on the column's side, where both heddles
      // must pass the other's yarn at once (one going up, one down), yarn A lies on one side of
      // yarn B at A's heddle and on the other at B's, and their heights cannot swap in between
      // (docs/harness-model.md, fourteenth session).
      if (line.size() > 2)
        throw InputError(c.file, 0, "board.line_sides",
                         "sides other than \"column\" need at most two heddles per hole line; heddle " +
                             std::to_string(c.heddle_number(k)) + "'s has " + std::to_string(line.size()));
      const int other = line[0] == k ? line[1] : line[0];
      const bool front = hole.x < c.holes[c.heddles[other].hole].x;
      if (front != (c.line_sides == HarnessCase::LineSides::front_column)) side = -side;
    }
    yarn_y[k] = hole.y + side * beside;
  }

  // Yarns: straight through their eyelets in the starting configuration.
  const double near_margin = 2 * (b + c.yarn.section.radius) + 0.01;
  for (int k = 0; k < c.heddle_count(); ++k) {
    const HeddleAssignment& as = c.heddles[k];
    const BoardHole& hole = c.holes[as.hole];
    LayoutYarn ly;
    ly.heddle = k;
    ly.fabric_start = Vector3d(0, yarn_y[k], fabric_z(c, as.layer));
    ly.letoff_start = Vector3d(L, yarn_y[k], letoff_z(c, as.layer));
    ly.fabric_nominal = Vector3d(0, yarn_end_y(c, as.column, as.layer), fabric_z(c, as.layer));
    ly.letoff_nominal = Vector3d(L, yarn_end_y(c, as.column, as.layer), letoff_z(c, as.layer));
    // The fine zone: where the yarn bends over its eyelet's ring (2 (b + r) either side, five of
    // its bending lengths at interlock-28's), for every stretch of yarn that the eyelet holds during
    // the run. The fabric end is held, so the material in the eyelet is the one at the front span's
    // length from that end: from the straight starting yarn to an eyelet at height z it slides
    // along the yarn by |eyelet − fabric end| minus the starting distance, 10.6 mm at interlock-28's
    // top position (55.6 mm above the fabric, 143 mm from it) and 16 mm for an 80 mm lift at
    // 200 mm. With the zone fixed at ±4 (b + r) the ring then bent coarse elements: verify heddle at
    // H = 80 mm, L1 = 200 mm, L2 = 600 mm, T = 0.8 N was 4.9 % above T (sin α + sin γ)
    // (docs/verification.md). Along the straight starting yarn, a material point's x is its
    // distance from the fabric end times the cosine of the yarn's slope.
    const double reach = 2 * (b + c.yarn.section.radius);
    const double slope_cos = L / (ly.letoff_start - ly.fabric_start).norm();
    const double z_down = c.shed.eyelet_z_down, z_up = z_down + c.shed.opening;
    double own_lo = hole.x, own_hi = hole.x;
    for (const Vector3d& fabric : {ly.fabric_start, ly.fabric_nominal})
      for (const double z : {z_start[k], z_down, z_up, std::clamp(fabric.z(), z_down, z_up)}) {
        const double x_material = (Vector3d(hole.x, hole.y, z) - fabric).norm() * slope_cos;
        own_lo = std::min(own_lo, x_material), own_hi = std::max(own_hi, x_material);
      }
    ly.beam = add_beam(h, "yarn " + std::to_string(c.heddle_number(k)), PartKind::yarn, -1, k, c.yarn.section,
                       yarn_points(c.yarn, near_element_size(c), ly.fabric_start, ly.letoff_start,
                                   x_lo - near_margin, x_hi + near_margin, own_lo - reach, own_hi + reach),
                       ez);
    h.yarns.push_back(ly);
  }

  // Initial interpenetrations (seed §5.3.1): yarn j passing heddle k (k ≠ j) within reach of its
  // parts. Yarn j crosses the plane x = x_k at (y_j, z_j); the heddle's parts lie in that plane
  // within |y - y_k| <= b of its axis. If the crossing is inside the eyelet or its strut frame, the
  // yarn would start captured: the layout is rejected. Otherwise the yarn lies on the side it is on,
  // and where it is exactly on the heddle's axis, on the side of its column's y (where it will be
  // after the transition), which is what an analysis of the board gives.
  const double reach_y =
      b + c.yarn.section.radius + std::max({hs.rod.radius, hs.ring.radius, hs.strut.radius});
  for (int j = 0; j < c.heddle_count(); ++j) {
    const LayoutYarn& yj = h.yarns[j];
    for (int k = 0; k < c.heddle_count(); ++k) {
      if (k == j) continue;
      const LayoutHeddle& hk = h.heddles[k];
      const double xk = hk.eyelet_start.x();
      const Vector3d p = yj.fabric_start + (yj.letoff_start - yj.fabric_start) * (xk / L);
      const double dy = p.y() - hk.eyelet_start.y();
      if (std::abs(dy) > reach_y) continue;
      const double dz = p.z() - hk.eyelet_start.z();
      if (std::abs(dz) < z_u + reach_y - b)
        throw InputError(c.file, 0, "heddles",
                         "in the starting configuration yarn " + std::to_string(c.heddle_number(j)) +
                             " would pass through the eyelet of heddle " +
                             std::to_string(c.heddle_number(k)) + " (height difference " +
                             std::to_string(dz * 1e3) + " mm): separate their layers or board holes");
      double side = dy;
      if (std::abs(dy) < 1e-12) side = column_y(c, c.heddles[j].column) - hk.eyelet_start.y();
      if (std::abs(side) < 1e-12) side = 1;  // straight above or below: any side, +y by convention
      const Vector3d dir = Vector3d::UnitY() * (side > 0 ? 1 : -1);
      // Only the parts the yarn starts out on (within half a radius sum of touching: the rod or
      // cord it crosses, which it starts beside, see above).
      // The side is a direction, right for a straight vertical part; on the struts and rings, whose
      // normals turn, it would flip the contact of a yarn that reaches them later from outside
      // (measured on interlock-28's column 1: yarn 2 pushed into heddle 4's strut frame). A part
      // that starts clear of the yarn needs no side: its closest-point normal is right.
      for (int part : hk.beams())
        if (distance_to_polyline(h.beams[part].points, p) <
            1.5 * (c.yarn.section.radius + h.beams[part].spec.radius))
          h.sides.push_back({yj.beam, part, dir});
    }
  }
  h.size = L;
  return h;
}

}  // namespace heddle
