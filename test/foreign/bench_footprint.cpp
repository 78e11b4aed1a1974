#include "bench_footprint.hpp"

#include <stdexcept>

#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds_foreign {

CaseTwins generateTwins(const Bench& bench, const BenchCase& c, const std::filesystem::path& work) {
  CaseTwins t{work / "with" / c.id, work / "without" / c.id, {}, {}};
  BenchCase twin = c;
  twin.effects.clear();
  std::filesystem::create_directories(t.with_dir);
  std::filesystem::create_directories(t.without_dir);
  t.with = generateCase(bench, c, t.with_dir);
  t.without = generateCase(bench, twin, t.without_dir);
  return t;
}

std::vector<DropFootprint> caseFootprint(const Bench& bench, const BenchCase& c, const pds::dynamics::Scenario& base,
                                         const std::filesystem::path& work) {
  namespace an = pds::analysis;
  an::DiagnosisOptions opt;
  opt.domain = an::DiagnosisDomain::kSegmented;
  const CaseTwins t = generateTwins(bench, c, work);
  std::vector<DropFootprint> out;
  for (std::size_t k = 0; k < t.with.size(); ++k) {
    DropFootprint f{c.id, c.drops[k].trim};
    pds::replay::DropRecord plain = pds::replay::readDropRecord(t.without_dir / t.without[k].name);
    const an::FlightTarget target = an::prepareFlight(plain, opt.compare);
    const pds::replay::DropRecord effect = pds::replay::readDropRecord(t.with_dir / t.with[k].name);
    f.footprint = an::weightedResiduals(target, an::modelTrackFromRecord(effect, target, opt.compare), opt.compare).cost;
    const auto seen = an::inSegmentedView({an::prepareDiagnosisFlight(base, std::move(plain), opt.compare)}, opt);
    f.mismatch = seen.front().cost_before;
    f.settled_with_deg = t.with[k].settled_alpha_deg;
    f.settled_without_deg = t.without[k].settled_alpha_deg;
    f.in_band = inTrimBand(c.drops[k].trim, t.with[k].settled_alpha_deg);
    out.push_back(f);
  }
  return out;
}

}  // namespace pds_foreign
