#include "pds_analysis/identification/fit_judge.hpp"

#include <stdexcept>

#include "pds_analysis/identification/fit_problem.hpp"

namespace pds::analysis {

DiagnosisResult judgeFittedEffects(const dynamics::Scenario& base, const std::vector<FitFlight>& flights,
                                   const FitBounds& bounds, const AeroFitOptions& fit,
                                   const std::function<void(const std::string&)>& progress) {
  if (bounds.effects.empty()) throw std::invalid_argument("judgeFittedEffects: no effect to judge");
  DiagnosisOptions d;
  d.domain = DiagnosisDomain::kTrajectory;
  d.compare = fit.compare;
  d.refit_aero = true;
  d.refit_bounds = bounds;
  d.lm = fit.lm;
  d.threads = fit.lm.threads;
  if (progress) d.progress = [progress](const std::string& line) { progress("judge: " + line); };
  for (const FittedEffect& e : bounds.effects) d.candidates.push_back(candidateOf(e));
  std::vector<DiagnosisFlight> judged;
  for (const FitFlight& f : flights) judged.push_back(prepareDiagnosisFlight(base, f.target.record, d.compare));
  return diagnose(judged, d);
}

}  // namespace pds::analysis
