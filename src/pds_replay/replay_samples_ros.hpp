// A drop record ready to replay: the record, the study's reduction of it (reduceFlight) and the
// vehicle's horizontal position, as the messages the simulation publishes, one sample at a time.
#pragma once

#include <Eigen/Core>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include <optional>
#include <string>
#include <vector>

#include "pds/FlightDerived.h"
#include "pds/PdsState.h"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace pds::rosio {

class ReplaySamples {
 public:
  // Throws pds::InputError naming the record when the reduction cannot run on it.
  ReplaySamples(replay::DropRecord record, std::string world_frame, const std::string& frame_prefix);

  std::size_t size() const { return record_.size(); }
  double time(std::size_t i) const { return record_.time_s[i]; }
  const replay::DropRecord& record() const { return record_; }

  pds::PdsState state(std::size_t i) const;
  pds::FlightDerived derived(std::size_t i) const;
  nav_msgs::Odometry odometry(std::size_t i) const;
  // world -> vehicle; none where the sample's position or attitude was not measured (tf refuses NaN).
  std::optional<geometry_msgs::TransformStamped> vehicleFrame(std::size_t i) const;

 private:
  replay::DropRecord record_;
  replay::FlightReduction reduction_;
  // North and east of the vehicle: the record holds none, so the ground velocity is integrated
  // (trapezoid rule) from (0, 0) at the first sample, where the simulation starts too.
  std::vector<Eigen::Vector2d> pos_ne_m_;
  std::string world_frame_, vehicle_frame_;
};

}  // namespace pds::rosio
