#include "pds_replay/parafoil_attitude.hpp"

#include <cmath>

namespace pds::replay {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct VelocityFrameComponents {
  double along;   // along the horizontal velocity
  double across;  // horizontal, 90 deg right of the velocity
  double down;
};

VelocityFrameComponents bodyZInVelocityFrame(double roll_rad, double pitch_rad, double yaw_rad, double heading_rad) {
  const auto z = bodyZInNed(roll_rad, pitch_rad, yaw_rad);
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {c * z[0] + s * z[1], -s * z[0] + c * z[1], z[2]};
}

double signOf(double x) { return x < 0.0 ? -1.0 : 1.0; }

}  // namespace

std::array<double, 3> bodyZInNed(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  return {cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr};
}

double wrapToPi(double angle_rad) { return std::remainder(angle_rad, 2.0 * kPi); }

double relativeYaw_rad(double yaw_rad, double velocity_heading_rad) { return wrapToPi(yaw_rad - velocity_heading_rad); }

double trueParafoilPitch_rad(double roll_rad, double pitch_rad, double yaw_rad, double velocity_heading_rad) {
  const auto z = bodyZInVelocityFrame(roll_rad, pitch_rad, yaw_rad, velocity_heading_rad);
  // atan2(x, z) is 90 deg - atan(z / |x|) for z > 0 with the sign of x = dot(body Z, horizontal velocity).
  return std::atan2(z.along, z.down);
}

double lineAxisPitch_rad(double roll_rad, double pitch_rad, double yaw_rad, double heading_rad, double hanging_rad) {
  const auto z = bodyZInVelocityFrame(roll_rad, pitch_rad, yaw_rad, heading_rad);
  // Body x in NED: first column of Rz(yaw) Ry(pitch) Rx(roll); in the velocity frame like body z.
  const double cp = std::cos(pitch_rad), c = std::cos(heading_rad), s = std::sin(heading_rad);
  const double xn = std::cos(yaw_rad) * cp, xe = std::sin(yaw_rad) * cp, xd = -std::sin(pitch_rad);
  const double x_along = c * xn + s * xe;
  const double sh = std::sin(hanging_rad), ch = std::cos(hanging_rad);
  return std::atan2(ch * z.along - sh * x_along, ch * z.down - sh * xd);
}

double bodyZTilt_rad(double roll_rad, double pitch_rad, double yaw_rad, double velocity_heading_rad) {
  const auto z = bodyZInVelocityFrame(roll_rad, pitch_rad, yaw_rad, velocity_heading_rad);
  const double horizontal = std::hypot(z.along, z.across);
  return signOf(z.along) * (0.5 * kPi - std::atan2(z.down, horizontal));
}

}  // namespace pds::replay
