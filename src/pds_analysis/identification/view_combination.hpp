// One verdict from two views of the same flights (issue 15, section 3: "runs the views that apply
// and combines them"): each candidate's held-out gain in the deciding view (segmented) and in the
// second one (the free flight) combined (combinedHeldOut), judged against the same statistic on the
// null pairs of a calibration that measured both views. Two views that agree are strong evidence; a
// gain that one view alone shows counts half.
#pragma once

#include <vector>

#include "pds_analysis/identification/diagnosis.hpp"

namespace pds::analysis {

// Whether a run with these options combines its views: a witness, and a calibration that measured
// the deciding domain and that witness on the same null pairs.
bool combinesViews(const DiagnosisOptions& options);

// The null distribution the verdict reads: the largest gain of any candidate per null pair, of the
// combined statistic when `combined`, else of the calibration's own domain.
const std::vector<double>& verdictNull(const NullCalibration& calibration, bool combined);

// The second view's options (a combined verdict's, or the uncalibrated witness of round 1): its
// domain, uncalibrated, no witness, its leader not located (only the deciding view's is reported),
// progress lines prefixed with the view's name.
DiagnosisOptions secondViewOptions(const DiagnosisOptions& options);

// `first` re-scored with `second`'s held-out gains (matched by candidate label; a candidate the
// second view did not judge, or failed on, counts 0 there), its probabilities and significance from
// the calibration's combined null, ranked again. Requires combinesViews(options).
void combineViews(DiagnosisResult& first, const DiagnosisResult& second, const DiagnosisOptions& options);

}  // namespace pds::analysis
