// Contact detection (full/contact/contact_detection.hpp, contact_term.hpp): a yarn lying along a
// curved ring, and the imposed side of an initial interpenetration.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "full/contact/contact_detection.hpp"
#include "full/contact/contact_term.hpp"

using namespace heddle::full;

namespace {
// Two straight steel rods of radius R, A from a0 to a1 and B from b0 to b1, 4 elements each.
BeamModel two_rods(double R, const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                   const Eigen::Vector3d& b1, const Eigen::Vector3d& b_director = Eigen::Vector3d::UnitZ()) {
  BeamModel model;
  const int p = model.add_property("rod", SectionMoments::circle(R), {.young = 200e9, .poisson = 0.3});
  model.add_straight_beam("A", a0, a1, {0, 0, 1}, 4, p);
  model.add_straight_beam("B", b0, b1, b_director, 4, p);
  return model;
}

// The one contact of `model` with the side "B above A" imposed, and the z of its normal from A to B.
std::pair<ContactState, double> only_contact_side_up(const BeamModel& model,
                                                     const DetectionSettings& detection = {}) {
  ContactTerm contact(model, {.detection = detection});
  contact.impose_side(0, 1, {0, 0, 1});
  contact.regenerate(model.reference());
  const auto states = contact.states(model.reference());
  REQUIRE(states.size() == 1);
  const ContactState& c = states.front();
  return {c, (c.beam_a == 0 ? 1 : -1) * c.normal.z()};
}
}  // namespace

TEST_CASE("a yarn lying along a curved ring gets contact points all along the arc",
          "[full][contact_detection]") {
  // Ring: an arc of radius 5 mm (wire radius 0.2 mm) over 120°; yarn: the concentric arc at the
  // touching radius minus an overlap of 10 µm, radius 0.3 mm. Every point must sit on the arc with a
  // radial normal and the same gap, -overlap.
  const double rho = 5e-3, a = 0.2e-3, b = 0.3e-3, overlap = 1e-5, span = 2 * std::numbers::pi / 3;
  BeamModel model;
  const int wire = model.add_property("ring", SectionMoments::circle(a), {.young = 200e9, .poisson = 0.3});
  const int tow = model.add_property("yarn", SectionMoments::circle(b), {.young = 10e9, .poisson = 0.3});
  auto arc = [&](double radius, int n) {
    std::vector<Eigen::Vector3d> p;
    for (int k = 0; k <= 2 * n; ++k) {
      const double t = span * k / (2 * n);
      p.emplace_back(radius * std::cos(t), radius * std::sin(t), 0);
    }
    return p;
  };
  const auto ring = arc(rho, 12), yarn = arc(rho + a + b - overlap, 12);
  model.add_beam_through("ring", ring, std::vector<Eigen::Vector3d>(ring.size(), Eigen::Vector3d::UnitZ()),
                         wire);
  model.add_beam_through("yarn", yarn, std::vector<Eigen::Vector3d>(yarn.size(), Eigen::Vector3d::UnitZ()),
                         tow);
  ContactTerm contact(model, {.detection = {}});
  contact.regenerate(model.reference());
  const auto states = contact.states(model.reference());
  const double arc_length = span * rho;
  CHECK(states.size() >= static_cast<std::size_t>(arc_length / (0.5 * a)) / 2);  // spread, not one point
  double first = 1e9, last = -1e9;
  for (const ContactState& c : states) {
    const Eigen::Vector3d radial = Eigen::Vector3d(c.point.x(), c.point.y(), 0).normalized();
    CHECK(std::abs(std::abs(c.normal.dot(radial)) - 1) < 1e-3);
    // The quadratic interpolation of a 10° element of the arc is exact to ~1e-6 of the radius.
    CHECK(c.gap == Approx(-overlap).margin(2e-7));
    const double angle = std::atan2(c.point.y(), c.point.x());
    first = std::min(first, angle), last = std::max(last, angle);
  }
  CHECK(last - first > 0.9 * span);
}

TEST_CASE("a yarn threaded through a ring is pushed back in when it has crossed the wire",
          "[full][contact_detection]") {
  // Upper half of an eyelet ring: a semicircle of radius 3 mm in the y-z plane (wire radius
  // 0.25 mm), centre at the origin midway between its end nodes. A yarn (radius 0.5 mm) along x at
  // height z crosses it at its crown. Inside (z = 3 − 0.75 + 0.01 mm) the normal from the yarn to
  // the ring is +z with a gap of −10 μm, enclosed or not. Outside (z = 3.2 mm, the yarn's axis
  // 0.2 mm past the wire's) detection alone pushes the yarn out (normal −z, gap 0.2 − 0.75 mm);
  // enclosed, the normal is flipped to +z, outward from the centre, and the gap is −(0.2 + 0.75) mm.
  const double rho = 3e-3, a = 0.25e-3, b = 0.5e-3;
  for (const bool outside : {false, true})
    for (const bool enclosed : {false, true}) {
      const double z = outside ? rho + 0.2e-3 : rho - (a + b) + 1e-5;
      BeamModel model;
      const int wire =
          model.add_property("ring", SectionMoments::circle(a), {.young = 200e9, .poisson = 0.3});
      const int tow = model.add_property("yarn", SectionMoments::circle(b), {.young = 10e9, .poisson = 0.3});
      std::vector<Eigen::Vector3d> ring;
      for (int k = 0; k <= 14; ++k) {
        const double t = std::numbers::pi * k / 14;
        ring.emplace_back(0, rho * std::cos(t), rho * std::sin(t));
      }
      const Beam r = model.add_beam_through(
          "ring", ring, std::vector<Eigen::Vector3d>(ring.size(), Eigen::Vector3d::UnitX()), wire);
      model.add_straight_beam("yarn", {-0.01, 0, z}, {0.01, 0, z}, {0, 0, 1}, 20, tow);
      DetectionSettings detection;
      if (enclosed)
        detection.enclosures.push_back({.inner_beam = 1,
                                        .loop_beams = {0},
                                        .centre_node_a = r.nodes.front(),
                                        .centre_node_b = r.nodes.back()});
      const auto found = detect_contacts(model, model.reference(), detection, {});
      INFO("outside " << outside << ", enclosed " << enclosed);
      REQUIRE(found.size() == 1);
      const DetectedContact& d = found.front();
      const double nz = (d.beam_a == 1 ? 1 : -1) * d.normal.z();  // from the yarn to the ring
      ContactTerm contact(model, {.detection = detection});
      contact.regenerate(model.reference());
      const auto states = contact.states(model.reference());
      REQUIRE(states.size() == 1);
      if (!outside) {
        CHECK(nz == Approx(1).margin(1e-9));
        CHECK_FALSE(d.flipped);
        CHECK(states.front().gap == Approx(-1e-5).margin(1e-8));
      } else if (!enclosed) {
        CHECK(nz == Approx(-1).margin(1e-9));
        CHECK_FALSE(d.flipped);
        CHECK(states.front().gap == Approx(0.2e-3 - (a + b)).margin(1e-8));
      } else {
        CHECK(nz == Approx(1).margin(1e-9));
        CHECK(d.flipped);
        CHECK(states.front().gap == Approx(-(0.2e-3 + a + b)).margin(1e-8));
      }
    }
}

TEST_CASE("an imposed side orients the normal of an interpenetrating pair", "[full][contact_detection]") {
  // Rod B crosses rod A with its axis 0.3 R below A's axis: detection alone would push B down; the
  // imposed side (B above A, +z) flips the normal so that B is repelled upwards, a deep penetration.
  const double R = 1e-3;
  const BeamModel model = two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, {0, -0.02, -0.3 * R}, {0, 0.02, -0.3 * R});
  for (bool imposed : {false, true}) {
    ContactTerm contact(model, {.detection = {}});
    if (imposed) contact.impose_side(0, 1, {0, 0, 1});
    contact.regenerate(model.reference());
    const auto states = contact.states(model.reference());
    REQUIRE(states.size() == 1);
    const ContactState& c = states.front();
    // The normal from A to B, whichever beam was sampled.
    const double nz = (c.beam_a == 0 ? 1 : -1) * c.normal.z();
    INFO("imposed " << imposed);
    if (imposed) {
      CHECK(nz == Approx(1).margin(1e-9));
      CHECK(c.gap == Approx(-2.3 * R).margin(1e-9));  // B must travel 2.3 R up to clear A
    } else {
      CHECK(nz == Approx(-1).margin(1e-9));
      CHECK(c.gap == Approx(-1.7 * R).margin(1e-9));  // pushed down: 1.7 R to clear
    }
  }
}

TEST_CASE("contact limits how far two touching parts move relative to each other in one correction",
          "[full][contact_detection]") {
  // Rod B rests on rod A (crossing at right angles, axes 2R apart). A correction that carries both
  // together is accepted whole; one that drives B 4R into A is cut to the smaller radius R of
  // relative motion; one that moves B along A's axis by 4R is cut the same way (the particles slide).
  const double R = 1e-3;
  // (Landing on the surface, tested below, is off here: these two rods just touch, so B's point is
  // open and the landing cut would be the smaller one.)
  const BeamModel model = two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, {0, -0.02, 2 * R}, {0, 0.02, 2 * R});
  ContactTerm contact(model, {.land_on_contact = false, .detection = {}});
  contact.regenerate(model.reference());
  REQUIRE(contact.element_count() == 1);
  const Eigen::VectorXd& X = model.reference();
  auto move = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(X.size());
    for (int beam = 0; beam < 2; ++beam)
      for (int n : model.beams()[beam].nodes)
        dx.segment<3>(9 * n) = beam == 0 ? a : b;
    return dx;
  };
  CHECK(contact.step_limit(X, move({0, 0, 5 * R}, {0, 0, 5 * R})) == Approx(1));
  CHECK(contact.step_limit(X, move({0, 0, 0}, {0, 0, 0.5 * R})) == Approx(1));
  CHECK(contact.step_limit(X, move({0, 0, 0}, {0, 0, -4 * R})) == Approx(0.25));
  CHECK(contact.step_limit(X, move({4 * R, 0, 0}, {0, 0, 0})) == Approx(0.25));
}

TEST_CASE("a correction that drives an open contact through the surface is cut to land on it",
          "[full][contact_detection]") {
  // Rod B crosses rod A 0.5 R above touching: open, so the tangent has no contact stiffness for it.
  // Driven 4 R down, the relative-motion cap alone allows R (α = 1/4) and would leave B 0.5 R deep,
  // far beyond the allowed penetration p = 0.05 R. Landing cuts it to end at −p:
  // α = (0.5 R + p) / 4 R. An opening move, a slide along A, and a move of a contact already
  // carrying force are not cut by it.
  const double R = 1e-3, p = 0.05 * R;
  auto rods = [&](double gap) {
    return two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, {0, -0.02, 2 * R + gap}, {0, 0.02, 2 * R + gap});
  };
  auto move_b = [](const BeamModel& model, const Eigen::Vector3d& b) {
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(model.reference().size());
    for (int n : model.beams()[1].nodes)
      dx.segment<3>(9 * n) = b;
    return dx;
  };
  const ContactSettings landing{.penetration_fraction = 0.05, .land_on_contact = true, .detection = {}};
  {
    const BeamModel model = rods(0.5 * R);
    ContactTerm contact(model, landing);
    contact.regenerate(model.reference());
    REQUIRE(contact.element_count() == 1);
    const Eigen::VectorXd& X = model.reference();
    CHECK(contact.step_limit(X, move_b(model, {0, 0, -4 * R})) == Approx((0.5 * R + p) / (4 * R)));
    CHECK(contact.step_limit(X, move_b(model, {0, 0, 0.4 * R})) == Approx(1));
    CHECK(contact.step_limit(X, move_b(model, {0.5 * R, 0, 0})) == Approx(1));
    // Where the landing point is within reach, nothing is cut: 0.5 R down ends 0 deep.
    CHECK(contact.step_limit(X, move_b(model, {0, 0, -0.5 * R})) == Approx(1));
  }
  {
    const BeamModel model = rods(-0.5 * p);  // pressed in: the point carries force and stiffness
    ContactTerm contact(model, landing);
    contact.regenerate(model.reference());
    REQUIRE(contact.element_count() == 1);
    CHECK(contact.step_limit(model.reference(), move_b(model, {0, 0, -0.5 * R})) == Approx(1));
  }
}

TEST_CASE("no side is imposed on a contact at a beam's end, where the normal turns round the end",
          "[full][contact_detection]") {
  // Rod B crosses just past the end of rod A and below it: the closest point on A is A's end, and
  // the normal from it points down to B. An imposed side "B above A" flips the normal of a point
  // along A (B then has to travel up through A), but not of the end point: there a yarn sliding off
  // a rod's end onto what continues it goes round the end without passing through anything.
  const double R = 1e-3;
  for (double x_cross : {0.5 * R, -0.01}) {
    const BeamModel model =
        two_rods(R, {-0.02, 0, 0}, {0, 0, 0}, {x_cross, -0.02, -2 * R}, {x_cross, 0.02, -2 * R});
    const auto [c, nz] = only_contact_side_up(model);
    INFO("B crosses at x = " << x_cross);
    if (x_cross > 0) {  // past A's end: the distance from the end, along the normal found
      CHECK(nz < 0);
      CHECK(c.gap == Approx((std::sqrt(0.25 + 4) - 2) * R).margin(1e-9));
    } else {  // along A: flipped onto the imposed side, B 2R below A's axis must travel 4R up
      CHECK(nz == Approx(1).margin(1e-9));
      CHECK(c.gap == Approx(-4 * R).margin(1e-9));
    }
  }
}

TEST_CASE("a side flips only a normal that is clearly against it, not one across it",
          "[full][contact_detection]") {
  // Rod B, tilted 5.7° out of the y-z plane's vertical, passes rod A at 2.5 R along the common
  // perpendicular m = (0, 1, −0.1)/|·|: nearly across the imposed side "B above A" (+z), with a
  // small component against it. That says nothing about which side B is on; flipped, the open
  // pair (gap 0.5 R) would become a penetration of 4.5 R. A normal more than 120° from the side is
  // still flipped (the test above).
  const double R = 1e-3;
  const Eigen::Vector3d t = Eigen::Vector3d(0, 0.1, 1).normalized();
  const Eigen::Vector3d m = Eigen::Vector3d::UnitX().cross(t).normalized() * -1;  // (0, 1, −0.1)/|·|
  const Eigen::Vector3d c = 2.5 * R * m;
  const BeamModel model =
      two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, c - 0.02 * t, c + 0.02 * t, Eigen::Vector3d::UnitX());
  ContactTerm contact(model, {.detection = {}});
  contact.impose_side(0, 1, {0, 0, 1});
  contact.regenerate(model.reference());
  const auto states = contact.states(model.reference());
  REQUIRE(states.size() == 1);
  const ContactState& s = states.front();
  const Eigen::Vector3d n = (s.beam_a == 0 ? 1.0 : -1.0) * s.normal;  // from A to B
  CHECK(n.dot(m) == Approx(1).margin(1e-9));
  CHECK(s.gap == Approx(0.5 * R).margin(1e-9));
}

TEST_CASE("penalty adaptation aims at half the allowed penetration, its growth capped per solve",
          "[full][contact_term]") {
  // Rods A (along x) and B (along y, 1.8 R below): penetration p = 0.2 R against the allowed
  // 0.05 R. With g0 = 0.25 · 0.05 R the force at the default k is k (p − g0/2); the penalty that
  // gives that force at half the allowed penetration is k (p − g0/2) / (0.025 R − g0/2), 10.33 k.
  const double R = 1e-3;
  const BeamModel model = two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, {0, -0.02, -1.8 * R}, {0, 0.02, -1.8 * R});
  const double k0 = 1e-3 * 200e9 * R, g0 = 0.25 * 0.05 * R;
  const double target = k0 * (0.2 * R - 0.5 * g0) / (0.025 * R - 0.5 * g0);
  for (double cap : {100.0, 2.0}) {
    ContactTerm contact(model, {.max_penalty_growth = cap, .detection = {}});
    contact.newton_begin(model.reference());
    contact.newton_iteration(model.reference());
    INFO("cap " << cap);
    CHECK(contact.penalty(0, 1) == Approx(std::min(target, cap * k0)).epsilon(1e-9));
  }
  CHECK_THROWS_WITH(ContactTerm(model, {.max_penalty_growth = 0.5, .detection = {}}),
                    Catch::Contains("max_penalty_growth"));
}

TEST_CASE("penalties adapted at convergence only, raised and lowered by at most the growth cap",
          "[full][contact_term]") {
  // The crossing of the test above (penetration p = 0.2 R, allowed 0.05 R, g0 = 0.25 · 0.05 R),
  // with PenaltyAdaptation::at_convergence and a growth cap of 2. A regeneration leaves the penalty alone. At
  // each converged step (commit_step) the force k (p − g0/2) asks for 10.33 k at half the allowed
  // penetration, so the penalty doubles. Then B is moved down to p = 0.005 R, under a quarter of the
  // allowed penetration, where the force k p² / (2 g0) asks for 0.053 k: each commit halves the
  // penalty, down to k0 and no lower.
  const double R = 1e-3;
  const BeamModel model = two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, {0, -0.02, -1.8 * R}, {0, 0.02, -1.8 * R});
  const double k0 = 1e-3 * 200e9 * R;
  ContactTerm contact(
      model,
      {.penalty_adaptation = PenaltyAdaptation::at_convergence, .max_penalty_growth = 2, .detection = {}});
  Eigen::VectorXd x = model.reference();
  contact.newton_begin(x);
  contact.newton_iteration(x);
  contact.newton_iteration(x);
  CHECK(contact.penalty(0, 1) == Approx(k0).epsilon(1e-12));
  double expected = k0;
  for (int commit = 0; commit < 4; ++commit) {
    contact.commit_step(x);
    expected *= 2;
    contact.newton_begin(x);
    contact.newton_iteration(x);
    CHECK(contact.penalty(0, 1) == Approx(expected).epsilon(1e-12));
  }
  for (const int node : model.beams()[1].nodes)
    x[BeamModel::dof(node, 2)] -= 0.195 * R;
  for (int commit = 0; commit < 5; ++commit) {
    contact.newton_begin(x);
    contact.newton_iteration(x);
    contact.commit_step(x);
    expected = std::max(k0, 0.5 * expected);
    CHECK(contact.penalty(0, 1) == Approx(expected).epsilon(1e-12));
  }
  CHECK(expected == k0);
}

TEST_CASE("at a beam end joined to another beam the side is kept", "[full][contact_detection]") {
  // The crossing of the test above, past A's end, with A's end declared joined (a heddle's rod
  // whose end goes on into its struts): nothing can go round that end, so the imposed side "B
  // above A" flips the normal there as it does along A.
  const double R = 1e-3;
  const BeamModel model =
      two_rods(R, {-0.02, 0, 0}, {0, 0, 0}, {0.5 * R, -0.02, -2 * R}, {0.5 * R, 0.02, -2 * R});
  for (const bool joined : {false, true}) {
    DetectionSettings detection;
    if (joined) detection.joined_ends = {{0, 1}};
    const double nz = only_contact_side_up(model, detection).second;
    INFO("A's end joined: " << joined);
    if (joined)
      CHECK(nz > 0.9);
    else
      CHECK(nz < 0);
  }
}

TEST_CASE("a yarn crossing a long rod element between two samples is one point at the closest pair",
          "[full][contact_detection]") {
  // A heddle rod (radius 0.25 mm, 10 mm between nodes, so its samples are 2.5 mm apart) and a yarn
  // (radius 0.5 mm, 0.25 mm between nodes) crossing it at right angles, their axes 0.7 mm apart: a
  // penetration of 0.05 mm wherever along the rod the yarn crosses. The rod's zone is much longer
  // than the yarn's, so the rod is sampled, and the crossing falls between two of its samples.
  // Taken for a wrap from the samples' distances, the contact was lost (docs/harness-model.md,
  // eighth session): it must be one point, with the gap and place of the two straight axes.
  const double Ra = 0.25e-3, Rb = 0.5e-3, d = 0.7e-3;
  for (double z : {0.0, 0.4e-3, 0.9e-3, 1.25e-3, 1.7e-3, 2.2e-3, 2.5e-3}) {
    BeamModel model;
    const int wire = model.add_property("rod", SectionMoments::circle(Ra), {.young = 200e9, .poisson = 0.3});
    const int tow = model.add_property("yarn", SectionMoments::circle(Rb), {.young = 10e9, .poisson = 0.3});
    model.add_straight_beam("rod", {0, 0, -0.06}, {0, 0, 0.06}, {1, 0, 0}, 6, wire);
    model.add_straight_beam("yarn", {-0.02, d, z}, {0.02, d, z}, {0, 0, 1}, 80, tow);
    ContactTerm contact(model, {.detection = {}});
    contact.regenerate(model.reference());
    std::vector<ContactState> touching;
    for (const ContactState& c : contact.states(model.reference()))
      if (c.gap < 0) touching.push_back(c);
    INFO("the yarn crosses at z = " << z);
    REQUIRE(touching.size() == 1);
    CHECK(touching[0].gap == Approx(d - Ra - Rb).margin(1e-10));
    CHECK(touching[0].point.z() == Approx(z).margin(1e-10));
    CHECK(std::abs(touching[0].normal.y()) == Approx(1).margin(1e-9));
  }
}

TEST_CASE("a shallow crossing's point is the exact closest pair, wherever the samples are",
          "[full][contact_detection]") {
  // Rod B crosses rod A at 35° in a plane 1.9 R above it; its closest point to A's axis is at
  // x = x0 on A. Alternating projection from the nearest sample converges at the rate cos² 35° =
  // 0.67 per sweep, and left the point micrometres off, depending on the sample it started from;
  // the point must be where the two straight axes are closest.
  const double R = 1e-3, phi = 35 * std::numbers::pi / 180;
  const Eigen::Vector3d t(std::cos(phi), std::sin(phi), 0);
  for (double x0 : {0.0, 0.3e-3, 0.55e-3, 0.8e-3, 1.1e-3}) {
    const Eigen::Vector3d c(x0, 0, 1.9 * R);
    const BeamModel model = two_rods(R, {-0.02, 0, 0}, {0.02, 0, 0}, c - 0.02 * t, c + 0.02 * t);
    ContactTerm contact(model, {.detection = {}});
    contact.regenerate(model.reference());
    const auto states = contact.states(model.reference());
    INFO("B's closest point over x0 = " << x0);
    REQUIRE(states.size() == 1);
    CHECK(states[0].gap == Approx(-0.1 * R).margin(1e-12));
    CHECK(states[0].point.x() == Approx(x0).margin(1e-12));
    CHECK(states[0].point.y() == Approx(0).margin(1e-12));
  }
}

TEST_CASE("a yarn bent round a wire at a node has a point on each element astride the corner",
          "[full][contact_detection]") {
  // The yarn (radius 0.5 mm) is two straight legs in the x-z plane meeting at a node at the origin,
  // each bent down by θ = 6° from the x axis; the wire (radius 0.25 mm, along y) lies inside the
  // bend, its axis at (x_w, -d). Each leg's closest point to the wire's axis is the foot of the
  // perpendicular, inside the leg, at distance d_k = |(x_w, -d) · n_k| with n_k the leg's normal:
  // two minima astride the node. One point at the nearer jumped to the other as the wire moved,
  // and Newton cycled between the two sets (docs/harness-model.md, tenth session). Both must be
  // points, one each side of the node, each at its leg's closed-form gap and along its common
  // perpendicular. Both ways round:
  // the yarn sampled (wire elements as long as the yarn's), and the wire sampled (10 mm elements).
  const double Ry = 0.5e-3, Rw = 0.25e-3, theta = 6 * std::numbers::pi / 180, d = 0.73e-3;
  const double h = 0.25e-3;  // yarn node interval along x
  for (const double wire_node_interval : {0.4e-3, 10e-3})
    for (const double x_w : {0.0, 0.02e-3, -0.03e-3}) {
      BeamModel model;
      const int wire =
          model.add_property("wire", SectionMoments::circle(Rw), {.young = 200e9, .poisson = 0.3});
      const int tow = model.add_property("yarn", SectionMoments::circle(Ry), {.young = 10e9, .poisson = 0.3});
      std::vector<Eigen::Vector3d> points, hints;
      for (int k = -16; k <= 16; ++k) {
        points.emplace_back(k * h * std::cos(theta), 0, -std::abs(k) * h * std::sin(theta));
        hints.emplace_back(0, 1, 0);
      }
      model.add_beam_through("yarn", points, hints, tow);
      const double half = 6 * wire_node_interval;
      model.add_straight_beam("wire", {x_w, -half, -d}, {x_w, half, -d}, {1, 0, 0}, 6, wire);
      ContactTerm contact(model, {.detection = {}});
      contact.regenerate(model.reference());
      std::vector<ContactState> touching;
      for (const ContactState& c : contact.states(model.reference()))
        if (c.gap < 0) touching.push_back(c);
      INFO("wire node interval " << wire_node_interval << ", wire at x = " << x_w);
      REQUIRE(touching.size() == 2);
      std::sort(touching.begin(), touching.end(),
                [](const ContactState& p, const ContactState& q) { return p.point.x() < q.point.x(); });
      for (int k = 0; k < 2; ++k) {
        // Leg k: direction t = (±cos θ, 0, -sin θ) from the origin; the foot of the wire's axis point
        // c = (x_w, 0, -d) on it is at s = c · t, the distance |c - s t|.
        const double sign = k == 0 ? -1 : 1;
        const Eigen::Vector3d t(sign * std::cos(theta), 0, -std::sin(theta)), c(x_w, 0, -d);
        const double s = c.dot(t);
        REQUIRE(s > 0);  // inside the leg: a minimum of its own
        const Eigen::Vector3d foot = s * t;
        CHECK(touching[k].gap == Approx((c - foot).norm() - Ry - Rw).margin(1e-10));
        // Its normal is along the common perpendicular, foot to wire axis (A to B, either way).
        CHECK(std::abs(touching[k].normal.dot((c - foot).normalized())) == Approx(1).margin(1e-12));
        // On the leg's side of the corner.
        CHECK(sign * touching[k].point.x() > 0);
      }
    }
}
