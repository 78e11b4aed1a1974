// What every node's main() does around its node class: run it, and turn any error into one clear
// line and an exit code (2: bad parameter or input, 1: anything else). Never a crash.
#pragma once

#include <functional>

namespace pds::rosio {

int runNode(const char* node_name, const std::function<int()>& body);

}  // namespace pds::rosio
