// rosbag's MessageInstance::instantiate with the message's bytes checked first: roscpp resizes an
// array to the count it reads before reading an element, so a damaged count in a bag would make
// it allocate gigabytes (replay::MessageLayout refuses it instead).
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/message_instance.h>

#include <boost/make_shared.hpp>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pds_common/input_error.hpp"
#include "pds_replay/message_layout.hpp"

namespace pds::rosio {

// Null when the message is not an M (as instantiate); throws pds::InputError naming the bag, the
// topic and the message's time when its bytes are not a whole M.
template <class M>
boost::shared_ptr<M> instantiateChecked(const rosbag::MessageInstance& mi, const std::filesystem::path& bag) {
  if (mi.getMD5Sum() != ros::message_traits::md5sum<M>()) return nullptr;
  static const replay::MessageLayout layout(ros::message_traits::datatype<M>(), ros::message_traits::definition<M>());
  std::vector<std::uint8_t> bytes(mi.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  mi.write(out);
  const std::string why =
      layout.whyNotAMessage(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  if (!why.empty())
    throw InputError(bag.string(), "topic " + mi.getTopic() + ", message at " + std::to_string(mi.getTime().toSec()) + " s",
                     std::string("damaged ") + ros::message_traits::datatype<M>() + " message: " + why);
  auto m = boost::make_shared<M>();
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, *m);
  return m;
}

}  // namespace pds::rosio
