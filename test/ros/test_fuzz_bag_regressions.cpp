// The kept inputs of the bag fuzz target (crashes found and fixed, and interesting inputs the
// fuzzer generated), fed to the same entry code as the target.
#include "fuzz/fuzz_regression_cases.hpp"

namespace pds::fuzz {
namespace {

TEST(FuzzRegressions, BagCasesAreReadOrCleanlyRefused) { replayRegressionCases("bag", runBag, 3); }

}  // namespace
}  // namespace pds::fuzz
