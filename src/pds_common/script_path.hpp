// Where the tools find their helper scripts (scripts/plot_*.py) at run time, so a moved or
// installed build finds them: $PDS_SCRIPTS_DIR when set, else the directory of the running
// executable. The build puts links to scripts/ beside the tools in the devel space
// (devel/lib/pds/) and install() copies the scripts there in the install space (lib/pds/).
#pragma once

#include <filesystem>
#include <string>

namespace pds {

// The path of helper script `name` (not checked: a missing script fails where it is run, named).
std::filesystem::path helperScript(const std::string& name);

}  // namespace pds
