#pragma once
/// \file contact_detection.hpp
/// From a configuration to contact elements: segments -> broad phase -> proximity zones -> points ->
/// surface particles, normals and gaps (seed §2.2, docs/theory.md §6).
///
/// 1. Every node-to-node piece of every beam axis is an AxisSegment; a bounding-volume tree gives the
///    candidate pairs on different beams (broad_phase.hpp), O(n log n).
/// 2. A proximity zone is a connected run of candidate pairs of one beam pair (indices within 1 on
///    both beams): a pair of intervals on the two axes.
/// 3. The zone's sampled beam S is the one whose interval is more than twice the other's, else the one
///    with the finer sample grid there (fixed to the material); it is sampled at a fraction of the
///    smaller radius (at most 4 samples per node interval); each sample is projected on the other
///    axis O. Samples within R_S + R_O + margin are kept, and a sample nearer than both its
///    neighbours also within that plus half a sample interval (so that a crossing between two
///    samples is seen).
/// 4. Each run of kept samples has its closest pair of axis points (Newton on the squared distance
///    from its nearest sample). It is a crossing when the tangents cross at more than 30° and the
///    distance along S rises by more than R_min within 1.25 times the half-length of two crossing
///    cylinders, 1.25 √(2 d R_min + R_min²)/sin φ, on both sides. A crossing is one point there,
///    and where an axis has a corner at a node (a yarn bent round a wire) so that the neighbouring
///    element has a minimum of its own inside it, a point there too; neither of the two then runs
///    past the node they share (DetectedContact::stop_a). Otherwise (a yarn along a ring, over a
///    cylinder) every kept sample is a point, each strict local minimum of the
///    sampled distance replaced by the closest pair near it.
/// 5. At each point the normal n points from A's axis point to B's (A = S); if they nearly coincide,
///    the common perpendicular of the tangents; a side imposed for the beam pair flips n onto that
///    side (starting configurations, seed §5.3.1), and so does a remembered one; neither applies
///    within half a node interval of a beam's free end, where n turns round the end as the other
///    beam goes past (a joined end, DetectionSettings::joined_ends, keeps its sides). A beam threaded
///    through a loop (DetectionSettings::enclosures) has its side from the loop's centre, before
///    any imposed or remembered one. The particles are the
///    section boundary points facing each other along n.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "full/contact/broad_phase.hpp"
#include "full/contact/contact_element.hpp"
#include "full/model/beam_model.hpp"

namespace heddle::full {

/// A beam threaded through a closed loop (a warp yarn through its heddle's eyelet): the loop's parts
/// lie outward of the inner beam, seen from the loop's centre (the midpoint of two of its nodes), so
/// a normal from the inner beam to a loop part (or back) that points against the outward direction
/// there is flipped as an imposed side is. It is always in force: a real eyelet is closed, and a
/// yarn that Newton moves across its wire must be pushed back in, not let out (docs/harness-model.md,
/// eleventh session).
struct Enclosure {
  int inner_beam = 0;
  std::vector<int> loop_beams;
  int centre_node_a = 0, centre_node_b = 0;
};

struct DetectionSettings {
  double margin = 0;              ///< search distance beyond the two radii [m]; 0: the smallest radius
  double spacing_fraction = 0.5;  ///< point spacing along a zone / the smaller radius
  BeamPairFilter skip;            ///< beam pairs never in contact (parts joined by a junction)
  /// Remembered sides: for a point at parameters (pa on beam a, pb on beam b, node units), the
  /// direction in which b lay from a at the last converged step, or zero when unknown. A normal
  /// pointing against it is flipped (a part moved through another within one correction).
  std::function<Eigen::Vector3d(int beam_a, int beam_b, double pa, double pb)> side_of;
  /// Beam ends joined to other beams (beam, 0 for its first node, 1 for its last): the end zone of
  /// step 5 is only at free ends. At a joined end the structure goes on (a heddle's rod into its
  /// struts), so a point cannot go round it, and a side there is what keeps a yarn out of the frame.
  std::set<std::pair<int, int>> joined_ends;
  /// Enclosed beams; their sides come before imposed and remembered ones.
  std::vector<Enclosure> enclosures;
};

/// Imposed sides: for the beam pair (a, b) with a < b, the direction along which b lies from a.
using ImposedSides = std::map<std::pair<int, int>, Eigen::Vector3d>;

/// DetectedContact::stop_a, stop_b: a point must not run past ξ = 1 (kStopAbove), ξ = −1 (kStopBelow).
inline constexpr int kStopAbove = 1, kStopBelow = 2;

/// A contact point found by detection, before laws and history.
struct DetectedContact {
  int beam_a = 0, beam_b = 0;  ///< A is the sampled beam of the zone
  SurfaceParticle a, b;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, from A to B
  double parameter_a = 0;  ///< position along A in node-index units (for history transfer)
  double parameter_b = 0;  ///< position along B, same units
  double spacing = 0;      ///< sample spacing there, same units
  bool crossing = false;   ///< a crossing's closest pair (both points follow), else a wrap's sample
  bool flipped = false;    ///< n points against B − A's axes: B has passed through A (imposed side)
  /// A crossing's point astride a node from another (a corner): the ends of its element of A past
  /// which it must not run (kStopAbove: ξ = 1, kStopBelow: ξ = −1; 0: free).
  int stop_a = 0;
  int stop_b = 0;  ///< the same on B
};

/// `candidates`, when given, keeps the broad phase's pairs between calls (CandidateList; the same
/// contacts as without it, for one model and settings).
std::vector<DetectedContact> detect_contacts(const BeamModel& model, const Eigen::VectorXd& x,
                                             const DetectionSettings& settings, const ImposedSides& sides,
                                             CandidateList* candidates = nullptr);

/// The 3 node indices of element e.
inline std::array<int, 3> element_nodes(const BeamModel& model, int e) {
  return model.elements()[e].nodes;
}

}  // namespace heddle::full
