// A clean end of a launch: roslaunch ends a launch only when a `required` node exits, and then
// prints a red "REQUIRED process [...] has died!" as for a crash. A node that has finished its
// run well asks the roslaunch that started it to shut down instead, as a Ctrl-C would: roslaunch
// stops every node (this one too, which stays up until then) and exits 0 without a death report.
// A node that dies or fails still ends a required launch the usual, red, way.
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>

namespace pds::rosio {

// The nearest ancestor process that is roslaunch (its command line runs a program named
// roslaunch), if any.
std::optional<pid_t> roslaunchAncestor();

// Sends SIGINT to that roslaunch; false (with why) when there is none or the signal fails.
bool endLaunch(std::string& why);

}  // namespace pds::rosio
