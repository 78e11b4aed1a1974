#include "bench_footprint.hpp"

#include <stdexcept>

#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds_foreign {

std::vector<DropFootprint> caseFootprint(const Bench& bench, const BenchCase& c, const pds::dynamics::Scenario& base,
                                         const std::filesystem::path& work) {
  namespace an = pds::analysis;
  an::DiagnosisOptions opt;
  opt.domain = an::DiagnosisDomain::kSegmented;
  BenchCase twin = c;
  twin.effects.clear();
  const auto with_dir = work / "with" / c.id, without_dir = work / "without" / c.id;
  std::filesystem::create_directories(with_dir);
  std::filesystem::create_directories(without_dir);
  const auto with = generateCase(bench, c, with_dir);
  const auto without = generateCase(bench, twin, without_dir);
  std::vector<DropFootprint> out;
  for (std::size_t k = 0; k < with.size(); ++k) {
    DropFootprint f{c.id, c.drops[k].trim};
    pds::replay::DropRecord plain = pds::replay::readDropRecord(without_dir / without[k].name);
    const an::FlightTarget target = an::prepareFlight(plain, opt.compare);
    const pds::replay::DropRecord effect = pds::replay::readDropRecord(with_dir / with[k].name);
    f.footprint = an::weightedResiduals(target, an::modelTrackFromRecord(effect, target, opt.compare), opt.compare).cost;
    const auto seen = an::inSegmentedView({an::prepareDiagnosisFlight(base, std::move(plain), opt.compare)}, opt);
    f.mismatch = seen.front().cost_before;
    f.settled_with_deg = with[k].settled_alpha_deg;
    f.settled_without_deg = without[k].settled_alpha_deg;
    f.in_band = inTrimBand(c.drops[k].trim, with[k].settled_alpha_deg);
    out.push_back(f);
  }
  return out;
}

}  // namespace pds_foreign
