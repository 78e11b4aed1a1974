// pds_bag_to_record: the drop a bag holds as a drop record (see bag_conversion_ros.hpp). Needs no
// ROS master.
#include "pds_replay/bag_conversion_ros.hpp"

int main(int argc, char** argv) { return pds::rosio::bagToRecordMain(argc, argv); }
