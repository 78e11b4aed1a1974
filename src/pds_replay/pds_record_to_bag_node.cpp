// pds_record_to_bag: a drop record as a bag (see bag_conversion_ros.hpp). Needs no ROS master.
#include "pds_replay/bag_conversion_ros.hpp"

int main(int argc, char** argv) { return pds::rosio::recordToBagMain(argc, argv); }
