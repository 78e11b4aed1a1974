// A message line on a file descriptor in one write(2), so that a line from one process is never
// split by another's: under roslaunch every node with output="screen" shares roslaunch's stdout
// and stderr, and a line made of several stream insertions interleaves with the others' lines.
#pragma once

#include <string>

namespace pds {

// Writes `line` and a newline to `fd` in one write where the kernel allows (short writes, e.g. to a
// full pipe, are completed by further writes); errors are ignored, as for any message on stderr.
void writeWholeLine(int fd, const std::string& line);

// writeWholeLine on stderr.
void errorLine(const std::string& line);

}  // namespace pds
