#include "full/model/beam_model.hpp"

#include <stdexcept>

namespace heddle::full {

int BeamModel::add_property(std::string name, const SectionMoments& section, const BeamMaterial& material) {
  properties_.push_back({std::move(name), section, material, section_stiffness(material, section)});
  return static_cast<int>(properties_.size()) - 1;
}

int BeamModel::add_node(const Eigen::Vector3d& r, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2) {
  const int n = node_count();
  reference_.conservativeResize(reference_.size() + kNodeDofs);
  reference_.segment<3>(kNodeDofs * n) = r;
  reference_.segment<3>(kNodeDofs * n + 3) = d1;
  reference_.segment<3>(kNodeDofs * n + 6) = d2;
  return n;
}

Beam BeamModel::add_straight_beam(std::string name, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                  const Eigen::Vector3d& d1_hint, int elements, int property) {
  if (elements < 1) throw std::invalid_argument("add_straight_beam: need at least one element");
  std::vector<Eigen::Vector3d> points(2 * elements + 1);
  for (int k = 0; k <= 2 * elements; ++k)
    points[k] = start + (end - start) * (double(k) / (2 * elements));
  return add_beam_through(std::move(name), points, std::vector<Eigen::Vector3d>(points.size(), d1_hint),
                          property);
}

Beam BeamModel::add_beam_through(std::string name, const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector3d>& d1_hints, int property) {
  const int n = static_cast<int>(points.size());
  if (n < 3 || n % 2 == 0)
    throw std::invalid_argument("add_beam_through: need an odd number (>= 3) of points");
  if (d1_hints.size() != points.size())
    throw std::invalid_argument("add_beam_through: one d1 hint per point");
  if (property < 0 || property >= static_cast<int>(properties_.size()))
    throw std::invalid_argument("add_beam_through: unknown property");
  Beam beam{std::move(name), {}, {}, property};
  for (int k = 0; k < n; ++k) {
    // Tangent of the quadratic interpolant: one-sided second-order at the two ends (dN(∓1) of the
    // end element), central in between; a chord at the ends would tilt a curved beam's directors.
    const Eigen::Vector3d t =
        (k == 0       ? Eigen::Vector3d(-1.5 * points[0] + 2 * points[1] - 0.5 * points[2])
         : k == n - 1 ? Eigen::Vector3d(1.5 * points[n - 1] - 2 * points[n - 2] + 0.5 * points[n - 3])
                      : Eigen::Vector3d(points[k + 1] - points[k - 1]))
            .normalized();
    Eigen::Vector3d d1 = d1_hints[k] - d1_hints[k].dot(t) * t;
    if (d1.norm() < 1e-9) throw std::invalid_argument("add_beam_through: d1 hint parallel to the axis");
    d1.normalize();
    beam.nodes.push_back(add_node(points[k], d1, t.cross(d1)));
  }
  const int beam_index = static_cast<int>(beams_.size());
  for (int e = 0; e < (n - 1) / 2; ++e) {
    BeamElement el;
    el.nodes = {beam.nodes[2 * e], beam.nodes[2 * e + 1], beam.nodes[2 * e + 2]};
    el.property = property;
    el.beam = beam_index;
    el.reference = beam_element_reference(gather(el, reference_));
    beam.elements.push_back(static_cast<int>(elements_.size()));
    elements_.push_back(el);
  }
  beams_.push_back(std::move(beam));
  return beams_.back();
}

ElementVector BeamModel::gather(const BeamElement& e, const Eigen::VectorXd& x) const {
  ElementVector xe;
  for (int k = 0; k < kElementNodes; ++k)
    xe.segment<kNodeDofs>(kNodeDofs * k) = x.segment<kNodeDofs>(kNodeDofs * e.nodes[k]);
  return xe;
}

}  // namespace heddle::full
