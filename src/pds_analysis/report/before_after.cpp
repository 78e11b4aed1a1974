#include "pds_analysis/report/before_after.hpp"

#include <algorithm>
#include <cctype>

#include "pds_analysis/report/run_summary.hpp"

namespace pds::analysis {

std::string fileSafeName(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return o;
}

ComparisonRun beforeAfterComparison(const std::vector<BeforeAfterFlight>& flights, const std::string& before_label,
                                    const std::string& after_label, const CompareOptions& o,
                                    const std::string& model_source, const std::string& change) {
  ComparisonRun run;
  run.options = o;
  run.model_source = model_source;
  run.overlays = {change};
  run.index_link = "../index.html";  // written into the fit's or the diagnosis' comparison/
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const BeforeAfterFlight& b = flights[i];
    FlightComparison fc;
    fc.target = *b.target;
    fc.id = "f" + std::to_string(i + 1) + "_" + fileSafeName(fc.target.name);
    fc.notes.push_back("before: " + before_label + "; after: " + after_label);
    fc.models.push_back(simulateTrack(b.before, {}, fc.target, o, before_label));
    fc.models.push_back(simulateTrack(b.after, {}, fc.target, o, after_label));
    fc.table = b.before.aero;
    fc.geometry = canopyGeometry(b.before);
    for (const ModelTrack& m : fc.models) fc.reports.push_back(compareInDetail(fc.target, m, &*fc.table, fc.geometry, o));
    fc.summary = plainSummary(fc.reports.front(), &fc.reports[1]);
    run.flights.push_back(std::move(fc));
  }
  return run;
}

std::string beforeAfterPlotsHtml(const ComparisonRun& run, const std::string& folder,
                                 const std::vector<std::string>& channels) {
  std::string h;
  for (const FlightComparison& f : run.flights)
    for (const PlotSpec& p : plotSpecs(f)) {
      if (p.kind != "channel") continue;
      if (!channels.empty() && std::find(channels.begin(), channels.end(), p.channel) == channels.end()) continue;
      h += "<img src=\"" + folder + "/" + p.file + "\" width=\"760\" alt=\"" + htmlEscape(p.title) + "\">\n";
    }
  return h;
}

}  // namespace pds::analysis
