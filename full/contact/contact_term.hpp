#pragma once
/// \file contact_term.hpp
/// Frictional contact between the beams of a model, as a solver Term.
///
/// At the Newton iterations of a solve the contact elements are regenerated from the current configuration
/// (contact_detection.hpp), their elastic-slip history is transferred from the nearest element of the
/// last converged step, and the penalty of each beam pair is raised when the pair's largest
/// penetration exceeds `penetration_fraction` of the smaller radius (or, with
/// PenaltyAdaptation::at_convergence, raised or lowered only when a step converges). The history is
/// committed when a load step converges.
///
/// Example:
///   ContactTerm contact(model, {.friction = 0.1});
///   contact.impose_side(yarn, heddle_rod, {0, 1, 0});   // the rod lies on +y of the yarn
///   problem.add_term(contact);

#include <Eigen/Core>
#include <map>
#include <optional>
#include <vector>

#include "full/contact/contact_detection.hpp"
#include "full/model/beam_model.hpp"
#include "full/solver/term.hpp"

namespace heddle::full {

enum class PenaltyAdaptation { at_every_regeneration, at_convergence };

struct ContactSettings {
  double friction = 0;                 ///< Coulomb coefficient μ
  double penetration_fraction = 0.05;  ///< largest penetration / smaller radius of the pair
  /// A Newton correction that would take an open point deeper than the allowed penetration is cut
  /// to land it there (ContactTerm::step_limit).
  bool land_on_contact = true;
  double regularization_fraction = 0.25;   ///< g0 / allowed penetration
  double tangential_stiffness_factor = 1;  ///< k_t / k (when slip_length_fraction is 0)
  /// Stick zone of friction as a fraction of the pair's smaller radius (0: k_t from the factor above).
  double slip_length_fraction = 0;
  /// Newton's tangent in slip: the law's own (zero stiffness along the slip direction) up to this
  /// iteration of a solve, then with the secant μ N / |u| there as well (-1: never). A point that
  /// Newton moves from slip one way to slip the other way, past a stick zone the true state lies in,
  /// sees no friction stiffness on either side, and a soft part (a heddle swinging along the warp,
  /// about 10 N/m) is thrown back and forth across it: a 2-cycle (measured on interlock-28's
  /// column 1). With the secant each iterate lands at the force balance of the secant spring, which
  /// shrinks |u| towards the stick zone: the fixed-point (Kačanov) iteration of a monotone law,
  /// linear where Newton is quadratic, hence only once a solve has failed to converge quickly.
  /// The residual is the same either way.
  int secant_slip_after = -1;
  /// The count of secant_slip_after starts again when the set is renewed at a converged iterate
  /// (refresh_at_convergence): the renewed set is a new problem, begun close to its solution, where
  /// Newton with the law's own tangent converges quadratically and the secant crawls (interlock-28,
  /// column 1, pick 2, step 97: 125 iterations and a cut-back with the count kept, 23 without).
  bool secant_restarts_at_refresh = false;
  double initial_penalty = 0;  ///< k before adaptation [N/m]; 0: 1e-3 E_min R_min
  /// Elements are regenerated at a Newton iteration only while the last correction moved some node
  /// by more than this fraction of the smallest radius (and always at the first iteration of a solve):
  /// then Newton converges quadratically on a settled set; the gaps are stale by O(δ²/R) only.
  double settle_fraction = 1e-2;
  /// At most this many regenerations per Newton solve (0: no limit); then the set is kept, and Newton
  /// converges on it instead of cycling between two sets that each call for the other. The next
  /// step starts from a fresh set.
  int max_regenerations = 0;
  /// When penalties adapt: at every regeneration, or only when a step converges (commit_step),
  /// from the equilibrium it converged to with its own contact set, and then lowered too, towards
  /// the initial one, where the pair's deepest point has less than a quarter of the allowed
  /// penetration. A regeneration's penetrations include points that the converged set did not
  /// have (a closest point that moved on to another element): answered by a higher penalty at
  /// every solve start, one pair of interlock-28's column 4 had its penalty doubled 14 times, to
  /// 2e7 N/m against 5e3 to 3e5 N/m for the others, and Newton then bounced that contact open and
  /// shut with 300 N residuals (docs/harness-model.md, eleventh session).
  PenaltyAdaptation penalty_adaptation = PenaltyAdaptation::at_every_regeneration;
  /// At most this factor of penalty growth per adaptation: a pair found deep at a solve's start
  /// would otherwise have its force multiplied at once (measured: 13 times, 290 N of residual).
  double max_penalty_growth = 100;
  DetectionSettings detection;
  /// Keep the broad phase's candidate pairs between regenerations (CandidateList, with the search
  /// margin as its skin, or the smallest radius when the margin is 0): the same contacts, and the
  /// segment tree searched only when some node has moved farther than the skin since its last search.
  bool keep_candidates = true;
};

/// One contact element's state, for output and checks.
struct ContactState {
  int beam_a = 0, beam_b = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();           ///< midpoint of the two particles [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         ///< from A to B
  double gap = 0;                                            ///< [m]
  double normal_force = 0;                                   ///< [N], on B along +n
  Eigen::Vector3d friction_force = Eigen::Vector3d::Zero();  ///< on B [N]
  bool sliding = false;
};

/// What a contact term carries from one converged step to the next (everything else is rebuilt at
/// each Newton solve): the penalties, the elastic slip of every sticking or sliding point, and the
/// remembered sides. Exposed for checkpoints; a restored term continues exactly as the original.
struct ContactMemory {
  using PairKey = std::pair<int, int>;
  struct History {
    double parameter = 0;  // on beam A, in node units
    double spacing = 0;
    Eigen::Vector3d elastic_slip = Eigen::Vector3d::Zero();
  };
  struct SeenSide {
    double p_lo = 0, p_hi = 0;  // parameters on the lower- and higher-numbered beam (node units)
    Eigen::Vector3d normal;     // from the lower-numbered beam to the other
  };
  std::map<PairKey, double> penalties;                  // per beam pair (a, b) as detected
  std::map<PairKey, std::vector<History>> history;      // elastic slip at the last converged step
  std::map<PairKey, std::vector<SeenSide>> sides_seen;  // normals at the last converged step
  bool imposed_sides_cleared = false;
};

class ContactTerm final : public Term {
 public:
  ContactTerm(const BeamModel& model, ContactSettings settings);

  /// Beam b lies on the `direction` side of beam a: a contact normal from a to b pointing against it
  /// is flipped (starting configurations with an initial interpenetration, seed §5.3.1).
  void impose_side(int beam_a, int beam_b, const Eigen::Vector3d& direction);
  void clear_imposed_sides() { sides_.clear(), committed_.imposed_sides_cleared = true; }
  /// Friction's secant in slip from this Newton iteration on, and at most this many regenerations
  /// per solve (ContactSettings::secant_slip_after, max_regenerations).
  void set_strategy(int secant_slip_after, int max_regenerations) {
    settings_.secant_slip_after = secant_slip_after, settings_.max_regenerations = max_regenerations;
  }
  /// The state at the last converged step, and its restoration (checkpoint and resume).
  const ContactMemory& memory() const { return committed_; }
  void restore(const ContactMemory& m);

  void declare_coupling(CouplingGraph& graph) const override;
  void assemble(const Eigen::VectorXd& x, double load_factor, Eigen::VectorXd& r,
                TangentScatter* K) const override;
  bool symmetric() const override { return settings_.friction == 0; }
  std::uint64_t coupling_revision() const override { return revision_; }
  void newton_begin(const Eigen::VectorXd& x) override;
  void newton_iteration(const Eigen::VectorXd& x) override;
  void newton_correction(const Eigen::VectorXd& x, const Eigen::VectorXd& dx, double step) override;
  void commit_step(const Eigen::VectorXd& x) override;
  /// Regenerates the elements at a converged x if some node moved more than settle_fraction of the
  /// smallest radius since they were made (the set was kept, max_regenerations), so that a step is
  /// accepted only as an equilibrium with the contacts its configuration has.
  bool refresh_at_convergence(const Eigen::VectorXd& x) override;
  /// No element's two particles move relative to each other by more than the pair's smaller radius.
  double step_limit(const Eigen::VectorXd& x, const Eigen::VectorXd& dx) const override;

  /// Regenerates the contact elements at x (also done at every Newton iteration).
  void regenerate(const Eigen::VectorXd& x);
  /// The state of every current contact element at x.
  std::vector<ContactState> states(const Eigen::VectorXd& x) const;
  std::size_t element_count() const { return elements_.size(); }
  /// Wall time spent regenerating elements (detection, history transfer, penalty adaptation) [s].
  double regeneration_seconds() const { return regeneration_seconds_; }
  /// The penalty of the beam pair (a, b) [N/m].
  double penalty(int beam_a, int beam_b) const;
  /// The allowed penetration of the pair [m].
  double allowed_penetration(int beam_a, int beam_b) const;

 private:
  struct Element {
    DetectedContact where;
    ContactMap map;
    Eigen::Vector3d history_slip = Eigen::Vector3d::Zero();
  };
  using PairKey = ContactMemory::PairKey;
  using History = ContactMemory::History;
  using SeenSide = ContactMemory::SeenSide;

  ContactLaws laws(const Element& e) const;
  ContactResponse evaluate(const Element& e, const Eigen::VectorXd& x, ContactVector* r,
                           ContactMatrix* K) const;
  double min_radius(int a, int b) const;
  /// Raises (and with `lower`, lowers) each beam pair's penalty from its elements' penetrations at x.
  void adapt_penalties(const Eigen::VectorXd& x, bool lower);

  const BeamModel& model_;
  ContactSettings settings_;
  ImposedSides sides_;
  std::vector<Element> elements_;
  std::optional<CandidateList> candidates_;  // ContactSettings::keep_candidates
  std::map<PairKey, double> penalties_;      // of the current solve, per beam pair (a, b) as detected
  ContactMemory committed_;                  // at the last converged step
  Eigen::VectorXd x_start_;
  Eigen::VectorXd x_regenerated_;  // where the elements were last made
  std::uint64_t revision_ = 0;
  double default_penalty_ = 0;
  double smallest_radius_ = 0;
  double regeneration_seconds_ = 0;
  int regenerations_ = 0;       // in the current Newton solve
  int iterations_ = 0;          // of the current solve (or since its last refresh) so far (secant_slip_after)
  double last_correction_ = 0;  // largest node displacement of the last Newton correction [m]
};

}  // namespace heddle::full
