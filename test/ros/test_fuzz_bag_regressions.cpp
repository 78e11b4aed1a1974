// The kept inputs of the bag fuzz target (crashes found and fixed, and interesting inputs the
// fuzzer generated), fed to the same entry code as the target.
#include "fuzz/fuzz_regression_cases.hpp"

namespace pds::fuzz {
namespace {

TEST(FuzzRegressions, BagCasesAreReadOrCleanlyRefused) {
  const ReplayTally tally = replayRegressionCases("bag", runBag, 3);
  // Both of the reader's ends are kept: bags it reads (plain, lz4, bz2) and bags it refuses.
  EXPECT_GE(tally.accepted, 3u);
  EXPECT_GE(tally.refused, 1u);
}

}  // namespace
}  // namespace pds::fuzz
