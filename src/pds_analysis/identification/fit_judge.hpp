// pds_fit --judge: the effects of a bounds file judged by the diagnosis' own judge
// (candidate_judge.hpp), so a fitted effect gets the same held-out test a diagnosis gives it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/diagnosis.hpp"

namespace pds::analysis {

// Each of `bounds.effects` judged in the trajectory view with the table refitted (pds_diagnose
// --domain trajectory --refit-aero): fitted with the bounds' table entries on all flights but one,
// scored on the one left out, against the table refitted alone; the verdict's fixed thresholds (no
// calibration is made for this view). The fit's comparison and lm options are the judge's.
DiagnosisResult judgeFittedEffects(const dynamics::Scenario& base, const std::vector<FitFlight>& flights,
                                   const FitBounds& bounds, const AeroFitOptions& fit,
                                   const std::function<void(const std::string&)>& progress = {});

}  // namespace pds::analysis
