#pragma once
/// \file harness_case.hpp
/// Everything a harness simulation needs, as read from a case file (case_reader.hpp, TOML; every
/// field and unit in docs/case-format.md). SI units throughout: metres, newtons, pascals.
///
/// Axes (seed §4): x along the warp (fabric end at x = 0, let-off end at x = yarn length), y along
/// the weft, z vertical (up).
///
/// Example:
///   HarnessCase c = read_case("cases/single-heddle/case.toml");
///   int n = c.heddle_count();

#include <string>
#include <vector>

namespace heddle {

/// A homogeneous isotropic material of a beam part, with separate effective bending and torsion
/// factors for tows and cords (EI_eff = bending_factor E I, GJ_eff = torsion_factor G J).
struct PartMaterial {
  double young = 0;           ///< E [Pa]
  double poisson = 0.3;       ///< ν [-]
  double bending_factor = 1;  ///< EI_eff / (E I) [-]
  double torsion_factor = 1;  ///< GJ_eff / (G J) [-]
};

/// A beam part: circular section of `radius` and its material.
struct PartSpec {
  double radius = 0;  ///< [m]
  PartMaterial material;
  int elements = 1;  ///< 3-node elements along the part
};

/// The heddle of seed §3, Fig. 3, from top to bottom: upper cord, upper rod, eyelet (two
/// half-elliptical rings, upper and lower, joined at their sides; four struts from the rod ends to
/// the sides), lower rod. The bottom is pulled down by the spring return force.
struct HeddleSpec {
  PartSpec cord;             ///< from the top (lift prescribed) to the upper rod
  PartSpec rod;              ///< upper and lower rods (the same section)
  PartSpec ring;             ///< each half ring
  PartSpec strut;            ///< each of the four struts
  double cord_length = 0;    ///< [m]
  double rod_length = 0;     ///< each rod [m]
  double eyelet_height = 0;  ///< axis of the rings' centreline ellipse along z, 2a [m]
  double eyelet_width = 0;   ///< axis of the rings' centreline ellipse along y, 2b [m]
  double strut_rise = 0;     ///< from the ring crown to the rod end, h [m]
  double spring_force = 0;   ///< spring return force at the bottom [N]
  double spring_length = 0;  ///< bottom to spring anchor (below it) [m]; lateral stiffness F/ℓ
};

struct YarnSpec {
  PartSpec section;               ///< radius, material and factors of the tow
  double tension = 0;             ///< warp tension at the let-off end [N]
  double length = 0;              ///< fabric end to let-off end [m]
  double column_pitch = 0;        ///< y spacing of warp columns at both ends [m]
  double layer_pitch_fabric = 0;  ///< z spacing of layers at the fabric end [m]
  double layer_pitch_letoff = 0;  ///< z spacing of layers at the let-off end [m]
  double layer_pitch_y = 0;       ///< y shift from one layer to the next at both ends [m]
  double letoff_drop = 0;         ///< z of the let-off end of layer 0 minus that of its fabric end [m]
  double element_size_near = 0;   ///< element length within the heddle zone [m]
  double element_size_far = 0;    ///< element length far from it [m]
};

/// One hole of the harness board: where a heddle's top is, in x and y.
struct BoardHole {
  double x = 0, y = 0;  ///< [m]
};

/// Which yarn each heddle carries: warp column and layer (0 = top layer).
struct HeddleAssignment {
  int column = 0;
  int layer = 0;
  int hole = 0;  ///< index into HarnessCase::holes
};

struct ShedSpec {
  double eyelet_z_down = 0;            ///< z of the eyelet centres in the down position [m]
  double opening = 0;                  ///< lift of a heddle from down to up [m]
  int transition_steps = 10;           ///< steps from the starting to the initial configuration
  int steps_per_shed = 100;            ///< steps per loom-card row
  double friction = 0;                 ///< Coulomb coefficient between all parts [-]
  double penetration_fraction = 0.05;  ///< allowed penetration / smaller radius [-]
};

/// A loom card: picks × heddles, 1 = up.
struct LoomCard {
  std::vector<std::vector<int>> rows;  ///< rows[pick][heddle]
  std::string source;                  ///< file it was read from (for messages)
  int picks() const { return static_cast<int>(rows.size()); }
  int heddles() const { return rows.empty() ? 0 : static_cast<int>(rows.front().size()); }
};

struct HarnessCase {
  std::string name;
  std::string file;  ///< the case file, for messages
  HeddleSpec heddle;
  YarnSpec yarn;
  std::vector<BoardHole> holes;
  /// How the yarns of two heddles on one hole line start beside it (docs/case-format.md, [board]).
  /// column: both yarns on their column's side; front_column / back_column: the yarn of the heddle
  /// nearer the fabric (front, smaller x) / of the other (back) on the column's side, the other yarn
  /// on the far side.
  enum class LineSides { column, front_column, back_column };
  LineSides line_sides = LineSides::column;
  std::vector<HeddleAssignment> heddles;  ///< heddle i (0-based; printed 1-based)
  ShedSpec shed;
  std::string loom_card_path;  ///< as written in the case, resolved against the case's folder
  LoomCard card;
  /// Printed number of heddle i in names and messages (empty: i + 1). A case cut out of a larger
  /// one (column_case) keeps the numbers of the larger case.
  std::vector<int> heddle_numbers;

  int heddle_count() const { return static_cast<int>(heddles.size()); }
  int heddle_number(int i) const { return heddle_numbers.empty() ? i + 1 : heddle_numbers[i]; }
};

}  // namespace heddle
