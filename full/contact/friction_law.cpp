#include "full/contact/friction_law.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace heddle::full {

namespace {
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("regularized_coulomb: ") + what);
}
}  // namespace

FrictionLawValue regularized_coulomb(const Eigen::Vector3d& trial_elastic_slip, double normal_force,
                                     double mu, double tangential_stiffness) {
  require(trial_elastic_slip.allFinite(), "trial_elastic_slip must be finite");
  require(std::isfinite(normal_force) && normal_force >= 0, "normal_force must be finite and >= 0");
  require(std::isfinite(mu) && mu >= 0, "mu must be finite and >= 0");
  require(std::isfinite(tangential_stiffness) && tangential_stiffness > 0,
          "tangential_stiffness must be finite and > 0");

  const Eigen::Vector3d& u = trial_elastic_slip;
  const double kt = tangential_stiffness;
  const double capacity = mu * normal_force;
  const double norm_u = u.norm();

  FrictionLawValue v;
  if (capacity > 0 && kt * norm_u <= capacity) {  // stick
    v.force = kt * u;
    v.dforce_dslip = kt * Eigen::Matrix3d::Identity();
    v.dforce_dnormal.setZero();
    v.elastic_slip = u;
    v.sliding = false;
    return v;
  }
  if (norm_u == 0) {  // zero capacity at zero slip: nothing transmitted, nothing to differentiate
    v.force.setZero();
    v.dforce_dslip.setZero();
    v.dforce_dnormal.setZero();
    v.elastic_slip.setZero();
    v.sliding = false;
    return v;
  }
  const Eigen::Vector3d dir = u / norm_u;  // slip: return map onto the Coulomb circle
  v.force = capacity * dir;
  v.dforce_dslip = (capacity / norm_u) * (Eigen::Matrix3d::Identity() - dir * dir.transpose());
  v.dforce_dnormal = mu * dir;
  v.elastic_slip = (capacity / kt) * dir;
  v.sliding = true;
  return v;
}

FrictionLawValue regularized_coulomb_slip_length(const Eigen::Vector3d& trial_elastic_slip,
                                                 double normal_force, double mu, double slip_length) {
  require(std::isfinite(slip_length) && slip_length > 0, "slip_length must be finite and > 0");
  require(std::isfinite(mu) && mu >= 0, "mu must be finite and >= 0");
  require(std::isfinite(normal_force) && normal_force >= 0, "normal_force must be finite and >= 0");
  const double capacity = mu * normal_force;
  if (capacity > 0 && trial_elastic_slip.allFinite() && trial_elastic_slip.norm() <= slip_length) {
    FrictionLawValue v;  // stick: T = (μ N / s) u
    v.force = (capacity / slip_length) * trial_elastic_slip;
    v.dforce_dslip = (capacity / slip_length) * Eigen::Matrix3d::Identity();
    v.dforce_dnormal = (mu / slip_length) * trial_elastic_slip;
    v.elastic_slip = trial_elastic_slip;
    v.sliding = false;
    return v;
  }
  // Slip (or zero capacity): the stiffness form with kt = μ N / s gives u_e = s û.
  const double kt = capacity > 0 ? capacity / slip_length : 1.0;
  return regularized_coulomb(trial_elastic_slip, normal_force, mu, kt);
}

}  // namespace heddle::full
