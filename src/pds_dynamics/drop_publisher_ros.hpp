// Publishes one simulated drop sample on every output the suite offers: /clock, the full state,
// Odometry of both bodies, the tf tree and rviz markers. Knows no physics: it converts with
// pds_ros/conversions_ros and sends.
//   /clock                  rosgraph_msgs/Clock  (sim time = the sample's t_s)
//   state                   pds/PdsState         (NED/FRD, every ModelSnapshot field)
//   parafoil/odom           nav_msgs/Odometry    (ENU pose of the canopy quarter chord, FLU twist)
//   vehicle/odom            nav_msgs/Odometry    (ENU pose of the vehicle CG, FLU twist)
//   vehicle/imu             sensor_msgs/Imu      (the vehicle's accelerometers and rates, FLU body)
//   /tf, /tf_static         tf2_msgs/TFMessage   (world, confluence, lines, parafoil, hang, vehicle)
//   markers                 visualization_msgs/MarkerArray (canopy, lines, risers, vehicle)
#pragma once

#include <ros/node_handle.h>

#include <vector>

#include "pds_dynamics/pds_model.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_ros/conversions_ros.hpp"
#include "pds_ros/topic_counts_ros.hpp"

namespace pds::rosio {

class DropPublisher {
 public:
  // Every message sent is counted in `counts`.
  DropPublisher(ros::NodeHandle& nh, const dynamics::Scenario& scenario, const std::string& world_frame,
                double marker_rate_hz, TopicCounts& counts);

  // The constant frames (latched on /tf_static), stamped at the first sample.
  void publishStaticFrames(double t_s);
  void publish(const dynamics::ModelSnapshot& s);

  // Every publisher, for the start gate.
  std::vector<ros::Publisher> publishers() const;
  const ros::Publisher& clockPublisher() const { return clock_pub_; }

 private:
  void publishMarkers(const dynamics::ModelSnapshot& s);

  const dynamics::Scenario& scenario_;
  TopicCounts& counts_;
  FrameNames frames_;
  double marker_period_s_;
  double next_marker_t_s_ = -1e300;
  ros::Publisher clock_pub_, state_pub_, parafoil_odom_pub_, vehicle_odom_pub_, vehicle_imu_pub_, tf_pub_, tf_static_pub_, marker_pub_;
};

}  // namespace pds::rosio
