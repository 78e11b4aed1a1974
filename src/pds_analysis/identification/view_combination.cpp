#include "pds_analysis/identification/view_combination.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace pds::analysis {

bool combinesViews(const DiagnosisOptions& o) {
  return o.witness && o.calibration && o.calibration->second_view && *o.calibration->second_view == *o.witness &&
         o.calibration->domain == o.domain;
}

const std::vector<double>& verdictNull(const NullCalibration& c, bool combined) {
  return combined ? c.largest_combined_held_out_pct : c.largest_held_out_pct;
}

DiagnosisOptions secondViewOptions(const DiagnosisOptions& o) {
  DiagnosisOptions w = o;
  w.domain = *o.witness;
  w.witness.reset();
  w.calibration.reset();
  w.locate_leader = false;
  if (o.progress) {
    const std::string view = std::string(domainName(w.domain)) + " view: ";
    w.progress = [view, p = o.progress](const std::string& line) { p(view + line); };
  }
  return w;
}

void combineViews(DiagnosisResult& first, const DiagnosisResult& second, const DiagnosisOptions& o) {
  if (!combinesViews(o)) throw std::invalid_argument("combineViews: the options do not combine views");
  const NullCalibration& cal = *o.calibration;
  std::map<std::string, double> seen;
  for (const CandidateVerdict& v : second.ranking)
    if (!v.failed) seen[v.candidate.label] = v.held_out_reduction_pct;
  for (CandidateVerdict& v : first.ranking) {
    const auto s = seen.find(v.candidate.label);
    v.second_view_held_out_pct = s == seen.end() ? NAN : s->second;
    if (v.failed) continue;
    v.combined_held_out_pct = combinedHeldOut(v.held_out_reduction_pct, v.second_view_held_out_pct);
    v.score = v.combined_held_out_pct - o.parameter_penalty_pct * static_cast<double>(v.candidate.fitted.size());
    const auto own = cal.combined_held_out_pct.find(v.candidate.label);
    v.null_probability = own == cal.combined_held_out_pct.end() ? NAN : predictiveExceedance(own->second, v.combined_held_out_pct);
    v.null_probability_any = predictiveExceedance(cal.largest_combined_held_out_pct, v.combined_held_out_pct);
    v.significant = v.null_probability_any <= o.false_alarm_rate;
  }
  rankCandidates(first.ranking);
  first.combined_with = second.domain;
  first.second_view_cost_before = second.cost_before;
  first.simulations += second.simulations;
}

}  // namespace pds::analysis
