#include "src/harness/isolated_heddle.hpp"

namespace heddle {

namespace {

/// P for the eyelet centre at height z_centre (isolated_heddle.hpp).
double yarn_push(const Eigen::Vector3d& fabric, const Eigen::Vector3d& letoff, double x, double z_centre,
                 double clearance) {
  const double t = (x - fabric.x()) / (letoff.x() - fabric.x());
  const Eigen::Vector3d on_line = fabric + t * (letoff - fabric);
  const double low = z_centre - clearance, high = z_centre + clearance;  // crown contact heights
  double z = on_line.z();
  if (low > z)
    z = low;  // the lower ring lifts the yarn
  else if (high < z)
    z = high;  // the upper ring holds it down
  else
    return 0;
  const Eigen::Vector3d E(x, on_line.y(), z);
  return (E.z() - fabric.z()) / (E - fabric).norm() + (E.z() - letoff.z()) / (E - letoff).norm();
}

}  // namespace

IsolatedHeddle isolated_heddle(const HarnessCase& c, const HarnessLayout& layout, int k) {
  const LayoutHeddle& h = layout.heddles.at(k);
  const LayoutYarn& y = layout.yarns.at(k);
  const double clearance = 0.5 * c.heddle.eyelet_height - c.heddle.ring.radius - c.yarn.section.radius;
  const double x = h.top_down.x();
  const double T = c.yarn.tension, F = c.heddle.spring_force;
  IsolatedHeddle out;
  out.yarn_down = T * yarn_push(y.fabric_nominal, y.letoff_nominal, x, c.shed.eyelet_z_down, clearance);
  out.yarn_up =
      T * yarn_push(y.fabric_nominal, y.letoff_nominal, x, c.shed.eyelet_z_down + h.lift, clearance);
  out.force_down = F + out.yarn_down;
  out.force_up = F + out.yarn_up;
  return out;
}

}  // namespace heddle
