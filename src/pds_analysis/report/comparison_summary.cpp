// The plain-language summary of a comparison report (declared in comparison_report.hpp).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "pds_analysis/report/comparison_report.hpp"
#include "pds_common/readable_number.hpp"

namespace pds::analysis {

namespace {
std::string num(double v, int decimals) { return fixedText(v, decimals); }
std::string cost(double v) { return significantText(v, 4); }

std::string display(Channel c, double si, int prec) {
  const ChannelInfo& i = channelInfo(c);
  return num(si * i.display_per_si, prec) + (std::string(i.unit) == "-" ? "" : std::string(" ") + i.unit);
}

struct Deviation {
  bool found = false;
  double diff = 0.0;
  bool vs_table = false;
  bool early = false;
  int bucket = 0;
  double table_diff = NAN;
};

// Below this a coefficient difference is not worth a sentence.
constexpr double kNotableCoefficientDifference = 0.05;

// The stage (whole or its first seconds) where a coefficient departs most from the model in one
// direction (sign -1: flight below, +1: flight above).
Deviation largestDeviation(const ComparisonReport& r, bool lift, int sign) {
  Deviation best;
  for (const StageCoefficientView& v : r.coefficients)
    for (bool early : {false, true}) {
      const CoefficientDifference& d = lift ? (early ? v.CL_early : v.CL) : (early ? v.CD_early : v.CD);
      const bool table = d.n_model == 0;
      const double x = table ? d.weighted_vs_table : d.weighted_vs_model;
      if (!std::isfinite(x) || x * sign < kNotableCoefficientDifference) continue;
      if (best.found && std::abs(x) <= std::abs(best.diff)) continue;
      best = {true, x, table, early, v.bucket, d.weighted_vs_table};
    }
  return best;
}

std::string describe(const ComparisonReport& r, const Deviation& d) {
  if (!d.found) return "";
  const StageCoefficientView& v = r.coefficients[static_cast<std::size_t>(d.bucket - 1)];
  std::string where = stageBucketLabel(d.bucket);
  if (d.early) where = "the first " + num(v.early_end_s - v.start_s, 1) + " s of " + where;
  std::string s = num(std::abs(d.diff), 3) + (d.diff < 0 ? " below " : " above ") +
                  (d.vs_table ? "the table's" : "the model's") + " in " + where;
  if (!d.vs_table && std::isfinite(d.table_diff))
    s += " (" + fixedText(d.table_diff, 3, true) + " against the table at the flight's alpha)";
  return s;
}

// "the flight's C_L is 0.26 below the model's in stage 1 and 0.19 above ... in stage 2"
std::string coefficientSentence(const ComparisonReport& r, bool lift) {
  const Deviation lo = largestDeviation(r, lift, -1), hi = largestDeviation(r, lift, +1);
  if (!lo.found && !hi.found) return "";
  std::vector<const Deviation*> order;
  for (const Deviation* d : {&lo, &hi})
    if (d->found) order.push_back(d);
  if (order.size() == 2 && std::abs(hi.diff) > std::abs(lo.diff)) std::swap(order[0], order[1]);
  std::string s = std::string("the flight's ") + (lift ? "C_L" : "C_D") + " is " + describe(r, *order[0]);
  if (order.size() == 2) s += " and " + describe(r, *order[1]);
  return s;
}
}  // namespace

std::string plainSummary(const ComparisonReport& r, const ComparisonReport* after) {
  std::string s = r.flight_name + " against " + r.model_label + ": trajectory cost " + cost(r.residuals.cost) + ".";
  // Worst channel: the largest share of the cost.
  const ChannelComparison* worst = nullptr;
  for (const ChannelComparison& c : r.channels)
    if (c.cost > 0.0 && (!worst || c.cost > worst->cost)) worst = &c;
  if (worst) {
    const ChannelInfo& i = channelInfo(worst->channel);
    s += " The model is worst in " + std::string(i.label) + " (" + num(100.0 * worst->cost / r.residuals.cost, 0) +
         " % of the cost; RMSE " + display(worst->channel, worst->all.rmse, 2) + ", fit " +
         num(worst->all.fit_percent, 1) + " %, largest error " + display(worst->channel, worst->all.max_abs_error, 2) +
         " at t = " + num(worst->all.max_error_t_s, 2) + " s since vehicle release).";
  }
  std::size_t wb = 0;
  for (std::size_t b = 1; b < r.bucket_cost.size(); ++b)
    if (r.bucket_cost[b] > r.bucket_cost[wb]) wb = b;
  if (!r.bucket_cost.empty() && r.bucket_cost[wb] > 0.0) {
    const double end = wb + 1 < r.bucket_start_s.size() ? r.bucket_start_s[wb + 1] : NAN;
    s += " The worst stage is " + stageBucketLabel(static_cast<int>(wb)) + " (" + num(r.bucket_start_s[wb], 1) + "-" +
         (std::isfinite(end) ? num(end, 1) : std::string("end")) + " s), where the cost's formula over that stage's samples gives " +
         cost(r.bucket_cost[wb]) + ".";
  }
  if (!r.worst_windows.empty()) {
    const ResidualWindow& w = r.worst_windows.front();
    s += " The largest residuals fall in " + num(w.start_s, 1) + "-" + num(w.end_s, 1) + " s (" +
         num(100.0 * w.dominant_share, 0) + " % from " + channelInfo(w.dominant).label + ").";
  }
  const std::string lift = coefficientSentence(r, true);
  const std::string drag = coefficientSentence(r, false);
  if (!lift.empty() || !drag.empty()) {
    s += " In the coefficient view (q S'-weighted means, flight minus model), ";
    s += lift;
    if (!lift.empty() && !drag.empty()) s += "; ";
    s += drag + ".";
  }
  if (after) {
    s += " With " + after->model_label + " the cost goes from " + cost(r.residuals.cost) + " to " +
         cost(after->residuals.cost) + " (" + (after->residuals.cost <= r.residuals.cost ? "better" : "worse") + ")";
    std::size_t best = 0;
    double best_change = 0.0;
    for (std::size_t b = 0; b < r.bucket_cost.size() && b < after->bucket_cost.size(); ++b)
      if (std::abs(after->bucket_cost[b] - r.bucket_cost[b]) > std::abs(best_change))
        best_change = after->bucket_cost[b] - r.bucket_cost[b], best = b;
    if (best_change != 0.0)
      s += "; the largest change is in " + stageBucketLabel(static_cast<int>(best)) + " (" + cost(r.bucket_cost[best]) +
           " to " + cost(after->bucket_cost[best]) + ")";
    s += ".";
  }
  return s;
}

}  // namespace pds::analysis
