# Analysis core (ROS-free): the bridge between simulated and recorded drops, comparison, fitting
# and diagnosis. Links the dynamics and the record reader, never catkin.
find_package(nlohmann_json REQUIRED)
pds_core_library(pds_analysis)
target_link_libraries(pds_analysis PUBLIC pds_dynamics pds_replay nlohmann_json::nlohmann_json Threads::Threads)
