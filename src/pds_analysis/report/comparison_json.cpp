// comparison.json: every number of a comparison run (declared in comparison_output.hpp). Channel
// metrics are in the channel's display unit (given as "unit"); times are the records' time_s
// (seconds since vehicle release); a flight's deployment start (its release_time_s) is given.
#include <cmath>

#include "pds_analysis/report/cost_text.hpp"
#include "pds_common/angles.hpp"
#include "pds_analysis/report/comparison_output.hpp"

namespace pds::analysis {

namespace {
using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json metricsJson(const FitMetrics& m, double display_per_si) {
  return {{"n", m.n},
          {"rmse", number(m.rmse * display_per_si)},
          {"bias", number(m.bias * display_per_si)},
          {"fit_percent", number(m.fit_percent)},
          {"theil_u", number(m.theil_u)},
          {"max_abs_error", number(m.max_abs_error * display_per_si)},
          {"max_error_t_s", number(m.max_error_t_s)}};
}

json channelJson(const ComparisonReport& r, const ChannelComparison& c, const CompareOptions& o) {
  const ChannelInfo& info = channelInfo(c.channel);
  json j = {{"label", info.label},
            {"unit", info.unit},
            {"weight", o.weight[index(c.channel)]},
            {"scale_si", o.scale[index(c.channel)]},
            {"nmse", number(c.nmse)},
            {"cost", number(c.cost)},
            {"n_used", c.all.n},
            {"model_missing", c.model_missing},
            {"excluded", {{"flight_missing", c.excluded.flight_missing},
                          {"wind_unreliable", c.excluded.wind_unreliable},
                          {"low_area", c.excluded.low_area}}},
            {"all", metricsJson(c.all, info.display_per_si)}};
  json stages = json::array();
  for (std::size_t b = 0; b < c.by_stage.size(); ++b) {
    json s = metricsJson(c.by_stage[b], info.display_per_si);
    s["stage"] = stageBucketLabel(static_cast<int>(b));
    stages.push_back(s);
  }
  j["by_stage"] = stages;
  json bins = json::array();
  const double width = r.alpha_bin_lo_rad.size() > 1 ? r.alpha_bin_lo_rad[1] - r.alpha_bin_lo_rad[0] : NAN;
  for (std::size_t k = 0; k < c.by_alpha_bin.size(); ++k) {
    json s = metricsJson(c.by_alpha_bin[k], info.display_per_si);
    s["alpha_lo_deg"] = number(r.alpha_bin_lo_rad[k] * kRadToDeg);
    s["alpha_hi_deg"] = number((r.alpha_bin_lo_rad[k] + width) * kRadToDeg);
    bins.push_back(s);
  }
  j["by_alpha_bin"] = bins;
  return j;
}

json differenceJson(const CoefficientDifference& d) {
  return {{"n_model", d.n_model},
          {"n_table", d.n_table},
          {"weighted_vs_model", number(d.weighted_vs_model)},
          {"mean_vs_model", number(d.mean_vs_model)},
          {"weighted_vs_table", number(d.weighted_vs_table)},
          {"mean_vs_table", number(d.mean_vs_table)},
          {"mean_flight", number(d.mean_flight)},
          {"mean_model", number(d.mean_model)},
          {"mean_table", number(d.mean_table)},
          {"mean_alpha_flight_deg", number(d.mean_alpha_flight_rad * kRadToDeg)},
          {"mean_alpha_model_deg", number(d.mean_alpha_model_rad * kRadToDeg)}};
}

json reportJson(const ComparisonReport& r, const CompareOptions& o) {
  json j = {{"label", r.model_label}, {"cost", number(r.residuals.cost)}, {"residual_count", r.residuals.r.size()}};
  json channels = json::object();
  for (const ChannelComparison& c : r.channels) channels[channelInfo(c.channel).name] = channelJson(r, c, o);
  j["channels"] = channels;
  json stages = json::array();
  for (std::size_t b = 0; b < r.bucket_cost.size(); ++b) {
    const double end = b + 1 < r.bucket_start_s.size() ? r.bucket_start_s[b + 1] : NAN;
    stages.push_back({{"stage", stageBucketLabel(static_cast<int>(b))},
                      {"start_s", number(r.bucket_start_s[b])},
                      {"end_s", number(end)},
                      {"cost", number(r.bucket_cost[b])}});
  }
  j["stages"] = stages;
  json windows = json::array();
  for (const ResidualWindow& w : r.worst_windows)
    windows.push_back({{"start_s", w.start_s},
                       {"end_s", w.end_s},
                       {"mean_weighted_sq", number(w.mean_weighted_sq)},
                       {"dominant_channel", channelInfo(w.dominant).name},
                       {"dominant_share", number(w.dominant_share)},
                       {"first_stage", stageBucketLabel(w.first_bucket)},
                       {"last_stage", stageBucketLabel(w.last_bucket)}});
  j["worst_windows"] = windows;
  json coeffs = json::array();
  for (const StageCoefficientView& v : r.coefficients)
    coeffs.push_back({{"stage", stageBucketLabel(v.bucket)},
                      {"start_s", v.start_s},
                      {"end_s", v.end_s},
                      {"early_end_s", v.early_end_s},
                      {"CL", differenceJson(v.CL)},
                      {"CD", differenceJson(v.CD)},
                      {"CL_early", differenceJson(v.CL_early)},
                      {"CD_early", differenceJson(v.CD_early)}});
  j["coefficients"] = coeffs;
  return j;
}

json windGapsJson(const replay::FlightReduction& r) {
  json gaps = json::array();
  for (const replay::WindGap& g : r.wind_gaps)
    gaps.push_back({{"start_s", g.start_s}, {"end_s", g.end_s}, {"samples", g.last - g.first + 1},
                    {"filled", g.held ? "held" : "interpolated"}});
  return gaps;
}

json optionsJson(const CompareOptions& o) {
  json w = json::object(), s = json::object();
  for (const ChannelInfo& i : channelInfos()) {
    w[i.name] = o.weight[index(i.id)];
    s[i.name] = o.scale[index(i.id)];
  }
  return {{"weights", w},
          {"scales_si", s},
          {"smoothing_window_s", o.smoothing_window_s},
          {"smoothing_order", o.smoothing_order},
          {"parafoil_pitch", replay::name(o.parafoil_pitch)},
          {"wind_gaps", replay::name(o.wind_gaps)},
          {"coefficient_min_area_m2", o.coefficient_min_area_m2},
          {"exclude_unreliable_wind", o.exclude_unreliable_wind},
          {"alpha_bin_deg", o.alpha_bin_deg},
          {"window_s", o.window_s},
          {"top_windows", o.top_windows},
          {"early_stage_s", o.early_stage_s}};
}
}  // namespace

nlohmann::json comparisonJson(const ComparisonRun& run) {
  json j = {{"format", "pds-comparison/1"},
            {"cost_definition", "trajectory cost = " + trajectoryCostText(run.options) + "; angles wrapped to +-180 deg" +
                                    (run.options.exclude_unreliable_wind ? "" : ". " + windRuleDifference(run.options))},
            {"model_source", run.model_source},
            {"overlays", run.overlays},
            {"command_line", run.command_line},
            {"options", optionsJson(run.options)}};
  std::vector<double> totals;
  json flights = json::array();
  for (const FlightComparison& f : run.flights) {
    json fj = {{"id", f.id},
               {"name", f.target.name},
               {"record", f.target.record.csv_path.string()},
               {"release_time_s", f.target.release_time_s},
               {"deployment_start_s", f.target.release_time_s},
               {"time_axis", kTimeAxisLabel},
               {"samples", f.target.t_rel_s.size()},
               {"scenario_notes", f.notes},
               {"reduction_notes", f.target.reduction.notes},
               {"missing_columns", f.target.reduction.missing_columns},
               {"wind_gaps", windGapsJson(f.target.reduction)},
               {"aligned_csv", alignedCsvName(f)},
               {"table_csv", f.table ? json(tableCsvName(f)) : json(nullptr)},
               {"summary", f.summary}};
    json starts = json::array();
    for (const auto& s : f.target.record.meta.stages) starts.push_back(s.start_s);
    fj["stage_starts_s"] = starts;
    json plots = json::array();
    for (const PlotSpec& p : plotSpecs(f))
      plots.push_back({{"file", p.file}, {"kind", p.kind}, {"channel", p.channel}, {"title", p.title},
                       {"x_label", p.x_label}, {"y_label", p.y_label}});
    fj["plots"] = plots;
    json models = json::array();
    for (std::size_t m = 0; m < f.reports.size(); ++m) {
      models.push_back(reportJson(f.reports[m], run.options));
      if (totals.size() <= m) totals.resize(m + 1, 0.0);
      totals[m] += f.reports[m].residuals.cost;
    }
    fj["models"] = models;
    flights.push_back(fj);
  }
  j["flights"] = flights;
  j["total_cost"] = totals;
  json ch = json::array();
  for (const ChannelInfo& i : channelInfos())
    ch.push_back({{"name", i.name}, {"label", i.label}, {"axis_label", axisLabel(i)}, {"unit", i.unit}, {"angle", i.angle}});
  j["channels"] = ch;
  return j;
}

}  // namespace pds::analysis
