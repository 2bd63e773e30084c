// Contact element (full/contact/contact_element.hpp): residual and tangent against central
// differences in the regularized zone, the linear zone, stick and slip.

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "full/contact/contact_element.hpp"
#include "full/verify/contact_cases.hpp"
#include "tests/full/random_state.hpp"

using namespace heddle::full;

namespace {
// Two crossing 3-node elements: A along x at z = 0, B along y at z = h, radius R each.
ContactVector crossing_state(double h) {
  ContactVector q;
  for (int n = 0; n < 3; ++n) {
    q.segment<9>(9 * n) << -0.01 + 0.01 * n, 0, 0, 0, 1, 0, 0, 0, 1;
    q.segment<9>(27 + 9 * n) << 0, -0.01 + 0.01 * n, h, 0, 0, 1, -1, 0, 0;
  }
  return q;
}
}  // namespace

TEST_CASE("contact tangent matches central differences in every regime", "[full][contact_element][fd]") {
  const double R = 1e-3;
  const SurfaceParticle a{0, 0.1, {0, R}}, b{1, -0.05, {-R, 0}};
  const ContactMap map = contact_map({0, 1, 2}, a, {3, 4, 5}, b);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  struct Regime {
    const char* name;
    double overlap;  // initial penetration [m]
    double drag;     // tangential motion of B since the step start [m]
    double mu;
  };
  // g0 = 2e-6: quadratic zone below it, linear beyond; slip when k_t |u| > μ N.
  for (const Regime rg :
       {Regime{"regularized, frictionless", 1e-6, 0, 0}, Regime{"linear, frictionless", 8e-6, 0, 0},
        Regime{"linear, stick", 8e-6, 1e-8, 0.3}, Regime{"linear, slip", 8e-6, 5e-6, 0.3},
        Regime{"regularized, slip", 1.5e-6, 5e-6, 0.3}}) {
    const ContactLaws laws{1e5, 2e-6, rg.mu, 1e5};
    const ContactVector q_start = crossing_state(2 * R - rg.overlap);
    ContactVector q = q_start;
    for (int k = 0; k < 3; ++k)
      q[27 + 9 * k] += rg.drag, q[27 + 9 * k + 1] += 0.3 * rg.drag;
    q += heddle::test::random_vector<kContactDofs>(kContactDofs, 1e-8);
    const Eigen::Vector3d hist(2e-7, -1e-7, 0);
    ContactVector r;
    ContactMatrix K;
    const ContactResponse c = contact_residual_tangent(map, n, q, q_start, hist, laws, r, &K);
    INFO(rg.name << ": N = " << c.normal_force << " sliding " << c.sliding);
    REQUIRE(c.normal_force > 0);
    if (rg.mu > 0) CHECK(c.sliding == (rg.drag > 1e-7));
    ContactMatrix Kfd;
    const double h = 1e-10;
    for (int j = 0; j < kContactDofs; ++j) {
      ContactVector qp = q, qm = q, rp, rm;
      qp[j] += h, qm[j] -= h;
      contact_residual_tangent(map, n, qp, q_start, hist, laws, rp, nullptr);
      contact_residual_tangent(map, n, qm, q_start, hist, laws, rm, nullptr);
      Kfd.col(j) = (rp - rm) / (2 * h);
    }
    CHECK((K - Kfd).norm() <= 1e-5 * K.norm());
  }
}

TEST_CASE("crossed rods carry the load and saturate at mu N", "[full][contact][verify][crossing]") {
  const CrossingResult r = run_crossing({.load = 4.7, .friction = 0.23});
  REQUIRE(r.completed);
  CHECK(r.normal_force == Approx(4.7).epsilon(1e-3));
  CHECK(r.max_penetration <= r.allowed_penetration);
  const double muN = 0.23 * r.normal_at_end;
  CHECK(r.sliding_friction == Approx(muN).epsilon(0.01));
  for (double f : r.friction_history)
    CHECK(f <= muN * 1.01);
  CHECK(r.friction_history.front() < 0.9 * muN);  // sticking at the start of the drag
}

TEST_CASE("capstan: a yarn pulled over a cylinder slides at T_hold exp(mu theta)",
          "[full][contact][verify][capstan]") {
  // A short wrap keeps the test to seconds; docs/verification.md lists the full range.
  const CapstanResult r = run_capstan({.friction = 0.23, .wrap_deg = 70});
  REQUIRE(r.completed);
  CHECK(r.tension_ratio == Approx(r.reference).epsilon(0.02));
  // The finite yarn thickness: friction at the surface, tension on the axis.
  CHECK(r.tension_ratio == Approx(r.thick_rope_reference).epsilon(0.005));
  CHECK(r.max_penetration_ratio <= 0.05);
}

namespace {
// ξa, ξb at the closest pair of the two quadratic axes of q (Newton on the stationarity of |u|²/2),
// or only ξb when ξa is held (a wrap sample).
std::pair<double, double> closest_pair(const ContactVector& q, double xa, double xb, bool free_a) {
  auto axis = [&](int first, double xi, int derivative) {
    const double N[3][3] = {
        {0.5 * xi * (xi - 1), 1 - xi * xi, 0.5 * xi * (xi + 1)}, {xi - 0.5, -2 * xi, xi + 0.5}, {1, -2, 1}};
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      p += N[derivative][i] * q.segment<3>(9 * (first + i));
    return p;
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d u = axis(3, xb, 0) - axis(0, xa, 0);
    const Eigen::Vector3d ua = -axis(0, xa, 1), ub = axis(3, xb, 1);
    const Eigen::Vector3d uaa = -axis(0, xa, 2), ubb = axis(3, xb, 2);
    if (free_a) {
      Eigen::Matrix2d H;
      H << ua.dot(ua) + u.dot(uaa), ua.dot(ub), ua.dot(ub), ub.dot(ub) + u.dot(ubb);
      const Eigen::Vector2d g(u.dot(ua), u.dot(ub));
      const Eigen::Vector2d dx = H.inverse() * g;
      xa -= dx[0], xb -= dx[1];
    } else {
      xb -= u.dot(ub) / (ub.dot(ub) + u.dot(ubb));
    }
  }
  return {xa, xb};
}
}  // namespace

TEST_CASE("closest-point axis normal: tangent equals differences with the closest pair re-found",
          "[full][contact_element][fd]") {
  // A: a ring arc of radius 1.2 mm in the y-z plane, crown at the bottom; B: a yarn along x, bent a
  // little, lying in the crown (the eyelet of a heddle). Radii 0.25 mm and 0.5 mm.
  const double rho = 1.2e-3, Ra = 0.25e-3, Rb = 0.5e-3;
  ContactVector q = ContactVector::Zero();
  for (int i = 0; i < 3; ++i) {
    const double psi = -0.4 + 0.4 * i;  // angle from the bottom
    q.segment<3>(9 * i) << 0, rho * std::sin(psi), rho * (1 - std::cos(psi));
    q.segment<3>(27 + 9 * i) << -2e-3 + 2e-3 * i, 0.05e-3, rho - (Ra + Rb) + 2e-6 - (i == 1 ? 0.1e-3 : 0);
  }
  q.segment<3>(27 + 9) += Eigen::Vector3d(0, 0, 0.1e-3);  // undo the bend at the middle node
  q[27 + 2] -= 0.08e-3;                                   // and tilt the yarn instead
  for (bool crossing : {true, false}) {
    DYNAMIC_SECTION((crossing ? "crossing: both closest points follow" : "wrap sample: only B follows")) {
      const auto [xa, xb] = closest_pair(q, 0.05, 0.02, true);
      double last_gap = 0;
      auto residual = [&](const ContactVector& qq, ContactMatrix* K) {
        const auto [ya, yb] = closest_pair(qq, xa, xb, crossing);
        const ContactMap m =
            contact_map_axis({0, 1, 2}, {0, ya, {0, 0}}, {3, 4, 5}, {1, yb, {0, 0}}, Ra + Rb, crossing);
        ContactVector r;
        const ContactLaws laws{.penalty = 2e4, .regularization = 1e-6};
        last_gap =
            contact_residual_tangent(m, Eigen::Vector3d::UnitZ(), qq, qq, Eigen::Vector3d::Zero(), laws, r, K)
                .gap;
        return r;
      };
      auto gap_at = [&](const ContactVector& qq) {
        residual(qq, nullptr);
        return last_gap;
      };
      ContactMatrix K;
      const ContactVector r0 = residual(q, &K);
      REQUIRE(r0.norm() > 0);  // in contact
      ContactMatrix Kfd = ContactMatrix::Zero();
      for (int j = 0; j < kContactDofs; ++j) {
        if (j % 9 >= 3) continue;  // the normal part sees positions only
        ContactVector qp = q, qm = q;
        qp[j] += 1e-9, qm[j] -= 1e-9;
        Kfd.col(j) = (residual(qp, nullptr) - residual(qm, nullptr)) / 2e-9;
      }
      CHECK((K - Kfd).norm() <= 1e-5 * K.norm());
      // The check sees the rotation of the normal: the penalty term alone, k ∂g ∂gᵀ (deep in the
      // linear zone, f_N' = −k), is far from the tangent.
      ContactVector dg = ContactVector::Zero();
      for (int j = 0; j < kContactDofs; ++j) {
        if (j % 9 >= 3) continue;
        ContactVector qp = q, qm = q;
        qp[j] += 1e-9, qm[j] -= 1e-9;
        dg[j] = (gap_at(qp) - gap_at(qm)) / 2e-9;
      }
      const ContactMatrix K_penalty = 2e4 * dg * dg.transpose();
      CHECK((K - Kfd).norm() * 100 < (K - K_penalty).norm());
    }
  }
}

TEST_CASE("the secant slip tangent adds mu N / |u| along the slip direction only",
          "[full][contact_element][friction]") {
  const double R = 1e-3, mu = 0.3, s = 1e-6, drag = 5e-6;
  const SurfaceParticle a{0, 0.1, {0, R}}, b{1, -0.05, {-R, 0}};
  const ContactMap map = contact_map({0, 1, 2}, a, {3, 4, 5}, b);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const ContactVector q_start = crossing_state(2 * R - 8e-6);
  const Eigen::Vector3d hist(2e-7, -1e-7, 0);
  for (const double d : {drag, 1e-8}) {  // slip, then stick
    // B translated rigidly: its particle moves by the same vector, so the trial slip is exactly
    // u = hist + (d, 0.3 d, 0).
    ContactVector q = q_start;
    for (int k = 0; k < 3; ++k)
      q[27 + 9 * k] += d, q[27 + 9 * k + 1] += 0.3 * d;
    const Eigen::Vector3d u = hist + Eigen::Vector3d(d, 0.3 * d, 0);
    ContactVector r0, r1;
    ContactMatrix K0, K1;
    const ContactResponse c =
        contact_residual_tangent(map, n, q, q_start, hist, {1e5, 2e-6, mu, 0, s, false}, r0, &K0);
    contact_residual_tangent(map, n, q, q_start, hist, {1e5, 2e-6, mu, 0, s, true}, r1, &K1);
    INFO("drag " << d << ", |u| = " << u.norm() << ", sliding " << c.sliding);
    REQUIRE(c.sliding == (u.norm() > s));
    CHECK((r1 - r0).norm() == 0.0);  // the residual is the law's, whatever the tangent
    // Quadratic forms of the difference for a rigid motion of B along the slip direction t and
    // across it (in the tangent plane): μ N / |u| and 0 in slip, 0 and 0 in stick.
    const Eigen::Vector3d t = u.normalized(), across = n.cross(t);
    auto form = [&](const Eigen::Vector3d& dir) {
      ContactVector dq = ContactVector::Zero();
      for (int k = 0; k < 3; ++k)
        dq.segment<3>(27 + 9 * k) = dir;
      return dq.dot((K1 - K0) * dq);
    };
    const double expected = c.sliding ? mu * c.normal_force / u.norm() : 0.0;
    CHECK(form(t) == Approx(expected).margin(1e-9 * mu * c.normal_force / s));
    CHECK(form(across) == Approx(0).margin(1e-9 * mu * c.normal_force / s));
  }
}
