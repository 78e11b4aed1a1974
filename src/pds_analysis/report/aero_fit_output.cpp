#include "pds_analysis/report/aero_fit_output.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "pds_analysis/report/cost_text.hpp"
#include "pds_analysis/report/diagnosis_output.hpp"
#include "pds_common/angles.hpp"
#include "pds_common/readable_number.hpp"
#include "pds_common/run_index.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/child_process.hpp"
#include "pds_common/staged_output.hpp"

namespace pds::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr double kCurveStep_deg = 0.5;
const char* const kPlots[] = {"CL", "CD", "CM", "Cm_conf"};

// The y axis label of each plot of kPlots (fit.json carries them to plot_fit.py).
std::string plotLabel(int k) {
  switch (k) {
    case 0: return axisLabel(channelInfo(Channel::kCL));
    case 1: return axisLabel(channelInfo(Channel::kCD));
    case 2: return aero::kCmLabel;
    default: return aero::kCmConfLabel;
  }
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Coefficients and costs: 4 significant digits; 0 where a value is 1e-9 of the table's unit.
std::string num(double v, int digits = 4) { return significantText(v, digits); }

std::vector<aero::Trim> trimsOf(const AeroFitRun& run, const aero::AeroTable& t) {
  return aero::findTrims(t, run.geometry, run.trim_lo_rad, run.trim_hi_rad);
}

json trimsJson(const std::vector<aero::Trim>& trims) {
  json a = json::array();
  for (const aero::Trim& t : trims)
    a.push_back({{"alpha_deg", t.alpha_rad * kRadToDeg}, {"slope_per_rad", t.slope_per_rad}, {"stable", t.stable()}});
  return a;
}

// d(curve value at alpha)/d(fitted entry k), for curve 0..3 = CL, CD, CM, Cm_conf.
double sensitivity(const AeroFitRun& run, const aero::TableEntry& e, int curve, double alpha_rad) {
  const double w = run.result.table.table(e.coefficient).weightOf(e.index, alpha_rad);
  if (curve < 3) return static_cast<int>(e.coefficient) == curve ? w : 0.0;
  // Cm_conf is linear in the three coefficients: its derivative is the unit response.
  aero::AeroCoefficients unit;
  if (e.coefficient == aero::Coefficient::kCL) unit.CL = 1.0;
  if (e.coefficient == aero::Coefficient::kCD) unit.CD = 1.0;
  if (e.coefficient == aero::Coefficient::kCM) unit.CM = 1.0;
  return w * (aero::cmConfluence(unit, alpha_rad, run.geometry) - aero::cmConfluence(aero::AeroCoefficients{}, alpha_rad, run.geometry));
}

double curveValue(const AeroFitRun& run, const aero::AeroTable& t, int curve, double a) {
  const aero::AeroCoefficients c = t.at(a);
  switch (curve) {
    case 0: return c.CL;
    case 1: return c.CD;
    case 2: return c.CM;
    default: return aero::cmConfluence(c, a, run.geometry);
  }
}
}  // namespace

void writeAeroFitCurves(const AeroFitRun& run, const fs::path& path) {
  const AeroFitResult& r = run.result;
  std::vector<aero::TableEntry> fitted;
  for (const std::string& n : r.fitted_names)
    for (const aero::TableEntry& e : r.table.entries())
      if (e.name == n) fitted.push_back(e);
  // The table entries lead the covariance (effect parameters, if any, follow them).
  const bool have_cov = r.covariance.rows() >= static_cast<Eigen::Index>(fitted.size()) && !fitted.empty();
  const Eigen::Index nt = static_cast<Eigen::Index>(fitted.size());
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "alpha_deg";
    for (const char* p : kPlots) o << ',' << p << "_prior," << p << "_fitted," << p << "_sigma";
    o << '\n';
    for (double d = run.trim_lo_rad * kRadToDeg; d <= run.trim_hi_rad * kRadToDeg + 1e-9; d += kCurveStep_deg) {
      const double a = d / kRadToDeg;
      o << d;
      for (int c = 0; c < 4; ++c) {
        double sigma = NAN;
        if (have_cov) {
          Eigen::VectorXd g(static_cast<Eigen::Index>(fitted.size()));
          for (std::size_t k = 0; k < fitted.size(); ++k) g(static_cast<Eigen::Index>(k)) = sensitivity(run, fitted[k], c, a);
          sigma = std::sqrt(std::max(0.0, g.dot(r.covariance.topLeftCorner(nt, nt) * g)));
        }
        o << ',' << curveValue(run, r.prior, c, a) << ',' << curveValue(run, r.table, c, a) << ',';
        if (std::isfinite(sigma)) o << sigma;
      }
      o << '\n';
    }
  });
}

json aeroFitJson(const AeroFitRun& run) {
  const AeroFitResult& r = run.result;
  json j;
  j["format"] = "pds-fit/1";
  j["method"] = r.method;
  j["jacobian"] = r.jacobian;
  j["model"] = run.model_source;
  j["bounds"] = run.bounds_source;
  j["command_line"] = run.command_line;
  j["flights"] = run.flight_names;
  j["simulations"] = r.simulations;
  j["sensitivity_simulations"] = r.sensitivity_simulations;
  // No wall time here (pds_fit prints it): the same inputs give the same bytes.
  j["iterations"] = r.iterations;
  j["stop_reason"] = r.stop_reason;
  j["faults"] = {{"diverged_trials", r.diverged_trials},
                 {"rejected_steps", r.rejected_steps},
                 {"diverged_starts", r.diverged_starts},
                 {"note", "a trial table whose simulation diverges counts as an infinite cost: the step is rejected "
                          "and lambda raised (lm), or the trial is not kept (random)"}};
  j["starts"] = json::array();
  for (const FitStart& st : r.starts)
    j["starts"].push_back({{"start", st.start}, {"diverged", st.diverged}, {"cost", number(st.cost)},
                           {"keeps_basins", st.keeps_basins}, {"chosen", st.chosen}});
  j["initial_cost"] = number(r.initial_cost);
  j["final_cost"] = number(r.final_cost);
  j["flight_cost_before"] = json::array();
  j["flight_cost_after"] = json::array();
  for (double c : r.flight_cost_before) j["flight_cost_before"].push_back(number(c));
  for (double c : r.flight_cost_after) j["flight_cost_after"].push_back(number(c));
  json coeffs = json::array();
  for (const CoefficientFit& c : r.coefficients)
    coeffs.push_back({{"name", c.name}, {"alpha_deg", c.alpha_deg}, {"prior", c.prior}, {"fitted", c.fitted},
                      {"std_error", number(c.std_error)}, {"lower", c.selected ? number(c.lower) : json(nullptr)},
                      {"upper", c.selected ? number(c.upper) : json(nullptr)}, {"selected", c.selected},
                      {"visited", c.visited}, {"fitted_flag", c.fitted_flag}, {"at_bound", c.at_bound}});
  j["coefficients"] = coeffs;
  json eff = json::array();
  for (const EffectParameterFit& p : r.effect_parameters)
    eff.push_back({{"effect", p.effect}, {"name", p.name}, {"start", p.start}, {"fitted", p.fitted},
                   {"std_error", number(p.std_error)}, {"lower", p.lower}, {"upper", p.upper}, {"at_bound", p.at_bound}});
  j["effect_parameters"] = eff;
  if (run.judged) {
    json judged = json::array();
    for (const CandidateVerdict& v : run.judged->ranking) judged.push_back(candidateJson(v, run.judged->flight_names));
    j["judged"] = {{"view", "trajectory, the table refitted with each effect (pds_diagnose's judge)"},
                   {"explanation", run.judged->explanation},
                   {"candidates", judged}};
  }
  j["correlation"] = {{"names", r.fitted_names}, {"matrix", json::array()}};
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index k = 0; k < r.correlation.cols(); ++k) row.push_back(number(r.correlation(i, k)));
    j["correlation"]["matrix"].push_back(row);
  }
  json hist = json::array();
  for (const CostPoint& p : r.cost_history) hist.push_back({{"simulations", p.simulations}, {"cost", number(p.cost)}});
  j["cost_history"] = hist;
  json ranges = json::array();
  for (std::size_t f = 0; f < r.visited_ranges.size(); ++f) {
    json fr = json::array();
    for (const AlphaRange& a : r.visited_ranges[f]) fr.push_back({a.lo_deg, a.hi_deg});
    ranges.push_back({{"flight", f < run.flight_names.size() ? run.flight_names[f] : std::to_string(f)}, {"alpha_deg", fr}});
  }
  j["visited_alpha_ranges"] = ranges;
  json labels = json::object();
  for (int k = 0; k < 4; ++k) labels[kPlots[k]] = plotLabel(k);
  j["plot_labels"] = {{"alpha", axisLabel(channelInfo(Channel::kAlphaParafoil))}, {"y", labels}};
  j["cost_definition"] = "trajectory cost summed over the flights; each flight's: " + trajectoryCostText(run.compare);
  j["trims"] = {{"prior", trimsJson(trimsOf(run, r.prior))}, {"fitted", trimsJson(trimsOf(run, r.table))}};
  auto trimJson = [](const dynamics::TrimOutcome& t) {
    return json{{"settled_alpha_deg", t.settled_alpha_rad * kRadToDeg}, {"trim", t.high_trim ? "high" : "low"}};
  };
  j["basins"] = json::array();
  for (const FlightBasin& b : run.basins)
    j["basins"].push_back({{"flight", b.flight}, {"flight_trim", trimJson(b.flight_trim)},
                           {"model_prior", trimJson(b.model_before)}, {"model_fitted", trimJson(b.model_after)},
                           {"prior_in_flight_basin", b.before_in_flight_basin},
                           {"fitted_in_flight_basin", b.after_in_flight_basin}, {"lost_by_the_fit", b.lostByTheFit()}});
  j["basin_warnings"] = basinWarnings(run.basins);
  return j;
}

std::string aeroFitHtml(const AeroFitRun& run, bool with_plots) {
  const AeroFitResult& r = run.result;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>pds_fit: aero table fit (" << r.method
    << ")</title><style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}.unvisited{color:#999}"
       ".costs{background:#fbf8ee;border-left:4px solid #b08a2e;padding:0.4em 1em;font-size:0.92em}</style></head><body>\n";
  h << "<h1>Aero table fit (" << r.method << ")</h1>\n<p>Model " << run.model_source << "; flights:";
  for (const auto& f : run.flight_names) h << " " << f;
  h << ".<br>Trajectory cost summed over the flights: <b>" << num(r.initial_cost) << "</b> with the prior table &rarr; <b>"
    << num(r.final_cost) << "</b> fitted, in " << r.simulations << " simulations (" << r.stop_reason << "; "
    << r.diverged_trials << " trial tables diverged, counted as infinite cost). Jacobian: " << r.jacobian << ".";
  if (r.flight_cost_before.size() == run.flight_names.size() && r.flight_cost_after.size() == run.flight_names.size()) {
    h << " Per flight:";
    for (std::size_t f = 0; f < run.flight_names.size(); ++f)
      h << (f ? ";" : "") << " " << htmlEscape(run.flight_names[f]) << " " << num(r.flight_cost_before[f]) << " &rarr; "
        << num(r.flight_cost_after[f]);
    h << ".";
  }
  h << "<br><a href=\"index.html\">Every page of this run</a>.</p>\n<p class=costs>Each flight's trajectory cost: "
    << htmlEscape(trajectoryCostText(run.compare)) << ". " << htmlEscape(windRuleDifference(run.compare)) << "</p>\n";
  h << "<h2>Trims (Cm_conf = 0)</h2><table><tr><th>table</th><th>alpha, deg (stable / unstable)</th></tr>\n";
  for (const auto& [label, tab] : {std::pair<const char*, const aero::AeroTable*>{"prior", &r.prior}, {"fitted", &r.table}}) {
    h << "<tr><td>" << label << "</td><td>";
    for (const aero::Trim& t : trimsOf(run, *tab)) h << num(t.alpha_rad * kRadToDeg, 3) << (t.stable() ? " (stable) " : " (unstable) ");
    h << "</td></tr>\n";
  }
  h << "</table>\n";
  if (!run.basins.empty()) {
    h << "<h2>Each flight's settled trim</h2><table><tr><th>flight</th><th>flight</th><th>model, prior table</th>"
         "<th>model, fitted</th></tr>\n";
    auto cell = [](const dynamics::TrimOutcome& t) {
      return num(t.settled_alpha_rad * kRadToDeg, 3) + std::string(t.high_trim ? " (high)" : " (low)");
    };
    for (const FlightBasin& b : run.basins)
      h << "<tr" << (!b.after_in_flight_basin ? " class=\"unvisited\"" : "") << "><td>"
        << htmlEscape(b.flight) << "</td><td>" << cell(b.flight_trim) << "</td><td>" << cell(b.model_before) << "</td><td>"
        << cell(b.model_after) << "</td></tr>\n";
    h << "</table>\n";
    if (const std::string w = basinWarnings(run.basins); !w.empty()) h << "<p class=warning>" << htmlEscape(w) << "</p>\n";
  }
  if (!r.starts.empty()) {
    h << "<h2>Starts</h2><p>Start 1 is the prior table, the others random within the bounds; the fit is the "
         "cheapest end that keeps every flight in its own basin, the cheapest of all only when none does.</p>"
         "<table><tr><th>start</th><th>cost at its end</th><th>every flight in its own basin</th></tr>\n";
    for (const FitStart& st : r.starts)
      h << "<tr" << (st.chosen ? " class=\"chosen\"" : "") << "><td>" << st.start << (st.chosen ? " (the fit)" : "")
        << "</td><td>" << (st.diverged ? std::string("diverged at its start") : num(st.cost)) << "</td><td>"
        << (st.diverged ? "-" : st.keeps_basins ? "yes" : "no") << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Alpha ranges visited (S' &ge; 20 m&sup2;)</h2><ul>\n";
  for (std::size_t f = 0; f < r.visited_ranges.size(); ++f) {
    h << "<li>" << (f < run.flight_names.size() ? run.flight_names[f] : std::to_string(f)) << ":";
    for (const AlphaRange& a : r.visited_ranges[f]) h << " [" << fixedText(a.lo_deg, 1) << ", " << fixedText(a.hi_deg, 1) << "]";
    h << " deg</li>\n";
  }
  h << "</ul>\n";
  if (with_plots) {
    h << "<h2>Fitted table against the prior (band: &plusmn;2&sigma;; shaded: alpha visited)</h2>\n";
    for (int k = 0; k < 4; ++k)
      h << "<img src=\"plots/" << kPlots[k] << ".png\" width=\"640\" alt=\"" << htmlEscape(plotLabel(k)) << "\">\n";
    h << "<img src=\"plots/cost.png\" width=\"640\" alt=\"trajectory cost against simulations\">\n";
  } else {
    h << "<p>No plots (no python given).</p>\n";
  }
  h << "<h2>Coefficients</h2><table><tr><th>name</th><th>alpha, deg</th><th>prior</th><th>fitted</th><th>std error</th>"
       "<th>bounds</th><th>status</th></tr>\n";
  for (const CoefficientFit& c : r.coefficients) {
    const char* status = c.fitted_flag ? (c.at_bound ? "fitted, at bound" : "fitted")
                         : !c.selected ? "not selected"
                                       : "unvisited: left at prior";
    h << "<tr" << (c.selected && !c.visited ? " class=\"unvisited\"" : "") << "><td>" << c.name << "</td><td>" << num(c.alpha_deg)
      << "</td><td>" << num(c.prior) << "</td><td>" << num(c.fitted) << "</td><td>" << num(c.std_error, 2) << "</td><td>"
      << (c.selected ? "[" + num(c.lower) + ", " + num(c.upper) + "]" : std::string("-")) << "</td><td>" << status << "</td></tr>\n";
  }
  h << "</table>\n";
  if (!r.effect_parameters.empty()) {
    h << "<h2>Effect parameters (fitted with the table)</h2><table><tr><th>effect</th><th>parameter</th><th>start</th>"
         "<th>fitted</th><th>std error</th><th>bounds</th></tr>\n";
    for (const EffectParameterFit& p : r.effect_parameters)
      h << "<tr><td>" << p.effect << "</td><td>" << p.name << "</td><td>" << num(p.start) << "</td><td>" << num(p.fitted)
        << "</td><td>" << num(p.std_error, 2) << "</td><td>[" << num(p.lower) << ", " << num(p.upper) << "]"
        << (p.at_bound ? " at bound" : "") << "</td></tr>\n";
    h << "</table>\n";
  }
  if (run.judged) {
    h << "<h2>The effects judged (--judge)</h2><p>Each effect of the bounds file fitted with the table on all "
         "flights but one and scored on the one left out, as pds_diagnose judges a candidate: "
      << htmlEscape(run.judged->explanation) << "</p><table><tr><th>effect</th><th>cost before</th><th>after</th>"
         "<th>held-out gain</th><th>significant</th></tr>\n";
    for (const CandidateVerdict& v : run.judged->ranking)
      h << "<tr><td>" << htmlEscape(v.candidate.label) << "</td><td>" << num(v.cost_before) << "</td><td>" << num(v.cost_after)
        << "</td><td>" << num(v.held_out_reduction_pct, 3) << " %</td><td>"
        << (v.failed ? "failed: " + htmlEscape(v.failure) : v.significant ? "yes" : "no") << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Model against flight, before and after</h2>\n";
  if (with_plots && run.before_after) {
    h << "<p>Each flight against the model with the prior table and with the fitted one (the full comparison, per "
         "channel, stage and alpha bin: <a href=\"comparison/report.html\">comparison/report.html</a>).</p>\n";
    for (const FlightComparison& f : run.before_after->flights) h << "<p>" << htmlEscape(f.summary) << "</p>\n";
    h << beforeAfterPlotsHtml(*run.before_after, "comparison");
  } else {
    h << "<p>Not drawn here (no plots); run <code>rosrun pds pds_compare --model " << run.model_source
      << " --overlay DIR/overlay.yaml --flight ...</code>: overlay.yaml loads the fitted table.</p>\n";
  }
  h << "<p>Correlations of the fitted coefficients and the cost history are in fit.json.</p></body></html>\n";
  return h.str();
}

void writeAeroFitOutputs(const AeroFitRun& run, const fs::path& out_dir, const fs::path& plot_script,
                         const std::string& python, const std::function<void(const std::string&)>& progress) {
  StagedOutput out(out_dir);
  const fs::path& staging = out.dir();
  {
    fs::create_directories(staging / "plots");
    std::ostringstream comment;
    comment << "fitted by pds_fit (" << run.result.method << ") to";
    for (const auto& f : run.flight_names) comment << " " << f;
    aero::saveAeroTable(run.result.table, staging / "fitted_table.yaml", comment.str());
    writeFileAtomically(staging / "overlay.yaml", [&](std::ostream& o) {
      o << "# Scenario overlay: the model with the fitted table" << (run.result.effects.empty() ? "" : " and effects")
        << " (pds_compare --overlay THIS, or a scenario's base)\n"
           "format: pds-scenario/1\naero: {table: fitted_table.yaml}\n";
      if (run.result.effects.empty()) return;
      o << std::setprecision(10) << "effects:\n";
      for (const dynamics::EffectSpec& e : run.result.effects) dynamics::writeEffectEntry(o, e, true);
    });
    const std::string j = aeroFitJson(run).dump(1);
    writeFileAtomically(staging / "fit.json", [&](std::ostream& o) { o << j << '\n'; });
    writeAeroFitCurves(run, staging / "curves.csv");
    const bool plots = !python.empty();
    if (plots) {
      if (progress) progress("plotting (" + plot_script.string() + ")...");
      pds::runPlotScript(python, plot_script.string(), staging.string());
      for (const char* p : kPlots)
        if (!fs::exists(staging / "plots" / (std::string(p) + ".png")))
          throw std::runtime_error(std::string("the plot script did not write plots/") + p + ".png");
    }
    if (plots && run.before_after) {
      if (progress) progress("comparing the flights before and after the fit...");
      writeComparisonFiles(*run.before_after, staging / "comparison", plot_script.parent_path() / "plot_comparison.py",
                           python);
    }
    const std::string html = aeroFitHtml(run, plots);
    writeFileAtomically(staging / "report.html", [&](std::ostream& o) { o << html; });
    writeRunIndex(staging, "pds_fit: aero table fit (" + run.result.method + ")", "Model: " + run.model_source);
  }
  out.publish();
}

}  // namespace pds::analysis
