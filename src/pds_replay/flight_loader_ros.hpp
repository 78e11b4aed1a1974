// The flights (and model drops) the batch tools take on their command lines: a drop record
// (NAME.csv + NAME.yaml, or the stem) or a bag (PATH.bag, read as the drop it holds, recordFromBag).
// ROS side because of rosbag; the tools need no ROS master for it.
#pragma once

#include <string>

#include "pds_replay/drop_record.hpp"

namespace pds::rosio {

// Appended to the tools' --flight help.
inline constexpr const char* kFlightOrBagHelp = " or a .bag (pds_record_to_bag's, or one deployment.launch recorded)";
inline constexpr const char* kBagNamespaceHelp =
    "topic namespace of the drop to read from each .bag (/flight, /pds); default: the only one the bag holds (a bag "
    "holding several, e.g. deployment.launch record:=true with a replayed flight, is refused)";

// Reads `path`: a .bag gives the drop under `bag_namespace` or, with it empty, the only drop the bag
// holds (a bag with several is refused, naming them and `namespace_option`), named by the bag's stem
// as a record is by its own name; anything else is a drop record. Throws pds::InputError naming the file.
replay::DropRecord loadFlight(const std::string& path, const std::string& bag_namespace = "",
                              const std::string& namespace_option = "--bag-namespace");

}  // namespace pds::rosio
