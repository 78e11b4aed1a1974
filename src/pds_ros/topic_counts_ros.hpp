// Counts what a node publishes per topic, so its final RunStatus can tell a recorder when the bag
// holds everything (no guessing from quiet periods).
#pragma once

#include <ros/publisher.h>

#include <cstdint>
#include <map>
#include <string>

#include "pds/RunStatus.h"

namespace pds::rosio {

class TopicCounts {
 public:
  template <class M>
  void publish(const ros::Publisher& pub, const M& msg) {
    pub.publish(msg);
    ++counts_[pub.getTopic()];
  }
  // Messages another node published on this run's behalf (the staging node's answers).
  void add(const std::string& topic, std::uint32_t n) { counts_[topic] += n; }
  // Publishes `status` on `pub` with the counts, this message included.
  void publishStatus(const ros::Publisher& pub, pds::RunStatus status) {
    ++counts_[pub.getTopic()];
    status.topics.clear();
    status.counts.clear();
    for (const auto& [topic, n] : counts_) {
      status.topics.push_back(topic);
      status.counts.push_back(n);
    }
    pub.publish(status);
  }

 private:
  std::map<std::string, std::uint32_t> counts_;
};

}  // namespace pds::rosio
