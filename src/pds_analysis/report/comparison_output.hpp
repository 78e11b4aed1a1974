// What pds_compare writes: per flight the aligned channels (CSV), the model's table curve (CSV), the
// plots (PNG, made by scripts/plot_comparison.py), one comparison.json with every number and a
// report.html that a person opens in a browser. All of it goes into DIR.tmp-XXXXXX first and is
// renamed to DIR only when complete: the report exists completely or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/report/comparison_report.hpp"
#include "pds_common/run_index.hpp"

namespace pds::analysis {

// One flight against one or two models (the base, and the base with an overlay).
struct FlightComparison {
  std::string id;  // unique, file-name safe (e.g. "f1_p3d5_like")
  FlightTarget target;
  std::vector<std::string> notes;  // how the model's scenario was made from the record
  std::vector<ModelTrack> models;
  std::vector<ComparisonReport> reports;  // one per model
  std::optional<aero::AeroTable> table;   // the model's table (absent for a model given as a record)
  aero::CanopyGeometry geometry;
  std::string summary;
};

struct ComparisonRun {
  std::vector<FlightComparison> flights;
  CompareOptions options;
  std::string model_source;            // scenario file or model record
  std::vector<std::string> overlays;   // overlay files (the "after" model)
  std::string command_line;
  std::string index_link = "index.html";  // the run's index page, relative to report.html
};

// The time axis of every report and plot: the records' time_s, as in bags and sim time.
inline constexpr const char* kTimeAxisLabel = "time since vehicle release [s]";

// File names inside the output directory (relative), shared by the JSON, the HTML and the plotter.
std::string alignedCsvName(const FlightComparison& f);
std::string tableCsvName(const FlightComparison& f);
struct PlotSpec {
  std::string file;     // plots/NAME.png
  std::string kind;     // "channel", "coefficient", "cm_conf", "alpha_sources"
  std::string channel;  // channel name, or "CL" / "CD" for coefficient plots
  std::string title;
  std::string x_label, y_label;  // for people, with the unit
};
std::vector<PlotSpec> plotSpecs(const FlightComparison& f);

nlohmann::json comparisonJson(const ComparisonRun& run);
// "model against flight", with what the second model adds when there is one.
std::string comparisonTitle(const ComparisonRun& run);
std::string comparisonHtml(const ComparisonRun& run);
void writeAlignedCsv(const FlightComparison& f, const std::filesystem::path& path);
void writeTableCsv(const FlightComparison& f, const std::filesystem::path& path);

// Writes the comparison's files into `dir` (created), runs `python` on `plot_script` with it and
// checks that every PNG exists. For a comparison inside another tool's output (its comparison/).
// An empty `python` writes comparison.json and the aligned channels only (no plots, no report.html).
void writeComparisonFiles(const ComparisonRun& run, const std::filesystem::path& dir,
                          const std::filesystem::path& plot_script, const std::string& python = "/usr/bin/python3",
                          const std::function<void(const std::string&)>& progress = {});

// pds_compare's output: writeComparisonFiles and index.html into a fresh DIR.tmp-XXXXXX beside
// `out_dir`, then published as `out_dir` (replacing an old one). On any failure the staging
// directory is removed and the error is rethrown (std::runtime_error naming what failed); `out_dir`
// is then untouched.
void writeComparisonReport(const ComparisonRun& run, const std::filesystem::path& out_dir,
                           const std::filesystem::path& plot_script, const std::string& python = "/usr/bin/python3",
                           const std::function<void(const std::string&)>& progress = {});

}  // namespace pds::analysis
