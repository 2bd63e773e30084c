#include "full/contact/contact_term.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "full/contact/normal_law.hpp"
#include "src/core/stopwatch.hpp"

namespace heddle::full {

ContactTerm::ContactTerm(const BeamModel& model, ContactSettings settings)
    : model_(model), settings_(settings) {
  if (settings_.friction < 0) throw std::invalid_argument("ContactSettings: friction must be >= 0");
  if (!(settings_.max_penalty_growth >= 1))
    throw std::invalid_argument("ContactSettings: max_penalty_growth must be >= 1");
  if (!(settings_.penetration_fraction > 0))
    throw std::invalid_argument("ContactSettings: penetration_fraction must be > 0");
  if (!(settings_.regularization_fraction > 0) || settings_.regularization_fraction > 1)
    throw std::invalid_argument("ContactSettings: regularization_fraction must be in (0, 1]");
  double E = std::numeric_limits<double>::infinity(), R = E;
  for (const BeamProperty& p : model.properties()) {
    E = std::min(E, p.material.young);
    R = std::min(R, p.section.outer_radius());
  }
  default_penalty_ = settings_.initial_penalty > 0 ? settings_.initial_penalty : 1e-3 * E * R;
  smallest_radius_ = R;
  if (settings_.keep_candidates)
    candidates_.emplace(settings_.detection.margin > 0 ? settings_.detection.margin : R);
}

void ContactTerm::impose_side(int beam_a, int beam_b, const Eigen::Vector3d& direction) {
  if (beam_a == beam_b) throw std::invalid_argument("impose_side: needs two different beams");
  const Eigen::Vector3d d = direction.normalized();
  if (beam_a < beam_b)
    sides_[{beam_a, beam_b}] = d;
  else
    sides_[{beam_b, beam_a}] = -d;
}

double ContactTerm::min_radius(int a, int b) const {
  return std::min(model_.properties()[model_.beams()[a].property].section.outer_radius(),
                  model_.properties()[model_.beams()[b].property].section.outer_radius());
}

double ContactTerm::allowed_penetration(int a, int b) const {
  return settings_.penetration_fraction * min_radius(a, b);
}

double ContactTerm::penalty(int a, int b) const {
  const auto it = penalties_.find(std::minmax(a, b));
  return it == penalties_.end() ? default_penalty_ : it->second;
}

ContactLaws ContactTerm::laws(const Element& e) const {
  const double k = penalty(e.where.beam_a, e.where.beam_b);
  return {k,
          settings_.regularization_fraction * allowed_penetration(e.where.beam_a, e.where.beam_b),
          settings_.friction,
          settings_.tangential_stiffness_factor * k,
          settings_.slip_length_fraction * min_radius(e.where.beam_a, e.where.beam_b),
          settings_.secant_slip_after >= 0 && iterations_ > settings_.secant_slip_after};
}

ContactResponse ContactTerm::evaluate(const Element& e, const Eigen::VectorXd& x, ContactVector* r,
                                      ContactMatrix* K) const {
  ContactVector q, q0, rr;
  for (int n = 0; n < kContactNodes; ++n) {
    q.segment<9>(9 * n) = x.segment<9>(9 * e.map.nodes[n]);
    q0.segment<9>(9 * n) = (x_start_.size() == x.size() ? x_start_ : x).segment<9>(9 * e.map.nodes[n]);
  }
  const ContactResponse out =
      contact_residual_tangent(e.map, e.where.normal, q, q0, e.history_slip, laws(e), rr, K);
  if (r) *r = rr;
  return out;
}

void ContactTerm::restore(const ContactMemory& m) {
  committed_ = m;
  penalties_ = m.penalties;
  if (m.imposed_sides_cleared) sides_.clear();
}

void ContactTerm::newton_begin(const Eigen::VectorXd& x) {
  x_start_ = x;
  penalties_ = committed_.penalties;  // a failed attempt must not leave its penalties behind
  last_correction_ = std::numeric_limits<double>::infinity();
  regenerations_ = 0;
  iterations_ = 0;
}

void ContactTerm::newton_iteration(const Eigen::VectorXd& x) {
  ++iterations_;
  if (last_correction_ > settings_.settle_fraction * smallest_radius_ &&
      (settings_.max_regenerations <= 0 || regenerations_ < settings_.max_regenerations)) {
    regenerate(x);
    ++regenerations_;
  }
}

void ContactTerm::newton_correction(const Eigen::VectorXd&, const Eigen::VectorXd& dx, double step) {
  double largest = 0;
  for (Eigen::Index i = 0; i < dx.size(); i += 9)
    largest = std::max(largest, dx.segment<3>(i).norm());
  last_correction_ = std::abs(step) * largest;
}

void ContactTerm::regenerate(const Eigen::VectorXd& x) {
  const auto t0 = SteadyClock::now();
  std::vector<Element> fresh;
  DetectionSettings detection = settings_.detection;
  detection.side_of = [this](int a, int b, double pa, double pb) -> Eigen::Vector3d {
    const bool ordered = a < b;
    const auto it = committed_.sides_seen.find(ordered ? PairKey{a, b} : PairKey{b, a});
    if (it == committed_.sides_seen.end()) return Eigen::Vector3d::Zero();
    const double p_lo = ordered ? pa : pb, p_hi = ordered ? pb : pa;
    // The nearest remembered point within one node interval on both beams (sorted by p_lo).
    const std::vector<SeenSide>& seen = it->second;
    const auto first = std::lower_bound(seen.begin(), seen.end(), p_lo - 1,
                                        [](const SeenSide& s, double p) { return s.p_lo < p; });
    const SeenSide* best = nullptr;
    double best_d = 1;
    for (auto s = first; s != seen.end() && s->p_lo <= p_lo + 1; ++s) {
      const double d = std::max(std::abs(s->p_lo - p_lo), std::abs(s->p_hi - p_hi));
      if (d <= best_d) best_d = d, best = &*s;
    }
    if (!best) return Eigen::Vector3d::Zero();
    return ordered ? best->normal : Eigen::Vector3d(-best->normal);
  };
  for (const DetectedContact& d :
       detect_contacts(model_, x, detection, sides_, candidates_ ? &*candidates_ : nullptr)) {
    const double radius_sum = model_.properties()[model_.beams()[d.beam_a].property].section.outer_radius() +
                              model_.properties()[model_.beams()[d.beam_b].property].section.outer_radius();
    Element e{d, contact_map_axis(element_nodes(model_, d.a.element), d.a, element_nodes(model_, d.b.element),
                                  d.b, radius_sum, d.crossing, d.flipped)};
    // Past an element end into the neighbour's span by half an element, where there is a neighbour;
    // a crossing's point stops at a node it shares with another point (the neighbour's own).
    auto reach = [this](int element, int stop, double& lo, double& hi) {
      const Beam& beam = model_.beams()[model_.elements()[element].beam];
      lo = (stop & kStopBelow) || beam.elements.front() == element ? -1.0 : -1.5;
      hi = (stop & kStopAbove) || beam.elements.back() == element ? 1.0 : 1.5;
    };
    reach(d.a.element, d.stop_a, e.map.xi_min_a, e.map.xi_max_a);
    reach(d.b.element, d.stop_b, e.map.xi_min_b, e.map.xi_max_b);
    // Elastic slip from the nearest element of the last converged step on the same beam pair,
    // turned into the new tangent plane with its length kept.
    if (auto it = committed_.history.find({d.beam_a, d.beam_b});
        it != committed_.history.end() && settings_.friction > 0) {
      const History* best = nullptr;
      for (const History& h : it->second)
        if (std::abs(h.parameter - d.parameter_a) <= 0.75 * std::max(h.spacing, d.spacing) &&
            (!best || std::abs(h.parameter - d.parameter_a) < std::abs(best->parameter - d.parameter_a)))
          best = &h;
      if (best) {
        const Eigen::Vector3d t = best->elastic_slip - best->elastic_slip.dot(d.normal) * d.normal;
        if (t.norm() > 0) e.history_slip = t * (best->elastic_slip.norm() / t.norm());
      }
    }
    fresh.push_back(std::move(e));
  }
  elements_ = std::move(fresh);
  x_regenerated_ = x;

  if (settings_.penalty_adaptation == PenaltyAdaptation::at_every_regeneration) adapt_penalties(x, false);

  std::uint64_t h = 1469598103934665603ull;
  for (const Element& e : elements_)
    for (int n : e.map.nodes)
      h = (h ^ static_cast<std::uint64_t>(n)) * 1099511628211ull;
  revision_ = h;
  regeneration_seconds_ += seconds_since(t0);
}

void ContactTerm::adapt_penalties(const Eigen::VectorXd& x, bool lower) {
  // Per beam pair: raise the penalty where the largest penetration exceeds the allowed one, aiming
  // at half of it (the force at equilibrium is set by the loads, not by k); with `lower`, lower it
  // the same way where the largest penetration is under a quarter of the allowed one, not below
  // the initial penalty. Each change is at most max_penalty_growth.
  std::map<PairKey, std::pair<double, double>> worst;  // pair -> (penetration, force)
  for (const Element& e : elements_) {
    const ContactResponse c = evaluate(e, x, nullptr, nullptr);
    // A point pushed back from the wrong side, or deeper than the smaller radius, is an iterate in
    // transit (a part that moved through another), not a penetration the penalty should answer.
    if (e.where.flipped || -c.gap > min_radius(e.where.beam_a, e.where.beam_b)) continue;
    auto& w = worst[std::minmax(e.where.beam_a, e.where.beam_b)];
    if (-c.gap > w.first) w = {-c.gap, c.normal_force};
  }
  for (const auto& [key, w] : worst) {
    const double allowed = allowed_penetration(key.first, key.second);
    if (!(w.second > 0)) continue;
    const double g0 = settings_.regularization_fraction * allowed;
    const double target = penalty_for_penetration(w.second, 0.5 * allowed, g0);
    double& k = penalties_.try_emplace(key, default_penalty_).first->second;
    if (w.first > allowed)
      k = std::max(k, std::min(settings_.max_penalty_growth * k, target));
    else if (lower && w.first < 0.25 * allowed && k > default_penalty_)
      k = std::max({default_penalty_, k / settings_.max_penalty_growth, target});
  }
}

double ContactTerm::step_limit(const Eigen::VectorXd& x, const Eigen::VectorXd& dx) const {
  double alpha = 1;
  ContactVector dq;
  for (const Element& e : elements_) {
    for (int n = 0; n < kContactNodes; ++n)
      dq.segment<9>(9 * n) = dx.segment<9>(9 * e.map.nodes[n]);
    const Eigen::Vector3d relative = e.map.relative_position(dq);
    const double allowed = min_radius(e.where.beam_a, e.where.beam_b), moved = relative.norm();
    if (moved > allowed) alpha = std::min(alpha, allowed / moved);
    if (!settings_.land_on_contact) continue;
    // An open point (no force, so no stiffness in the tangent) that the correction would drive
    // deeper than the allowed penetration stops there: the next iterate has it active, with its
    // stiffness, instead of bouncing off a penetration of up to a radius (docs/theory.md §6).
    const double closing = -e.where.normal.dot(relative);
    if (closing <= 0) continue;
    const double g = evaluate(e, x, nullptr, nullptr).gap;
    const double land = -allowed_penetration(e.where.beam_a, e.where.beam_b);
    if (g >= 0 && g - closing < land) alpha = std::min(alpha, (g - land) / closing);
  }
  return alpha;
}

bool ContactTerm::refresh_at_convergence(const Eigen::VectorXd& x) {
  if (x_regenerated_.size() != x.size()) return false;
  double moved = 0;
  for (Eigen::Index i = 0; i < x.size(); i += 9)
    moved = std::max(moved, (x.segment<3>(i) - x_regenerated_.segment<3>(i)).norm());
  if (moved <= settings_.settle_fraction * smallest_radius_) return false;
  regenerate(x);
  ++regenerations_;
  if (settings_.secant_restarts_at_refresh) iterations_ = 0;
  return true;
}

void ContactTerm::declare_coupling(CouplingGraph& graph) const {
  for (const Element& e : elements_)
    graph.add_clique(e.map.nodes);
}

void ContactTerm::assemble(const Eigen::VectorXd& x, double, Eigen::VectorXd& r, TangentScatter* K) const {
  ContactVector re;
  ContactMatrix Ke;
  for (const Element& e : elements_) {
    const ContactResponse c = evaluate(e, x, &re, K ? &Ke : nullptr);
    if (c.normal_force <= 0) continue;
    for (int n = 0; n < kContactNodes; ++n)
      r.segment<9>(9 * e.map.nodes[n]) += re.segment<9>(9 * n);
    if (K) K->add(e.map.nodes, Ke);
  }
}

void ContactTerm::commit_step(const Eigen::VectorXd& x) {
  if (settings_.penalty_adaptation == PenaltyAdaptation::at_convergence) adapt_penalties(x, true);
  committed_.penalties = penalties_;
  committed_.history.clear();
  // The side of every contact point closer than the smallest radius, by its material place on the
  // two beams: the next step's points near it keep it, so that a part moving farther than its
  // thickness in one Newton correction is pushed back, not through (tunnelling).
  committed_.sides_seen.clear();
  for (const Element& e : elements_) {
    const ContactResponse c = evaluate(e, x, nullptr, nullptr);
    if (settings_.friction > 0 && c.normal_force > 0)
      committed_.history[{e.where.beam_a, e.where.beam_b}].push_back(
          {e.where.parameter_a, e.where.spacing, c.elastic_slip});
    if (c.gap > smallest_radius_) continue;
    const bool ordered = e.where.beam_a < e.where.beam_b;
    const PairKey key =
        ordered ? PairKey{e.where.beam_a, e.where.beam_b} : PairKey{e.where.beam_b, e.where.beam_a};
    committed_.sides_seen[key].push_back({ordered ? e.where.parameter_a : e.where.parameter_b,
                                          ordered ? e.where.parameter_b : e.where.parameter_a,
                                          ordered ? e.where.normal : Eigen::Vector3d(-e.where.normal)});
  }
  for (auto& [key, seen] : committed_.sides_seen)
    std::sort(seen.begin(), seen.end(), [](const SeenSide& u, const SeenSide& v) { return u.p_lo < v.p_lo; });
}

std::vector<ContactState> ContactTerm::states(const Eigen::VectorXd& x) const {
  std::vector<ContactState> out;
  for (const Element& e : elements_) {
    ContactVector q;
    for (int n = 0; n < kContactNodes; ++n)
      q.segment<9>(9 * n) = x.segment<9>(9 * e.map.nodes[n]);
    const ContactResponse c = evaluate(e, x, nullptr, nullptr);
    // Midpoint of the particles: x_A = x_B − (x_B − x_A); x_B from B's weights alone.
    Eigen::Vector3d xb = Eigen::Vector3d::Zero();
    for (int n = 3; n < kContactNodes; ++n)
      for (int k = 0; k < 3; ++k)
        xb += e.map.weight(n, k) * q.segment<3>(9 * n + 3 * k);
    const Eigen::Vector3d xa = xb - e.map.relative_position(q);
    out.push_back({e.where.beam_a, e.where.beam_b, 0.5 * (xa + xb), e.where.normal, c.gap, c.normal_force,
                   -c.friction_force, c.sliding});
  }
  return out;
}

}  // namespace heddle::full
