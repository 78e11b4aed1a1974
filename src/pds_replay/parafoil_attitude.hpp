// Parafoil attitude from vehicle attitude (Wright 2000 X-38 deployment study, "Analyzing Flight
// Data"): with beta = 0 the parafoil's x axis lies along the horizontal air-relative velocity, and
// the vehicle body Z axis, expressed in that velocity-aligned level frame, gives the parafoil pitch.
// Angles in radians; Euler angles Z-Y-X taking NED to the FRD body (spec drop-record.md).
#pragma once

#include <array>

namespace pds::replay {

// Vehicle body z axis in NED: third column of R = Rz(yaw) Ry(pitch) Rx(roll) (body to NED).
std::array<double, 3> bodyZInNed(double roll_rad, double pitch_rad, double yaw_rad);

// Wraps to [-pi, pi].
double wrapToPi(double angle_rad);

// Vehicle yaw minus the heading of the horizontal velocity, wrapped to [-pi, pi]; with beta = 0
// this is the yaw of the vehicle relative to its parafoil.
double relativeYaw_rad(double yaw_rad, double velocity_heading_rad);

// True parafoil pitch: the tilt of body Z from the local down axis within the vertical plane that
// holds the horizontal velocity, positive when body Z leans along the velocity (nose up for a vehicle
// flying forward). Equals the study's theta_new = 90 deg - atan(z / |x|) with the sign of
// dot(body Z, horizontal velocity), where x is body Z's component along the horizontal velocity and
// z its down component. For a level vehicle it is 0; at relative yaw 0 it equals the vehicle pitch;
// at relative yaw 90 deg a vehicle roll shows as parafoil pitch and a vehicle pitch does not.
double trueParafoilPitch_rad(double roll_rad, double pitch_rad, double yaw_rad, double velocity_heading_rad);

// Pitch of the suspension-line axis: the vehicle hangs at `hanging_rad` (nose up about its body y) from
// the lines, so the line axis in body axes is (-sin h, 0, cos h); its tilt from the local down axis
// within the velocity's vertical plane, signed as trueParafoilPitch_rad. At relative yaw 0 and roll
// 0 it is vehicle pitch - hanging (the study's subtraction); under relative yaw the hanging tilt
// turns with the vehicle instead of staying in the velocity plane.
double lineAxisPitch_rad(double roll_rad, double pitch_rad, double yaw_rad, double velocity_heading_rad,
                         double hanging_rad);

// The study's formula taken literally, theta_new = 90 deg - atan(z / sqrt(x^2 + y^2)): the whole
// angle between body Z and the local down axis, signed by dot(body Z, horizontal velocity). It
// cannot tell pitch from roll (a vehicle pitch at relative yaw 90 deg still shows in full), which is
// why trueParafoilPitch_rad projects onto the velocity plane instead; kept for comparison with the
// study's figures.
double bodyZTilt_rad(double roll_rad, double pitch_rad, double yaw_rad, double velocity_heading_rad);

}  // namespace pds::replay
