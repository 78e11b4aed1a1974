#include <cmath>

#include "pds_dynamics/pds_model.hpp"

namespace pds::dynamics {

Eigen::Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d linesFromHang(double rel_yaw, double rel_pitch, double rel_roll) {
  Eigen::Matrix3d R = rotZ(rel_yaw) * rotY(rel_pitch);
  if (rel_roll != 0.0) R = R * rotX(rel_roll);  // a locked roll costs the right-hand side nothing
  return R;
}

// Stevens & Lewis, Aircraft Control and Simulation, eq. 1.3-20 (NED <- body, Z-Y-X sequence).
Eigen::Matrix3d rotationFromEulerZyx(double roll, double pitch, double yaw) {
  return rotZ(yaw) * rotY(pitch) * rotX(roll);
}

Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& R) {
  const double pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace pds::dynamics
