// Named indices into the integrated state of the 8-DOF model: the parafoil's 6 DOF (confluence
// point position and velocity, attitude, body rates) and the vehicle's 2 (yaw, then pitch,
// relative to the parafoil's line frame, about the confluence point); with elastic lines
// (scenario key lines) the lines' stretch, and with joint.vehicle_roll the vehicle's roll relative
// to the lines. NED world, FRD bodies.
#pragma once

#include <array>

namespace pds::dynamics {

struct State {
  enum Index : int {
    kPosN = 0,   // confluence point position, NED [m] (3)
    kVelN = 3,   // confluence point inertial velocity, NED [m/s] (3)
    kQuat = 6,   // parafoil attitude, body->NED, w x y z (4)
    kOmega = 10,  // parafoil angular velocity, parafoil body axes [rad/s] (3)
    kRelYaw = 13,    // vehicle yaw relative to the parafoil, about the line axis [rad]
    kRelPitch = 14,  // vehicle pitch relative to the line axis [rad]
    kRelYawRate = 15,
    kRelPitchRate = 16,
    kRigidSize = 17,  // what is integrated with rigid lines
    kLineStretch = 17,      // canopy's distance from the confluence point beyond line_length_m [m]
    kLineStretchRate = 18,  // [m/s]
    kRelRoll = 19,          // vehicle roll relative to the lines, last of yaw-pitch-roll [rad]
    kRelRollRate = 20,
    kSize = 21,
  };
};

// Generalized speeds, in the order used by the mass matrix (the stretch rate only with elastic
// lines, the roll rate only with joint.vehicle_roll).
struct Speed {
  enum Index : int {
    kVel = 0,
    kOmega = 3,
    kRelYawRate = 6,
    kRelPitchRate = 7,
    kLineStretchRate = 8,
    kRelRollRate = 9,
    kSize = 10
  };
};

const char* stateName(int index);

}  // namespace pds::dynamics
