#include "pds_dynamics/drop_publisher_ros.hpp"

#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>

#include "pds_dynamics/canopy_mass.hpp"

namespace pds::rosio {

namespace {
// Visual only: a box of the X-38 V-132's size (about 7 m x 3.5 m x 1.5 m).
constexpr double kVehicleLength_m = 7.0, kVehicleWidth_m = 3.5, kVehicleHeight_m = 1.5;
constexpr double kCanopyThickness_m = 0.6;
constexpr double kLineWidth_m = 0.08;

visualization_msgs::Marker marker(const std::string& frame, const ros::Time& stamp, int id, int type, float r,
                                  float g, float b) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = "pds";
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 0.9f;
  m.frame_locked = true;  // follows its frame between marker updates
  return m;
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}
}  // namespace

DropPublisher::DropPublisher(ros::NodeHandle& nh, const dynamics::Scenario& scenario, const std::string& world_frame,
                             double marker_rate_hz, TopicCounts& counts)
    : scenario_(scenario), counts_(counts), frames_(frameNames(world_frame, "")), marker_period_s_(1.0 / marker_rate_hz) {
  // Queue 0 (unbounded): a fast run must not drop samples on the way to a bag.
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 0);
  state_pub_ = nh.advertise<pds::PdsState>("state", 0);
  parafoil_odom_pub_ = nh.advertise<nav_msgs::Odometry>("parafoil/odom", 0);
  vehicle_odom_pub_ = nh.advertise<nav_msgs::Odometry>("vehicle/odom", 0);
  vehicle_imu_pub_ = nh.advertise<sensor_msgs::Imu>("vehicle/imu", 0);
  tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 0);
  tf_static_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf_static", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 0);
}

std::vector<ros::Publisher> DropPublisher::publishers() const {
  return {clock_pub_, state_pub_, parafoil_odom_pub_, vehicle_odom_pub_, vehicle_imu_pub_, tf_pub_, tf_static_pub_, marker_pub_};
}

void DropPublisher::publishStaticFrames(double t_s) {
  tf2_msgs::TFMessage m;
  m.transforms = staticFrames(scenario_, frames_, t_s);
  counts_.publish(tf_static_pub_, m);
}

void DropPublisher::publish(const dynamics::ModelSnapshot& s) {
  rosgraph_msgs::Clock clock;
  clock.clock = stampOf(s.t_s);
  counts_.publish(clock_pub_, clock);
  counts_.publish(state_pub_, toMsg(s));
  counts_.publish(parafoil_odom_pub_, toOdometry(s.t_s, frames_.world, frames_.parafoil, s.canopy_pos_ned, s.canopy_vel_ned,
                                        s.R_np, s.omega_p_radps));
  counts_.publish(vehicle_odom_pub_, toOdometry(s.t_s, frames_.world, frames_.vehicle, s.vehicle_pos_ned, s.vehicle_vel_ned,
                                       s.R_nv, s.vehicle_rates_body_radps));
  counts_.publish(vehicle_imu_pub_, toImu(s.t_s, frames_.vehicle, s.R_nv, s.vehicle_rates_body_radps,
                                          s.vehicle_specific_force_body));
  tf2_msgs::TFMessage tf;
  tf.transforms = movingFrames(s, scenario_, frames_);
  counts_.publish(tf_pub_, tf);
  if (s.t_s >= next_marker_t_s_) {
    publishMarkers(s);
    next_marker_t_s_ = s.t_s + marker_period_s_;
  }
}

void DropPublisher::publishMarkers(const dynamics::ModelSnapshot& s) {
  using visualization_msgs::Marker;
  const ros::Time stamp = stampOf(s.t_s);
  const auto& p = scenario_.parafoil;
  const double span_m = canopySpan_m(p, s.area_m2);
  visualization_msgs::MarkerArray a;

  Marker canopy = marker(frames_.parafoil, stamp, 0, Marker::CUBE, 0.95f, 0.45f, 0.1f);
  canopy.pose.position.x = -0.25 * p.chord_m;  // the box's centre is a quarter chord aft of the reference
  canopy.scale.x = p.chord_m;
  canopy.scale.y = span_m;
  canopy.scale.z = kCanopyThickness_m;
  a.markers.push_back(canopy);

  Marker lines = marker(frames_.lines, stamp, 1, Marker::LINE_LIST, 0.8f, 0.8f, 0.8f);
  lines.scale.x = kLineWidth_m;
  for (const double y : {-0.5 * span_m, 0.0, 0.5 * span_m}) {
    lines.points.push_back(point(0.0, 0.0, 0.0));
    lines.points.push_back(point(0.0, y, p.line_length_m + s.line_stretch_m));  // up to the canopy
  }
  a.markers.push_back(lines);

  Marker riser = marker(frames_.hang, stamp, 2, Marker::LINE_LIST, 0.8f, 0.8f, 0.2f);
  riser.scale.x = 2.0 * kLineWidth_m;
  riser.points = {point(0.0, 0.0, 0.0), point(0.0, 0.0, -scenario_.vehicle.confluence_to_cg_m)};
  a.markers.push_back(riser);

  Marker vehicle = marker(frames_.vehicle, stamp, 3, Marker::CUBE, 0.3f, 0.3f, 0.9f);
  vehicle.scale.x = kVehicleLength_m;
  vehicle.scale.y = kVehicleWidth_m;
  vehicle.scale.z = kVehicleHeight_m;
  a.markers.push_back(vehicle);
  counts_.publish(marker_pub_, a);
}

}  // namespace pds::rosio
