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

#include "pds_analysis/comparison_report.hpp"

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
};

// File names inside the output directory (relative), shared by the JSON, the HTML and the plotter.
std::string alignedCsvName(const FlightComparison& f);
std::string tableCsvName(const FlightComparison& f);
struct PlotSpec {
  std::string file;     // plots/NAME.png
  std::string kind;     // "channel", "coefficient", "cm_conf"
  std::string channel;  // channel name, or "CL" / "CD" for coefficient plots
  std::string title;
};
std::vector<PlotSpec> plotSpecs(const FlightComparison& f);

nlohmann::json comparisonJson(const ComparisonRun& run);
std::string htmlEscape(const std::string& s);  // < > & " as entities
std::string comparisonHtml(const ComparisonRun& run);
void writeAlignedCsv(const FlightComparison& f, const std::filesystem::path& path);
void writeTableCsv(const FlightComparison& f, const std::filesystem::path& path);

// Writes everything into a fresh DIR.tmp-XXXXXX beside `out_dir`, runs `python` on `plot_script`
// with the staging directory, checks that every PNG exists, then publishes the directory as
// `out_dir` (replacing an old one). On any failure the staging directory is removed and the error is
// rethrown (std::runtime_error naming what failed); `out_dir` is then untouched. An empty `python`
// writes comparison.json and the aligned channels only (no plots, no report.html).
void writeComparisonReport(const ComparisonRun& run, const std::filesystem::path& out_dir,
                           const std::filesystem::path& plot_script, const std::string& python = "/usr/bin/python3",
                           const std::function<void(const std::string&)>& progress = {});

}  // namespace pds::analysis
