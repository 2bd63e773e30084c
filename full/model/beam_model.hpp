#pragma once
/// \file beam_model.hpp
/// A set of beams meshed with 3-node director elements: nodes, reference DOFs, properties.
///
/// DOF layout: node n owns x[9n .. 9n+8] = (r, d1, d2). The reference vector X holds the stress-free
/// configuration; the state vector x of the solver has the same layout (positions, not displacements).
///
/// Example:
///   BeamModel model;
///   int steel = model.add_property("rod", SectionMoments::circle(1e-3), {.young = 210e9, .poisson = 0.3});
///   Beam b = model.add_straight_beam("cantilever", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 20, steel);
///   int tip = b.nodes.back();

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "full/beam/beam_element.hpp"
#include "full/beam/section.hpp"
#include "full/beam/section_law.hpp"

namespace heddle::full {

struct BeamProperty {
  std::string name;
  SectionMoments section;
  BeamMaterial material;
  SectionStiffness stiffness;  ///< D, derived from section and material
};

struct BeamElement {
  std::array<int, kElementNodes> nodes{};  ///< end, middle, end
  int property = 0;
  int beam = 0;
  BeamElementReference reference;
};

/// An ordered chain of nodes along one beam axis (2 n_elements + 1 nodes).
struct Beam {
  std::string name;
  std::vector<int> nodes;
  std::vector<int> elements;
  int property = 0;
};

class BeamModel {
 public:
  /// Adds a property; returns its index. Throws std::invalid_argument on a bad material or section.
  int add_property(std::string name, const SectionMoments& section, const BeamMaterial& material);

  /// A straight beam from `start` to `end` with `elements` elements. d1 is `d1_hint` made orthogonal
  /// to the axis, d2 = t × d1 (so (d1, d2, t) is right-handed).
  Beam add_straight_beam(std::string name, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                          const Eigen::Vector3d& d1_hint, int elements, int property);

  /// A beam through the given node points (2 n + 1 of them, odd count >= 3) with d1 orthogonalised to
  /// the local tangent at each node; curved reference shapes are stress-free.
  Beam add_beam_through(std::string name, const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Eigen::Vector3d>& d1_hints, int property);

  int node_count() const { return static_cast<int>(reference_.size() / kNodeDofs); }
  int dof_count() const { return static_cast<int>(reference_.size()); }
  const Eigen::VectorXd& reference() const { return reference_; }
  const std::vector<BeamElement>& elements() const { return elements_; }
  const std::vector<Beam>& beams() const { return beams_; }
  const std::vector<BeamProperty>& properties() const { return properties_; }
  const BeamProperty& property_of(const BeamElement& e) const { return properties_[e.property]; }

  /// The 27 DOFs of element e gathered from x.
  ElementVector gather(const BeamElement& e, const Eigen::VectorXd& x) const;

  static int dof(int node, int component) { return kNodeDofs * node + component; }

 private:
  int add_node(const Eigen::Vector3d& r, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2);

  Eigen::VectorXd reference_;
  std::vector<BeamElement> elements_;
  std::vector<Beam> beams_;
  std::vector<BeamProperty> properties_;
};

}  // namespace heddle::full
