// Model against measurement, the slow path: every number of the comparison report. Where the
// model fails: fit per channel, per stage and per parafoil-alpha bin, the time windows with the
// largest weighted residuals, and the coefficient view (the study's way of finding its stage-1 lift
// and stage-2 drag problems: C_L and C_D reduced from the flight against the model's, per stage).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pds_aero/confluence_moment.hpp"
#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/comparison/fit_metrics.hpp"

namespace pds::analysis {

// Stage buckets: 0 = before stage 1 ("pre-deployment"), k = stage k (1-based).
inline int stageBucket(int stage_index) { return stage_index + 1; }
std::string stageBucketLabel(int bucket);

struct ChannelComparison {
  Channel channel;
  FitMetrics all;                   // SI units
  std::vector<FitMetrics> by_stage;  // per stage bucket
  std::vector<FitMetrics> by_alpha_bin;
  ExclusionCounts excluded;         // flight samples not compared, by reason
  std::size_t model_missing = 0;    // usable flight samples where the model has no value
  double nmse = 0.0;                // mean (r / scale)^2
  double cost = 0.0;                // weight * nmse
};

struct ResidualWindow {
  double start_s = 0.0, end_s = 0.0;  // record time (s since vehicle release)
  double mean_weighted_sq = 0.0;      // mean over the window of sum_c w_c (r_c / scale_c)^2
  Channel dominant;                   // the channel contributing most
  double dominant_share = 0.0;        // its share of the window's score
  int first_bucket = 0, last_bucket = 0;
};

// Flight minus model of one coefficient over a set of samples. "model" is the coefficient reduced
// from the simulated drop at the same time since deployment start (same reduction, so its errors cancel);
// "table" is the model's aero table at the flight's reduced parafoil alpha. Weighted means weigh each
// sample by the flight's q S' (the force the coefficient makes), so that the first instants of a
// stage, where S' is small and force / (q S') is mostly noise, count little.
struct CoefficientDifference {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t n_model = 0, n_table = 0;
  double weighted_vs_model = kNaN, mean_vs_model = kNaN;
  double weighted_vs_table = kNaN, mean_vs_table = kNaN;
  double mean_flight = kNaN, mean_model = kNaN, mean_table = kNaN;
  double mean_alpha_flight_rad = kNaN, mean_alpha_model_rad = kNaN;
};

struct StageCoefficientView {
  int bucket = 0;
  double start_s = 0.0, end_s = 0.0;        // record time (s since vehicle release)
  double early_end_s = 0.0;                 // start + early_stage_s, clipped to the stage
  CoefficientDifference CL, CD;             // the whole stage
  CoefficientDifference CL_early, CD_early; // its first early_stage_s
};

struct ComparisonReport {
  std::string flight_name, model_label;
  WeightedResiduals residuals;
  std::vector<ChannelComparison> channels;  // indexed by Channel
  std::vector<double> bucket_start_s;       // record time (s since vehicle release), per stage bucket
  std::vector<double> bucket_cost;          // sum_c w_c mean_{t in bucket} (r / scale)^2
  std::vector<double> alpha_bin_lo_rad;     // lower edges; each bin is alpha_bin_deg wide
  std::vector<ResidualWindow> worst_windows;
  std::vector<StageCoefficientView> coefficients;  // stages 1..N
  // Per flight sample: the table at the flight's alpha, and the flight's Cm_conf from its C_L, C_D
  // with the table's C_M (the flight cannot measure C_M).
  std::vector<double> table_CL, table_CD, table_cm_conf, flight_cm_conf;
  bool has_table = false;
};

// `table` may be null (a model given as a record): the table columns are then NaN.
ComparisonReport compareInDetail(const FlightTarget& target, const ModelTrack& model, const aero::AeroTable* table,
                                 const aero::CanopyGeometry& geometry, const CompareOptions& o);

// Plain-language paragraph: the worst channel, the worst stage, the worst windows and the stage where
// C_L / C_D deviate most and in which direction. With `after`, also how an overlay changed the cost.
std::string plainSummary(const ComparisonReport& before, const ComparisonReport* after = nullptr);

}  // namespace pds::analysis
