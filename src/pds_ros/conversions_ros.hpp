// The one place where core types become ROS messages and back, and where the core's NED/FRD
// conventions meet ROS's ENU/FLU (REP-103, REP-105). Nodes call these; they convert nothing
// themselves.
#pragma once

#include <Eigen/Core>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Vector3.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <ros/time.h>

#include <string>
#include <vector>

#include "pds/AeroTable.h"
#include "pds/DropRecordMeta.h"
#include "pds/FlightDerived.h"
#include "pds/PdsState.h"
#include "pds/Stage.h"
#include "pds/StageEvent.h"
#include "pds/StagingStatus.h"
#include "pds_aero/confluence_moment.hpp"
#include "pds_dynamics/pds_model.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"
#include "pds_staging/staging_sequencer.hpp"

namespace pds::rosio {

// ---- Frames: NED world / FRD body (core) <-> ENU world / FLU body (ROS) ----
// p_enu = (east, north, up) = (y, x, -z).
Eigen::Vector3d enuFromNed(const Eigen::Vector3d& v_ned);
Eigen::Vector3d nedFromEnu(const Eigen::Vector3d& v_enu);
// Body FRD -> FLU flips y and z.
Eigen::Vector3d fluFromFrd(const Eigen::Vector3d& v_frd);
// A body attitude R (FRD body -> NED) as the ROS attitude (FLU body -> ENU).
Eigen::Matrix3d enuFluFromNedFrd(const Eigen::Matrix3d& R_ned_frd);
// A rotation between two FRD-style frames as the rotation between their FLU counterparts.
Eigen::Matrix3d fluFromFrdRelative(const Eigen::Matrix3d& R_frd);

geometry_msgs::Vector3 toVector3(const Eigen::Vector3d& v);
Eigen::Vector3d fromVector3(const geometry_msgs::Vector3& v);
geometry_msgs::Quaternion toQuaternion(const Eigen::Matrix3d& R);

// Sim time as a ROS stamp; throws std::invalid_argument for negative or non-finite times.
ros::Time stampOf(double t_s);

// ---- State ----
pds::PdsState toMsg(const dynamics::ModelSnapshot& s);
// The inverse, exact for every field the message carries.
dynamics::ModelSnapshot snapshotFromMsg(const pds::PdsState& m);

// Odometry of one body for standard tools: pose of `child_frame` in `world_frame` (ENU), twist in
// the child frame (FLU), as REP-105 and nav_msgs/Odometry define them.
nav_msgs::Odometry toOdometry(double t_s, const std::string& world_frame, const std::string& child_frame,
                              const Eigen::Vector3d& pos_ned, const Eigen::Vector3d& vel_ned,
                              const Eigen::Matrix3d& R_ned_frd, const Eigen::Vector3d& rates_frd_radps);

// The vehicle's inertial unit as REP-145 has it, in `body_frame` (FLU): orientation of the body in
// the ENU world, body rates, and the accelerometer's specific force (+9.81 m/s^2 up at rest).
// Covariances are all 0: unknown (sensor_msgs/Imu).
sensor_msgs::Imu toImu(double t_s, const std::string& body_frame, const Eigen::Matrix3d& R_ned_frd,
                       const Eigen::Vector3d& rates_frd_radps, const Eigen::Vector3d& specific_force_frd_mps2);

// ---- tf frames ----
// The tree: world -> confluence (the confluence point, world-aligned axes) -> lines (the line
// frame: z up the lines to the canopy) -> parafoil (the canopy quarter chord, FLU body; pitched by
// the rigging angle) and lines -> hang (relative yaw and pitch of the vehicle) -> vehicle (the
// vehicle CG, FLU body; pitched by the hanging angle).
struct FrameNames {
  std::string world, confluence, lines, parafoil, hang, vehicle;
};
FrameNames frameNames(const std::string& world_frame, const std::string& prefix);
// The rigging and hanging geometry, constant over a drop: lines -> parafoil (unless the lines are
// elastic) and hang -> vehicle.
std::vector<geometry_msgs::TransformStamped> staticFrames(const dynamics::Scenario& scenario, const FrameNames& f,
                                                          double t_s);
// The moving part: world -> confluence, confluence -> lines, lines -> hang, and with elastic lines
// lines -> parafoil (line_length_m plus the stretch).
std::vector<geometry_msgs::TransformStamped> movingFrames(const dynamics::ModelSnapshot& s,
                                                          const dynamics::Scenario& scenario, const FrameNames& f);
// One body directly under the world frame (the replay's vehicle).
geometry_msgs::TransformStamped bodyFrame(double t_s, const std::string& world_frame, const std::string& child_frame,
                                          const Eigen::Vector3d& pos_ned, const Eigen::Matrix3d& R_ned_frd);

// ---- Staging ----
pds::Stage toMsg(const staging::Stage& s);
staging::Stage stageFromMsg(const pds::Stage& m);
const char* triggerName(const staging::StageSchedule& planned, int stage_index);
pds::StageEvent toMsg(const staging::StageEvent& e, const staging::StageSchedule& planned);
// The sequencer's state after an update that fired `fired`, answering request `seq`.
pds::StagingStatus toStatusMsg(const staging::StagingSequencer& sequencer, std::uint64_t seq, double t_s,
                               const std::vector<staging::StageEvent>& fired);
staging::StageSchedule realisedFromMsg(const pds::StagingStatus& m);
std::vector<staging::StageEvent> firedFromMsg(const pds::StagingStatus& m);

// ---- Aero ----
pds::AeroTable toMsg(const aero::AeroTable& table, const aero::CanopyGeometry& geometry,
                     const std::vector<dynamics::EffectSpec>& effects, const std::string& source,
                     std::uint32_t revision);
// Throws pds::InputError (naming `source` and the field) when the message is not a usable table.
aero::AeroTable tableFromMsg(const pds::AeroTable& m, const std::string& source);
aero::CanopyGeometry geometryFromMsg(const pds::AeroTable& m);
std::vector<dynamics::EffectSpec> effectsFromMsg(const pds::AeroTable& m);

// ---- Drop records ----
pds::DropRecordMeta toMsg(const replay::DropRecordMeta& meta);
replay::DropRecordMeta metaFromMsg(const pds::DropRecordMeta& m);

// One sample of a record as the state the simulation publishes: the measured fields, what the
// study's reduction derives from them, NaN for the rest. The record holds no horizontal position:
// pos_ne_m is the caller's integral of the ground velocity.
pds::PdsState stateFromRecord(const replay::DropRecord& record, const replay::FlightReduction& reduction,
                              std::size_t i, const Eigen::Vector2d& pos_ne_m);
pds::FlightDerived toDerivedMsg(const replay::FlightReduction& reduction, std::size_t i);

// The drop record a sequence of states implies (the inverse of stateFromRecord, and for a
// simulation the same record pds_sim writes). Optional columns whose samples are all NaN are left
// out.
replay::DropRecord recordFromStates(const std::vector<pds::PdsState>& states, const replay::DropRecordMeta& meta);

}  // namespace pds::rosio
