// The pds_staging node: owns the scenario's stage schedule and a StagingSequencer, answers the
// dynamics' lockstep requests, and publishes every stage event and the current stage and area.
//   subscribes  staging/request (pds/StagingRequest)
//   publishes   staging/status  (pds/StagingStatus, latched; one per request, same seq)
//               staging/events  (pds/StageEvent, one per fired stage; combined stages fire once)
#pragma once

#include <ros/node_handle.h>

#include <cstdint>
#include <optional>

#include "pds/StagingRequest.h"
#include "pds/StagingStatus.h"
#include "pds_staging/staging_sequencer.hpp"

namespace pds::rosio {

class StagingNode {
 public:
  // Loads the schedule (parameter `scenario`) and waits for `~wait_for_subscribers`. Throws
  // ParameterError naming the parameter when the scenario is unusable.
  StagingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  void onRequest(const pds::StagingRequest::ConstPtr& req);
  pds::StagingStatus serve(const pds::StagingRequest& req);

  ros::NodeHandle nh_;
  staging::StageSchedule planned_;
  std::optional<staging::StagingSequencer> sequencer_;
  ros::Publisher status_pub_, events_pub_;
  ros::Subscriber request_sub_;
  std::uint64_t last_seq_ = 0;
  pds::StagingStatus last_status_;
};

}  // namespace pds::rosio
