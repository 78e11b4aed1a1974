// Whether the other nodes of a drop are still there. A node killed with SIGKILL never unregisters
// from the master, and roscpp keeps retrying a dropped connection, so neither the master's lists
// nor a subscriber's publisher count tells that it has gone. Its XML-RPC port does: a roscpp node
// listens on it for its whole life, and once the process is gone the kernel refuses connections.
// A node that is there but stuck (stopped, deadlocked) still accepts them: callers pair this watch
// with a bound on how long they wait for an answer.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pds::rosio {

// Who went away ("node /pds/staging", "the ROS master at http://localhost:11311/") and how.
struct PeerLoss {
  std::string who;
  std::string why;
};

// A node this one depends on has gone or stopped answering; what() names it.
class PeerLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The nodes the master lists as publishing `topic` (a resolved name), this node excluded.
std::vector<std::string> publishersOf(const std::string& topic);

class PeerWatch {
 public:
  PeerWatch() = default;
  // `nodes`: resolved node names (e.g. /pds/staging); their XML-RPC servers are looked up at the
  // master now. Throws std::runtime_error naming a node the master does not know.
  explicit PeerWatch(const std::vector<std::string>& nodes);

  // The first watched node (or the master) found gone, e.g. {"node /pds/staging", "its process is
  // gone (its XML-RPC port localhost:41234 refuses connections)"}, or nothing while all are there.
  // Costs one local TCP connect per node: call it when an answer is late, or a few times a second.
  std::optional<PeerLoss> lost() const;
  const std::vector<std::string>& nodes() const { return names_; }
  bool empty() const { return peers_.empty(); }

 private:
  struct Endpoint {
    std::string name, host;
    std::uint32_t port = 0;
  };
  std::vector<Endpoint> peers_;
  std::vector<std::string> names_;
};

}  // namespace pds::rosio
