// What pds_fit writes into DIR: fitted_table.yaml (loads with `aero: {table: FILE}`), overlay.yaml
// (that scenario overlay, for `pds_compare --overlay`), fit.json (every coefficient with its
// error, the correlation, the cost history, method, simulations, faults), the table curves with
// their +-2 sigma bands (curves.csv), plots (PNG, scripts/plot_fit.py) and report.html. No wall time
// goes into them (pds_fit prints it): the same inputs give byte-identical files. Everything
// is staged in DIR.tmp-XXXXXX and published by rename: complete or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/identification/fit_basins.hpp"
#include "pds_analysis/report/before_after.hpp"
#include "pds_aero/confluence_moment.hpp"

namespace pds::analysis {

struct AeroFitRun {
  AeroFitResult result;
  std::vector<std::string> flight_names;
  std::string model_source, bounds_source, command_line;
  aero::CanopyGeometry geometry;
  CompareOptions compare;  // what the fit's cost counts
  double trim_lo_rad = -20.0 * M_PI / 180.0, trim_hi_rad = 100.0 * M_PI / 180.0;
  // The flights against the prior and the fitted table (written to comparison/ with the plots).
  std::optional<ComparisonRun> before_after;
  std::vector<FlightBasin> basins;  // each flight's settled trim, the flight's and the model's (fit_basins.hpp)
  // pds_fit --judge: the bounds' effects judged by the diagnosis' judge (held out, the table refitted).
  std::optional<DiagnosisResult> judged;
};

nlohmann::json aeroFitJson(const AeroFitRun& run);
std::string aeroFitHtml(const AeroFitRun& run, bool with_plots);
// alpha_deg and, for CL, CD, CM and Cm_conf, prior, fitted and the fitted value's 1-sigma
// (linear propagation of the fit's covariance through the table's interpolation).
void writeAeroFitCurves(const AeroFitRun& run, const std::filesystem::path& path);

// `python` empty: no plots (the report says so).
void writeAeroFitOutputs(const AeroFitRun& run, const std::filesystem::path& out_dir,
                         const std::filesystem::path& plot_script, const std::string& python,
                         const std::function<void(const std::string&)>& progress = {});

}  // namespace pds::analysis
