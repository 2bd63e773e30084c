#pragma once
/// \file harness_layout.hpp
/// The geometry of a harness in its starting configuration (seed §5.3.1), built from a case: every
/// beam as node points, the junctions that tie the parts of a heddle, the supports, and the sides of
/// initial interpenetrations. Pure geometry; full/harness turns it into a finite element model.
///
/// Starting configuration: heddle k hangs straight down from its board hole (x_k, y_k), its eyelet
/// centre at the height where yarn k crosses x_k; yarn k is straight from (0, y_k, z_fabric) to
/// (L, y_k, z_letoff), through the centre of its eyelet. The transition then moves the yarn ends to
/// their column's y and the heddle tops to the down position (all eyelet centres at
/// shed.eyelet_z_down, seed §5.1). docs/harness-model.md draws the heddle.
///
/// Example:
///   HarnessLayout h = build_layout(read_case("cases/single-heddle/case.toml"));
///   Eigen::Vector3d top = h.heddles[0].top_start;

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "src/harness/harness_case.hpp"

namespace heddle {

enum class PartKind { cord, rod, strut, ring, yarn };
const char* to_string(PartKind k);

/// One beam: 2 n + 1 node points (n 3-node elements) and a director hint per point.
struct LayoutBeam {
  std::string name;
  PartKind kind = PartKind::yarn;
  int heddle = -1;  ///< owning heddle (0-based), -1 for a yarn
  int yarn = -1;    ///< yarn index (0-based), -1 for a heddle part
  PartSpec spec;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> d1_hints;
};

/// A rigid junction: node `node_b` of beam `beam_b` follows node `node_a` of beam `beam_a` in
/// position and in the orientation of its section (indices into the beams' points).
struct LayoutJunction {
  int beam_a = 0, node_a = 0;
  int beam_b = 0, node_b = 0;
};

struct LayoutHeddle {
  int cord = 0, rod_up = 0, rod_down = 0, ring_up = 0, ring_down = 0;
  std::array<int, 4> struts{};    ///< upper left, upper right, lower left, lower right
  Eigen::Vector3d top_start;      ///< top node in the starting configuration [m]
  Eigen::Vector3d top_down;       ///< top node in the down position [m]
  Eigen::Vector3d eyelet_start;   ///< eyelet centre in the starting configuration [m]
  Eigen::Vector3d spring_anchor;  ///< the spring pulls the bottom towards this fixed point
  double lift = 0;                ///< up minus down top height [m]
  std::vector<int> beams() const;
};

struct LayoutYarn {
  int beam = 0;
  int heddle = 0;                  ///< the heddle it passes through
  Eigen::Vector3d fabric_start;    ///< fabric end, starting configuration [m]
  Eigen::Vector3d fabric_nominal;  ///< fabric end, nominal (after the transition) [m]
  Eigen::Vector3d letoff_start;    ///< let-off end, starting configuration [m]
  Eigen::Vector3d letoff_nominal;  ///< let-off end, nominal: only y and z are held there [m]
};

/// A yarn that starts out through another heddle's part: the contact normal is set to this side.
struct LayoutSide {
  int yarn_beam = 0, part_beam = 0;
  Eigen::Vector3d direction;  ///< from the part to the yarn
};

struct HarnessLayout {
  std::vector<LayoutBeam> beams;
  std::vector<LayoutJunction> junctions;
  std::vector<LayoutHeddle> heddles;
  std::vector<LayoutYarn> yarns;  ///< yarn i goes through heddle i
  std::vector<LayoutSide> sides;
  double size = 0;  ///< a length scale of the model [m]
};

/// Throws InputError (naming the case file and the heddles) when the starting configuration cannot
/// be built: a yarn that would start inside another heddle's eyelet or strut frame, a heddle whose
/// eyelet would hang below its yarn's reach.
HarnessLayout build_layout(const HarnessCase& c);

/// The yarn's element length at its own eyelet: element_size_near, or when that is 0 a seventh of the
/// smaller of the bending length √(EI_eff / T) and the yarn-to-ring axis distance.
double near_element_size(const HarnessCase& c);

/// z of the fabric end (x = 0) and of the let-off end (x = L) of a yarn of `layer`.
double fabric_z(const HarnessCase& c, int layer);
double letoff_z(const HarnessCase& c, int layer);
/// y of warp `column` (its layer 0's yarn ends).
double column_y(const HarnessCase& c, int column);
/// y of the ends of the yarn of `column` and `layer`: the column's y shifted by `layer_pitch_y` per
/// layer, so that with a shift the column's yarns do not lie in one vertical plane.
double yarn_end_y(const HarnessCase& c, int column, int layer);

/// The warp columns the case's heddles carry, ascending.
std::vector<int> warp_columns(const HarnessCase& c);
/// The case cut down to the heddles of warp `column` (in their order) and their yarns: the same
/// board (all holes, so the yarns are meshed as in the whole case), the card's columns of those
/// heddles, and heddle_numbers keeping the whole case's numbers. `heddles` (if not null) receives
/// their indices in c.
HarnessCase column_case(const HarnessCase& c, int column, std::vector<int>* heddles = nullptr);
/// The same for the heddles of several warp columns (`heddle simulate --columns`), in the case's
/// order of heddles.
HarnessCase columns_case(const HarnessCase& c, const std::vector<int>& columns,
                         std::vector<int>* heddles = nullptr);

}  // namespace heddle
