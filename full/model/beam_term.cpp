#include "full/model/beam_term.hpp"

namespace heddle::full {

void BeamTerm::declare_coupling(CouplingGraph& graph) const {
  for (const BeamElement& e : model_.elements())
    graph.add_clique(e.nodes);
}

void BeamTerm::assemble(const Eigen::VectorXd& x, double, Eigen::VectorXd& r, TangentScatter* K) const {
  ElementVector f;
  ElementMatrix Ke;
  const bool use_mip = mixed_ && iteration_stress_.size() == model_.elements().size();
  for (std::size_t k = 0; k < model_.elements().size(); ++k) {
    const BeamElement& e = model_.elements()[k];
    beam_element_residual_tangent(model_.gather(e, x), e.reference, model_.property_of(e).stiffness, f,
                                  K ? &Ke : nullptr, use_mip ? &iteration_stress_[k] : nullptr);
    for (int n = 0; n < kElementNodes; ++n)
      r.segment<kNodeDofs>(kNodeDofs * e.nodes[n]) += f.segment<kNodeDofs>(kNodeDofs * n);
    if (K) K->add(e.nodes, Ke);
  }
}

void BeamTerm::newton_begin(const Eigen::VectorXd& x) {
  if (!mixed_) return;
  iteration_stress_.resize(model_.elements().size());
  for (std::size_t k = 0; k < model_.elements().size(); ++k) {
    const BeamElement& e = model_.elements()[k];
    const ElementVector xe = model_.gather(e, x);
    for (int g = 0; g < kGaussPoints; ++g)
      iteration_stress_[k][g] = beam_stress_resultants(xe, e.reference, model_.property_of(e).stiffness, g);
  }
}

void BeamTerm::newton_correction(const Eigen::VectorXd& x, const Eigen::VectorXd& dx, double step) {
  if (!mixed_ || iteration_stress_.size() != model_.elements().size()) return;
  for (std::size_t k = 0; k < model_.elements().size(); ++k) {
    const BeamElement& e = model_.elements()[k];
    iteration_stress_[k] = beam_linearized_stresses(model_.gather(e, x), step * model_.gather(e, dx),
                                                    e.reference, model_.property_of(e).stiffness);
  }
}

double BeamTerm::energy(const Eigen::VectorXd& x) const {
  double W = 0;
  for (const BeamElement& e : model_.elements())
    W += beam_element_energy(model_.gather(e, x), e.reference, model_.property_of(e).stiffness);
  return W;
}

}  // namespace heddle::full
