#include "pds_ros/node_main_ros.hpp"

#include <ros/ros.h>

#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/whole_line.hpp"
#include "pds_ros/params_ros.hpp"

namespace pds::rosio {

namespace {
int fail(const char* node_name, const char* what, int code) {
  // Both to rosout and to stderr: a node that exits at start may not have reached rosout.
  ROS_FATAL("%s: error: %s", node_name, what);
  errorLine(std::string(node_name) + ": error: " + what);
  return code;
}
}  // namespace

int runNode(const char* node_name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ParameterError& e) {
    return fail(node_name, e.what(), 2);
  } catch (const InputError& e) {
    return fail(node_name, e.what(), 2);
  } catch (const std::exception& e) {
    return fail(node_name, errorText(e).c_str(), 1);
  }
}

}  // namespace pds::rosio
