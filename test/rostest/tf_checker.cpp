// tf of a simulated drop: the frames exist and form one tree, the confluence-to-vehicle and
// confluence-to-canopy distances equal the configured geometry, the rigging and hanging angles
// appear between their frames, and the tree agrees with the state and odometry topics (ENU).
#include <nav_msgs/Odometry.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "drop_listener.hpp"

namespace pds::rostest {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Vector3d translation(const geometry_msgs::TransformStamped& t) {
  return {t.transform.translation.x, t.transform.translation.y, t.transform.translation.z};
}
Eigen::Quaterniond rotation(const geometry_msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

// One drop for all the tests below: the listeners live for the whole suite.
struct Recorded {
  tf2_ros::Buffer buffer{ros::Duration(30.0)};
  tf2_ros::TransformListener listener{buffer};
  DropListener drop{"/pds"};
  std::optional<nav_msgs::Odometry> odom;
  ros::Subscriber odom_sub = drop.nodeHandle().subscribe<nav_msgs::Odometry>(
      "vehicle/odom", 0, [this](const nav_msgs::Odometry::ConstPtr& o) { odom = *o; });
  ros::Time last;
  ::testing::AssertionResult ready = ::testing::AssertionFailure() << "not waited for";
};

class TfTree : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    r_ = new Recorded;
    r_->ready = r_->drop.waitForEnd(requiredParam<double>("timeout_s"));
    if (!r_->ready || r_->drop.states().empty()) return;
    r_->last = ros::Time(r_->drop.states().back().t_s);
    // The listener has its own thread: wait until it holds the last sample's tree.
    r_->ready = DropListener::spinUntil(
        [] {
          return r_->buffer.canTransform("world", "vehicle", r_->last) &&
                 r_->buffer.canTransform("world", "parafoil", r_->last) && r_->odom && r_->odom->header.stamp == r_->last;
        },
        10.0, "tf and odometry of the last sample");
  }
  static void TearDownTestSuite() { delete r_; }
  void SetUp() override { ASSERT_TRUE(r_->ready); }

  geometry_msgs::TransformStamped lookup(const std::string& target, const std::string& source) {
    return r_->buffer.lookupTransform(target, source, r_->last);
  }

  static Recorded* r_;
};
Recorded* TfTree::r_ = nullptr;

TEST_F(TfTree, FramesExistAndAreConnected) {
  for (const char* f : {"world", "confluence", "lines", "parafoil", "hang", "vehicle"})
    EXPECT_TRUE(r_->buffer._frameExists(f)) << "frame " << f << " is missing; tf holds:\n" << r_->buffer.allFramesAsString();
  for (const char* f : {"confluence", "parafoil", "vehicle"}) {
    std::string why;
    EXPECT_TRUE(r_->buffer.canTransform("world", f, r_->last, &why)) << f << " is not connected to world: " << why;
  }
}

TEST_F(TfTree, DistancesEqualTheConfiguredGeometry) {
  const double tol_m = requiredParam<double>("tolerance_m");
  EXPECT_NEAR(translation(lookup("confluence", "vehicle")).norm(), requiredParam<double>("confluence_to_cg_m"), tol_m);
  EXPECT_NEAR(translation(lookup("confluence", "parafoil")).norm(), requiredParam<double>("line_length_m"), tol_m);
}

TEST_F(TfTree, RiggingAndHangingAnglesAreVisibleInTheTree) {
  const double tol_rad = 1e-9;
  const Eigen::Quaterniond rig = rotation(lookup("lines", "parafoil").transform.rotation);
  const Eigen::Quaterniond hang = rotation(lookup("hang", "vehicle").transform.rotation);
  EXPECT_NEAR(Eigen::AngleAxisd(rig).angle(), requiredParam<double>("rigging_angle_deg") * kDegToRad, tol_rad);
  EXPECT_NEAR(Eigen::AngleAxisd(hang).angle(), requiredParam<double>("hanging_angle_deg") * kDegToRad, tol_rad);
  // Both are pitch rotations: about the body y axis.
  EXPECT_NEAR(std::abs(Eigen::AngleAxisd(rig).axis().y()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(Eigen::AngleAxisd(hang).axis().y()), 1.0, 1e-9);
}

TEST_F(TfTree, TreeAgreesWithStateAndOdometryInEnu) {
  const pds::PdsState& s = r_->drop.states().back();
  const double tol_m = requiredParam<double>("tolerance_m");
  const Eigen::Vector3d vehicle = translation(lookup("world", "vehicle"));
  const Eigen::Vector3d canopy = translation(lookup("world", "parafoil"));
  // ENU: x east, y north, z up.
  EXPECT_NEAR(vehicle.x(), s.vehicle_pos_ned_m.y, tol_m);
  EXPECT_NEAR(vehicle.y(), s.vehicle_pos_ned_m.x, tol_m);
  EXPECT_NEAR(vehicle.z(), -s.vehicle_pos_ned_m.z, tol_m);
  EXPECT_NEAR(canopy.x(), s.canopy_pos_ned_m.y, tol_m);
  EXPECT_NEAR(canopy.y(), s.canopy_pos_ned_m.x, tol_m);
  EXPECT_NEAR(canopy.z(), -s.canopy_pos_ned_m.z, tol_m);
  EXPECT_GT(canopy.z(), vehicle.z()) << "the canopy flies above the vehicle";
  // The chain world -> confluence -> lines -> hang -> vehicle gives the attitude Odometry reports.
  const Eigen::Quaterniond q_tf = rotation(lookup("world", "vehicle").transform.rotation);
  const Eigen::Quaterniond q_odom = rotation(r_->odom->pose.pose.orientation);
  EXPECT_NEAR(q_tf.angularDistance(q_odom), 0.0, 1e-9);
  EXPECT_NEAR(r_->odom->pose.pose.position.z, vehicle.z(), tol_m);
}

}  // namespace
}  // namespace pds::rostest
