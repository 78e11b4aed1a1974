// report.html (declared in comparison_output.hpp): one page, the PNGs beside it in plots/.
#include <cmath>
#include <sstream>

#include "pds_analysis/report/cost_text.hpp"
#include "pds_common/angles.hpp"
#include "pds_common/readable_number.hpp"
#include "pds_analysis/report/comparison_output.hpp"

namespace pds::analysis {

namespace {

std::string esc(const std::string& s) { return htmlEscape(s); }

std::string num(double v, int decimals) { return fixedText(v, decimals); }
std::string signedNum(double v, int decimals) { return fixedText(v, decimals, true); }
std::string cost(double v) { return significantText(v, 4); }

const char* kStyle = R"(<style>
body{font-family:sans-serif;max-width:1300px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em 0;font-size:0.9em}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}
th{background:#eee} td.l,th.l{text-align:left} th[colspan]{text-align:center;font-weight:normal}
.summary{background:#f4f7fb;border-left:4px solid #3a6ea5;padding:0.6em 1em}
.neg{color:#a00}.pos{color:#060}
img{max-width:100%;border:1px solid #ddd;margin:4px 0}
.plots{display:grid;grid-template-columns:repeat(auto-fill,minmax(600px,1fr));gap:8px}
.note{color:#555;font-size:0.9em}
.costs{background:#fbf8ee;border-left:4px solid #b08a2e;padding:0.4em 1em;margin:0.8em 0;font-size:0.92em}
</style>)";

void channelTable(std::ostream& h, const FlightComparison& f, const CompareOptions& o) {
  const bool two = f.reports.size() > 1;
  h << "<table><tr><th class=l>channel</th><th>unit</th><th>weight</th><th>n</th>";
  for (const auto& r : f.reports) {
    const std::string l = two ? "<br>" + esc(r.model_label) : "";
    h << "<th>RMSE" << l << "</th><th>fit %" << l << "</th><th>Theil U" << l << "</th><th>max |err| @ t" << l
      << "</th><th>bias" << l << "</th><th>channel cost" << l << "</th>";
  }
  h << "<th class=l>not compared</th></tr>\n";
  for (const ChannelInfo& i : channelInfos()) {
    const std::size_t c = index(i.id);
    const ChannelComparison& base = f.reports.front().channels[c];
    h << "<tr><td class=l>" << esc(i.label) << "</td><td>" << i.unit << "</td><td>" << num(o.weight[c], 1) << "</td><td>"
      << base.all.n << "</td>";
    for (const auto& r : f.reports) {
      const FitMetrics& m = r.channels[c].all;
      const int p = std::string(i.unit) == "-" ? 3 : 2;
      h << "<td>" << num(m.rmse * i.display_per_si, p) << "</td><td>" << num(m.fit_percent, 1) << "</td><td>"
        << num(m.theil_u, 3) << "</td><td>" << num(m.max_abs_error * i.display_per_si, p) << " @ "
        << num(m.max_error_t_s, 2) << " s</td><td>" << signedNum(m.bias * i.display_per_si, p) << "</td><td>"
        << cost(r.channels[c].cost) << "</td>";
    }
    std::string why;
    if (base.excluded.flight_missing) why += std::to_string(base.excluded.flight_missing) + " flight NaN ";
    if (base.excluded.wind_unreliable) why += std::to_string(base.excluded.wind_unreliable) + " wind unreliable ";
    if (base.excluded.low_area) why += std::to_string(base.excluded.low_area) + " S' too small ";
    if (base.model_missing) why += std::to_string(base.model_missing) + " model NaN";
    h << "<td class=l>" << why << "</td></tr>\n";
  }
  h << "</table>\n";
}

void stageTable(std::ostream& h, const FlightComparison& f, const CompareOptions& o) {
  std::vector<Channel> cols;
  for (const ChannelInfo& i : channelInfos())
    if (o.weight[index(i.id)] > 0.0) cols.push_back(i.id);
  for (const auto& r : f.reports) {
    if (f.reports.size() > 1) h << "<p><b>" << esc(r.model_label) << "</b></p>";
    h << "<table><tr><th class=l rowspan=2>stage</th><th rowspan=2>from [s]</th><th rowspan=2>stage cost</th>";
    for (Channel c : cols) h << "<th colspan=2>" << esc(channelInfo(c).label) << "</th>";
    h << "</tr>\n<tr>";
    for (Channel c : cols) h << "<th>RMSE [" << channelInfo(c).unit << "]</th><th>fit %</th>";
    h << "</tr>\n";
    for (std::size_t b = 0; b < r.bucket_cost.size(); ++b) {
      h << "<tr><td class=l>" << stageBucketLabel(static_cast<int>(b)) << "</td><td>" << num(r.bucket_start_s[b], 2)
        << "</td><td>" << cost(r.bucket_cost[b]) << "</td>";
      for (Channel c : cols) {
        const FitMetrics& m = r.channels[index(c)].by_stage[b];
        h << "<td>" << num(m.rmse * channelInfo(c).display_per_si, 3) << "</td><td>" << num(m.fit_percent, 1) << "</td>";
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
}

std::string diffCell(double v) {
  if (!std::isfinite(v)) return "<td>&ndash;</td>";
  return std::string("<td class=") + (v < 0 ? "neg" : "pos") + ">" + signedNum(v, 3) + "</td>";
}

void coefficientTable(std::ostream& h, const ComparisonReport& r) {
  h << "<table><tr><th class=l>stage</th><th>window</th><th>mean &alpha; flight / model [deg]</th>"
       "<th>C_L flight</th><th>C_L &minus; model</th><th>C_L &minus; table</th>"
       "<th>C_D flight</th><th>C_D &minus; model</th><th>C_D &minus; table</th></tr>\n";
  for (const StageCoefficientView& v : r.coefficients)
    for (bool early : {false, true}) {
      const CoefficientDifference& L = early ? v.CL_early : v.CL;
      const CoefficientDifference& D = early ? v.CD_early : v.CD;
      h << "<tr><td class=l>" << stageBucketLabel(v.bucket) << "</td><td>"
        << (early ? "first " + num(v.early_end_s - v.start_s, 1) + " s" : std::string("whole")) << "</td><td>"
        << num(L.mean_alpha_flight_rad * kRadToDeg, 1) << " / " << num(L.mean_alpha_model_rad * kRadToDeg, 1)
        << "</td><td>" << num(L.mean_flight, 3) << "</td>" << diffCell(L.weighted_vs_model) << diffCell(L.weighted_vs_table)
        << "<td>" << num(D.mean_flight, 3) << "</td>" << diffCell(D.weighted_vs_model) << diffCell(D.weighted_vs_table)
        << "</tr>\n";
    }
  h << "</table>\n";
}

void windowTable(std::ostream& h, const ComparisonReport& r) {
  h << "<table><tr><th>from [s]</th><th>to [s]</th><th>mean weighted r&sup2;</th><th class=l>mostly</th><th>share</th>"
       "<th class=l>stages</th></tr>\n";
  for (const ResidualWindow& w : r.worst_windows)
    h << "<tr><td>" << num(w.start_s, 2) << "</td><td>" << num(w.end_s, 2) << "</td><td>" << cost(w.mean_weighted_sq)
      << "</td><td class=l>" << esc(channelInfo(w.dominant).label) << "</td><td>" << num(100.0 * w.dominant_share, 0)
      << " %</td><td class=l>" << stageBucketLabel(w.first_bucket)
      << (w.last_bucket != w.first_bucket ? " to " + stageBucketLabel(w.last_bucket) : "") << "</td></tr>\n";
  h << "</table>\n";
}

void alphaTable(std::ostream& h, const ComparisonReport& r, const CompareOptions& o) {
  if (r.alpha_bin_lo_rad.empty()) return;
  const double width = o.alpha_bin_deg;
  h << "<table><tr><th>parafoil &alpha; [deg]</th><th>n</th>";
  const Channel cols[] = {Channel::kTrueParafoilPitch, Channel::kVz, Channel::kVh, Channel::kCL, Channel::kCD};
  for (Channel c : cols) h << "<th>" << esc(channelInfo(c).label) << "<br>RMSE [" << channelInfo(c).unit << "]</th>";
  h << "</tr>\n";
  for (std::size_t k = 0; k < r.alpha_bin_lo_rad.size(); ++k) {
    const double lo = r.alpha_bin_lo_rad[k] * kRadToDeg;
    h << "<tr><td>" << num(lo, 0) << " to " << num(lo + width, 0) << "</td><td>"
      << r.channels[index(Channel::kVz)].by_alpha_bin[k].n << "</td>";
    for (Channel c : cols)
      h << "<td>" << num(r.channels[index(c)].by_alpha_bin[k].rmse * channelInfo(c).display_per_si, 3) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
}
}  // namespace

std::string comparisonTitle(const ComparisonRun& run) {
  return run.overlays.empty() ? "model against flight" : "model against flight, before and after " + run.overlays.front();
}

// What every cost on the page counts, and the total of each model over the flights.
void costDefinitions(std::ostream& h, const ComparisonRun& run) {
  h << "<div class=costs><b>What the costs count.</b><ul><li><b>Trajectory cost</b> (of a flight, in each summary): "
    << esc(trajectoryCostText(run.options)) << ". " << esc(windRuleDifference(run.options))
    << "</li><li><b>Channel cost</b>: one channel's term of it (weight &times; that mean); a flight's channel costs add "
       "up to its trajectory cost.</li><li><b>Stage cost</b>: the same formula over one stage's samples alone (means, so "
       "the stage costs do not add up to the flight's cost).</li><li><b>Mean weighted r&sup2;</b> of a window: the mean "
       "over its samples of each sample's share of the trajectory cost (over the whole flight this mean is the "
       "trajectory cost).</li></ul>";
  if (!run.flights.empty()) {
    const std::size_t models = run.flights.front().reports.size();
    h << "Trajectory cost summed over the " << run.flights.size() << " flight(s):";
    for (std::size_t m = 0; m < models; ++m) {
      double total = 0.0;
      for (const FlightComparison& f : run.flights) total += f.reports[m].residuals.cost;
      h << (m ? "; " : " ") << esc(run.flights.front().reports[m].model_label) << " <b>" << cost(total) << "</b>";
    }
    h << ".";
  }
  h << "</div>\n";
}

std::string comparisonHtml(const ComparisonRun& run) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>pds_compare: " << esc(comparisonTitle(run))
    << "</title>" << kStyle << "</head><body>\n<h1>Model against flight</h1>\n<p class=note>Model: "
    << esc(run.model_source);
  for (const auto& o : run.overlays) h << " + overlay " << esc(o);
  h << "<br>Command: <code>" << esc(run.command_line) << "</code><br>Residual = model &minus; flight; fit % = 100 (1 "
       "&minus; ||y &minus; &ycirc;|| / ||y &minus; mean y||) (MATLAB <code>compare</code>); times are the records' "
       "<code>time_s</code>, seconds since vehicle release (as in bags and sim time). All numbers are in comparison.json; <a href=\"" << esc(run.index_link)
    << "\">every page of this run</a>.</p>\n";
  costDefinitions(h, run);
  for (const FlightComparison& f : run.flights) {
    h << "<h2>" << esc(f.target.name) << "</h2>\n<p class=note>Deployment start (stage 1 begins): t = "
      << num(f.target.release_time_s, 2) << " s since vehicle release.</p>\n<p class=summary>" << esc(f.summary)
      << "</p>\n";
    if (!f.notes.empty() || !f.target.reduction.notes.empty()) {
      h << "<ul class=note>";
      for (const auto& n : f.notes) h << "<li>" << esc(n) << "</li>";
      for (const auto& n : f.target.reduction.notes) h << "<li>reduction: " << esc(n) << "</li>";
      h << "</ul>\n";
    }
    h << "<h3>Per channel</h3>\n";
    channelTable(h, f, run.options);
    h << "<h3>Per stage</h3>\n";
    stageTable(h, f, run.options);
    for (const auto& r : f.reports) {
      const std::string l = f.reports.size() > 1 ? " (" + esc(r.model_label) + ")" : "";
      h << "<h3>Coefficient view" << l << "</h3>\n<p class=note>Flight minus model, q S'-weighted means. "
           "&ldquo;model&rdquo;: the coefficient reduced from the simulated drop at the same time (the same reduction, "
           "so its errors cancel; meaningful where the model flies the flight's alpha); &ldquo;table&rdquo;: the "
           "model's aero table at the flight's reduced alpha.</p>\n";
      coefficientTable(h, r);
      h << "<h3>Largest residuals" << l << "</h3>\n";
      windowTable(h, r);
      h << "<h3>Per parafoil-alpha bin" << l << "</h3>\n";
      alphaTable(h, r, run.options);
    }
    h << "<h3>Plots</h3>\n<div class=plots>\n";
    for (const PlotSpec& p : plotSpecs(f))
      h << "<div><img src=\"" << esc(p.file) << "\" alt=\"" << esc(p.title) << "\"></div>\n";
    h << "</div>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace pds::analysis
