// The kept inputs of the drop-record and scenario fuzz targets (crashes found and fixed, and
// interesting inputs the fuzzers generated), fed to the same entry code as the targets.
#include "fuzz/fuzz_regression_cases.hpp"

namespace pds::fuzz {
namespace {

TEST(FuzzRegressions, DropRecordCasesAreReadOrCleanlyRefused) {
  replayRegressionCases("drop_record", runDropRecord, 4);
}

TEST(FuzzRegressions, ScenarioCasesAreLoadedOrCleanlyRefused) { replayRegressionCases("scenario", runScenario, 4); }

TEST(FuzzRegressions, TheValidFixedHalvesOfARecordAreRead) {
  // A one-part input is the CSV beside the fixed YAML: the fixed valid CSV must be accepted, or
  // every one-part input would be refused by the YAML and the CSV reader never reached.
  const std::string& csv = validDropRecordCsv();
  EXPECT_EQ(runDropRecord(reinterpret_cast<const std::uint8_t*>(csv.data()), csv.size()).outcome, Outcome::kAccepted);
}

}  // namespace
}  // namespace pds::fuzz
