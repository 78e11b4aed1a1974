// How far a bench case's hidden effect moves its records, against how far the analysed model is from
// them without it (issue 15, section 1): an effect that moves a record much less than the model-form
// error does cannot be told from that error by any view, so the bench's table reports the ratio.
// Both are the diagnosis' own cost (its channels, weights and scales: diagnosisCompareOptions()):
//   footprint = the record with the effect against the same drop without it (same seed, same noise),
//   mismatch  = the model as given, in the segmented view (the default diagnosis'), against the drop
//               without the effect.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "foreign_bench.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds_foreign {

struct DropFootprint {
  std::string case_id, trim;
  double footprint = 0.0, mismatch = 0.0;
  double ratio() const { return footprint / mismatch; }
  double settled_with_deg = 0.0, settled_without_deg = 0.0;  // canopy alpha
  bool in_band = false;  // the drop with the effect settles in the trim band the manifest asks of it
};

// The case's drops flown with its effects into work/with/ID and without them (same seeds, same
// noise) into work/without/ID.
struct CaseTwins {
  std::filesystem::path with_dir, without_dir;
  std::vector<GeneratedDrop> with, without;
};
CaseTwins generateTwins(const Bench& bench, const BenchCase& c, const std::filesystem::path& work);

// Flies the case's drops with and without its effects (generateTwins) and measures each. Throws
// std::runtime_error when the model as given diverges on a drop.
std::vector<DropFootprint> caseFootprint(const Bench& bench, const BenchCase& c, const pds::dynamics::Scenario& base,
                                         const std::filesystem::path& work);

}  // namespace pds_foreign
