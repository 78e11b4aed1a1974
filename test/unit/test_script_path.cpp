// The tools find their helper scripts at run time: beside the running executable, or in
// $PDS_SCRIPTS_DIR when that is set (src/pds_common/script_path.hpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "pds_common/script_path.hpp"

namespace fs = std::filesystem;

TEST(ScriptPath, BesideTheExecutableUnlessTheVariableIsSet) {
  unsetenv("PDS_SCRIPTS_DIR");
  const fs::path beside = pds::helperScript("plot_comparison.py");
  EXPECT_EQ(beside, fs::read_symlink("/proc/self/exe").parent_path() / "plot_comparison.py");
  // This test runs from the devel space, where the build links the scripts beside the executables.
  EXPECT_TRUE(fs::exists(beside)) << beside;
  setenv("PDS_SCRIPTS_DIR", "/opt/elsewhere", 1);
  EXPECT_EQ(pds::helperScript("plot_fit.py"), fs::path("/opt/elsewhere/plot_fit.py"));
  setenv("PDS_SCRIPTS_DIR", "", 1);  // empty: as unset
  EXPECT_EQ(pds::helperScript("plot_fit.py"), beside.parent_path() / "plot_fit.py");
  unsetenv("PDS_SCRIPTS_DIR");
}
