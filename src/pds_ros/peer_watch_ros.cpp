#include "pds_ros/peer_watch_ros.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <ros/master.h>
#include <ros/network.h>
#include <ros/this_node.h>

#include <cerrno>
#include <fcntl.h>
#include <stdexcept>

namespace pds::rosio {

namespace {
// A local connect answers in microseconds; this bounds a remote host that drops packets.
constexpr int kConnectTimeout_ms = 500;

enum class Reach { kOpen, kRefused, kSilent };

Reach tryAddress(const addrinfo& a) {
  const int fd = ::socket(a.ai_family, a.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a.ai_protocol);
  if (fd < 0) return Reach::kSilent;
  Reach r = Reach::kSilent;
  if (::connect(fd, a.ai_addr, a.ai_addrlen) == 0) {
    r = Reach::kOpen;
  } else if (errno == ECONNREFUSED) {
    r = Reach::kRefused;
  } else if (errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, kConnectTimeout_ms) == 1) {
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      r = err == 0 ? Reach::kOpen : err == ECONNREFUSED ? Reach::kRefused : Reach::kSilent;
    }
  }
  ::close(fd);
  return r;
}

// Open if any address of the host accepts (localhost resolves to ::1 and 127.0.0.1, and a roscpp
// server listens on IPv4 only unless ROS_IPV6 is set); refused if every address refuses.
Reach probe(const std::string& host, std::uint32_t port) {
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return Reach::kSilent;
  bool all_refused = true;
  Reach r = Reach::kSilent;
  for (const addrinfo* a = found; a && r != Reach::kOpen; a = a->ai_next) {
    r = tryAddress(*a);
    all_refused = all_refused && r == Reach::kRefused;
  }
  ::freeaddrinfo(found);
  return r == Reach::kOpen ? Reach::kOpen : all_refused ? Reach::kRefused : Reach::kSilent;
}

std::string describe(Reach r, const std::string& host, std::uint32_t port) {
  const std::string where = host + ":" + std::to_string(port);
  return r == Reach::kRefused ? "its process is gone (its XML-RPC port " + where + " refuses connections)"
                              : "its XML-RPC port " + where + " does not answer";
}
}  // namespace

std::vector<std::string> publishersOf(const std::string& topic) {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  std::vector<std::string> nodes;
  if (!ros::master::execute("getSystemState", request, response, payload, false))
    throw std::runtime_error("the ROS master at " + ros::master::getURI() + " does not answer getSystemState");
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i) {
    if (static_cast<std::string>(publishers[i][0]) != topic) continue;
    for (int k = 0; k < publishers[i][1].size(); ++k) {
      const std::string node = publishers[i][1][k];
      if (node != ros::this_node::getName()) nodes.push_back(node);
    }
  }
  return nodes;
}

PeerWatch::PeerWatch(const std::vector<std::string>& nodes) : names_(nodes) {
  for (const std::string& name : nodes) {
    XmlRpc::XmlRpcValue request, response, payload;
    request[0] = ros::this_node::getName();
    request[1] = name;
    if (!ros::master::execute("lookupNode", request, response, payload, false))
      throw std::runtime_error("the ROS master at " + ros::master::getURI() + " does not know node " + name);
    Endpoint e;
    e.name = name;
    if (!ros::network::splitURI(static_cast<std::string>(payload), e.host, e.port))
      throw std::runtime_error("node " + name + " has the unusable XML-RPC URI '" +
                               static_cast<std::string>(payload) + "'");
    peers_.push_back(e);
  }
}

std::optional<PeerLoss> PeerWatch::lost() const {
  if (peers_.empty()) return std::nullopt;
  const Reach master = probe(ros::master::getHost(), ros::master::getPort());
  if (master != Reach::kOpen)
    return PeerLoss{"the ROS master at " + ros::master::getURI(), describe(master, ros::master::getHost(),
                                                                           ros::master::getPort())};
  for (const Endpoint& e : peers_) {
    const Reach r = probe(e.host, e.port);
    if (r != Reach::kOpen) return PeerLoss{"node " + e.name, describe(r, e.host, e.port)};
  }
  return std::nullopt;
}

}  // namespace pds::rosio
